// Granular temperature transport (T4-5), theta in m^2/s^2, mixture-volume
// coefficients (so Kuipers' div(eps_s q_s) = div(kappa_s grad theta)):
//   (3/2) rho_s alpha_s D(theta)/Dt = div(kappa_s grad theta)
//       - P_s div u + lambda_s (div u)^2 + 2 mu_s devD:devD     (-(P_s I + eps_s tau_s):grad u)
//       - 3 beta theta - gamma_0 + gamma_1 div u
// Linearised in theta: P_s = p1 theta and gamma_1 = gamma11 theta are
// implicit (SuSp), gamma_0 = gamma01 theta^3/2 is Sp(gamma01 sqrt(theta_old)),
// the viscous production (~ sqrt theta) and kappa are at theta_old.
// Only the kinetic P_s enters the production; the frictional P_f does no
// work on the fluctuations.
// An algebraic theta (updateClosures.H) skips this equation; benchmarkDisableSkips (tfmModels.H) solves it
// anyway and puts the algebraic theta back, bitwise (bench/skip/run_skip.sh).
if (models.transportTheta() || models.benchmarkNoSkip())
{
    autoPtr<volScalarField> algebraicTheta;
    if (!models.transportTheta())
    {
        algebraicTheta.reset(new volScalarField("ThetaAlgebraic", Theta));
    }
    const volTensorField gradU1(fvc::grad(U1));
    const volSymmTensorField D(symm(gradU1));
    const volScalarField divU(tr(D));
    const volScalarField sqrtTheta0(sqrt(max(Theta, dimensionedScalar(Theta.dimensions(), Zero))));
    const volScalarField kappaS("kappaS", ktgf.kappa1*sqrtTheta0);
    const volScalarField alphaEff1("alphaEff1", max(alpha1, dimensionedScalar("residualAlpha", dimless, residualAlpha)));

    fvScalarMatrix ThetaEqn
    (
        1.5*rhoS*
        (
            alphaEff1()*fvm::ddt(Theta)
          + fvm::div(alphaPhi1, Theta, "div(alphaPhi.solids,Theta)")
          - fvm::Sp(fvc::div(alphaPhi1), Theta)
        )
      - fvm::laplacian(kappaS, Theta, "laplacian(kappa,Theta)")
      + fvm::SuSp((ktgf.p1 - ktgf.gamma11)*divU, Theta)
      + fvm::Sp(3*beta + ktgf.gamma01*sqrtTheta0, Theta)
     ==
        (ktgf.lambda1*sqr(divU) + 2*ktgf.mu1*(dev(D) && dev(D)))*sqrtTheta0
    );
    ThetaEqn.relax();
    ThetaEqn.solve();
    Theta.max(dimensionedScalar(Theta.dimensions(), Zero));
    Theta.correctBoundaryConditions();
    if (algebraicTheta.valid())
    {
        Theta == algebraicTheta();
    }
}
Info<< "Theta: min " << gMin(Theta.primitiveField()) << " max " << gMax(Theta.primitiveField())
    << " mean " << setprecision(12) << Theta.weightedAverage(mesh.V()).value() << setprecision(6) << endl;
