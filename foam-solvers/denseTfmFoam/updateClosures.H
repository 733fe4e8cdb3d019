// Closures at the current alpha.solids, U and Theta (models.md §3.2-3.4):
// KTGF coefficients, drag, solids normal stress P_s + P_f and its alpha
// derivative at constant Theta.
models.updateKtgf(alpha1, ktgf);
models.updateBeta(alpha1, U2, U1, beta);
models.frictionalPressure(alpha1, Pf, dPf);
models.frictionalViscosity(Pf, U1, muF);

if (!models.transportTheta())
{
    models.algebraicTheta(alpha1, ktgf, beta, fvc::grad(U1)(), Theta);
}

Ps = ktgf.p1*Theta + Pf;
Ps.correctBoundaryConditions();
pPrime = ktgf.dp1*Theta + dPf;
pPrime.correctBoundaryConditions();
