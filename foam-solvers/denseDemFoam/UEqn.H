// Gas momentum, model A (models.md §2.1-2.2, Eq. 2.2):
// d(eps rho U)/dt + div(eps rho phi U) - div(eps mu grad U) = -eps grad p - Ksl (U - Us) + eps rho g
// (rho from the equation of state; the continuity part of the first two terms is taken out).
fvVectorMatrix UEqn
(
    fvm::ddt(alpha, rho, U) + fvm::div(alphaRhoPhi, U)
  - fvm::Sp(fvc::ddt(alpha, rho) + fvc::div(alphaRhoPhi), U)
  - fvm::laplacian(alpha*muGas, U)
  - fvc::div(alpha*muGas*dev2(T(fvc::grad(U))))
  + fvm::Sp(Ksl, U)
 ==
    Ksl*Us
);
UEqn.relax();

if (pimple.momentumPredictor())
{
    solve(UEqn == -alpha*fvc::grad(p) + alpha*rho*g);
}
