// Phase momentum operators (T4-3, T4-4) without the face forces
// (-alpha_k grad p, gravity, -grad Ps and the partner drag beta U_j are
// applied on the faces in pEqn.H).  Advective form, alpha_k rho_k DU_k/Dt,
// with the inertia of the solids floored at residualAlpha.  The own-phase
// drag beta U_k is implicit (fvm::Sp).
//   solids: -div(eps_s tau_s) = div(mu_s (grad U + grad U^T - 2/3 div U I))
//           + grad(lambda_s div U), mu_s (+ mu_f), lambda_s mixture volume (= eps_s x
//           the Kuipers per-solids-fraction coefficients, models.md §0.2)
//   gas:    -div(eps_g tau_g), mu = eps_g mu_g
const volScalarField sqrtTheta(sqrt(max(Theta, dimensionedScalar(Theta.dimensions(), Zero))));
// The frictional viscosity (frictionalViscosity, updateClosures.H) adds to the shear stress only: its
// work is dissipated as heat, not produced as granular temperature (ThetaEqn.H uses mu1 alone).
const volScalarField muS("muS", ktgf.mu1*sqrtTheta + muF);
const volScalarField lambdaS("lambdaS", ktgf.lambda1*sqrtTheta);
const volScalarField alphaEff1("alphaEff1", max(alpha1, dimensionedScalar("residualAlpha", dimless, residualAlpha)));

fvVectorMatrix U1Eqn
(
    rhoS*
    (
        alphaEff1()*fvm::ddt(U1)
      + fvm::div(alphaPhi1, U1, "div(alphaPhi.solids,U.solids)")
      - fvm::Sp(fvc::div(alphaPhi1), U1)
    )
  - fvm::laplacian(muS, U1, "laplacian(muS,U.solids)")
  - fvc::div(muS*dev2(T(fvc::grad(U1))), "div(stress.solids)")
  - fvc::grad(lambdaS*fvc::div(phi1))
  + fvm::Sp(beta, U1)
);

fvVectorMatrix U2Eqn
(
    rhoG*
    (
        alpha2()*fvm::ddt(U2)
      + fvm::div(alphaPhi2, U2, "div(alphaPhi.gas,U.gas)")
      - fvm::Sp(fvc::div(alphaPhi2), U2)
    )
  - fvm::laplacian(alpha2*muG, U2, "laplacian(muG,U.gas)")
  - fvc::div(alpha2*muG*dev2(T(fvc::grad(U2))), "div(stress.gas)")
  + fvm::Sp(beta, U2)
);
