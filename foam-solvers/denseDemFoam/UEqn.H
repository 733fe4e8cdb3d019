// Gas momentum, model A (models.md §2.1-2.2), divided by the constant gas density:
// d(eps U)/dt + div(eps phi U) - div(eps nu grad U) = -eps grad p / rho - Ksl (U - Us) / rho + eps g
fvVectorMatrix UEqn
(
    fvm::ddt(alpha, U) + fvm::div(alphaPhi, U)
  - fvm::Sp(fvc::ddt(alpha) + fvc::div(alphaPhi), U)
  - fvm::laplacian(alpha*nuGas, U)
  - fvc::div(alpha*nuGas*dev2(T(fvc::grad(U))))
  + fvm::Sp(Ksl/rhoGas, U)
 ==
    Ksl/rhoGas*Us
);
UEqn.relax();

if (pimple.momentumPredictor())
{
    solve(UEqn == -alpha*fvc::grad(p)/rhoGas + alpha*g);
}
