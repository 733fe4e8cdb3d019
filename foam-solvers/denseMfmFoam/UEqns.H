// Species and gas momentum operators (mfm-closures.md (3.1)) without the
// face forces (-alpha_k grad p, gravity, -x_i grad P and the partner drag
// and friction, applied on the faces in pEqn.H).  Advective form,
// alpha_k rho_k DU_k/Dt, with the species inertia floored at residualAlpha.
// The own-phase drag beta_i U_i is implicit here; the solid-solid friction
// is applied entirely on the faces (pEqn.H): were K_ij in the cell matrix
// diagonal, the species' A_i would differ by K_ij/alpha_i, the face
// interpolation of H_i/A_i would then differ between two identical species,
// and they would drift apart.
//   species i: partial stress tau_i built from the mixture velocity u_s
//     (mfm-closures.md §8.4): div(mu_i (grad u_s + grad u_s^T - 2/3 div u_s I))
//     + grad(lambda_i div u_s), with mu_i grad U_i implicit;
//     segregation force -G_i and thermal force t_i grad ln theta (explicit).
//   gas: -div(eps_g tau_g), mu = eps_g mu_g.
const volTensorField gradUmix(fvc::grad(Umix));
const volScalarField divPhiMix(fvc::div(phiMix));
const volVectorField gradLnTheta
(
    fvc::grad(Theta)/max(Theta, dimensionedScalar("thetaMin", dimEnergy, models.thetaMin()))
);

PtrList<volScalarField> alphaEffs(nSpecies);
PtrList<fvVectorMatrix> UsEqns(nSpecies);
volScalarField sumBeta(0*betas[0]);
forAll(Us, i)
{
    const word& s = speciesNames[i];
    sumBeta += betas[i];
    alphaEffs.set(i, new volScalarField("alphaEff." + s, max(alphas[i], dimensionedScalar("residualAlpha", dimless, residualAlpha))));


    tmp<fvVectorMatrix> tEqn
    (
        rhos[i]*
        (
            alphaEffs[i]*fvm::ddt(Us[i])
          + fvm::div(alphaPhis[i], Us[i], "div(alphaPhi." + s + ",U." + s + ')')
          - fvm::Sp(fvc::div(alphaPhis[i]), Us[i])
        )
      - fvm::laplacian(muI[i], Us[i], "laplacian(mu,U." + s + ')')
      - fvc::div(muI[i]*dev2(T(gradUmix)), "div(stress." + s + ')')
      - fvc::grad(lambdaI[i]*divPhiMix)
      + fvm::Sp(betas[i], Us[i])
      + segregationForce[i]
      - thermalForce[i]*gradLnTheta
    );
    if (nSpecies > 1)
    {
        // The rest of mu_i grad u_s: laplacian(mu_i, u_s - U_i), explicit.
        tEqn.ref() -= fvc::laplacian(muI[i], Umix - Us[i], "laplacian(mu,U." + s + ')');
    }
    UsEqns.set(i, tEqn.ptr());
}

fvVectorMatrix UgEqn
(
    rhoG*
    (
        alphaG()*fvm::ddt(Ug)
      + fvm::div(alphaPhiG, Ug, "div(alphaPhi.gas,U.gas)")
      - fvm::Sp(fvc::div(alphaPhiG), Ug)
    )
  - fvm::laplacian(alphaG*muG, Ug, "laplacian(muG,U.gas)")
  - fvc::div(alphaG*muG*dev2(T(fvc::grad(Ug))), "div(stress.gas)")
  + fvm::Sp(sumBeta, Ug)
);
