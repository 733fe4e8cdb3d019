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
//     (mfm-closures.md §8.4, kinetic-theory partition mu_i, lambda_i), applied
//     in each cell as the species' share of the mixture stress divergence:
//         s_i div(mu_s (grad u_s + grad u_s^T - 2/3 div u_s I)) + r_i grad(lambda_s div u_s),
//         s_i = mu_i/mu_s, r_i = lambda_i/lambda_s of the cell (sum_i s_i = sum_i r_i = 1),
//         and the mass fraction w_i where the cell has no KTGF stress (below residualAlphaKtgf)
//         or with viscousStressShare massFraction (mfm-closures.md §8.4),
//     with s_i mu_s grad U_i implicit (one species: s = r = 1, denseTfmFoam's terms).
//     Why not div(tau_i) with mu_i interpolated to the faces: tau_i is built from u_s,
//     not U_i, so it does not damp U_i; on the face between a cell rich in species i
//     and one where species i is a trace (or where there is no KTGF at all, hence no
//     friction to pass the force on), the neighbour's mu_i acted on the trace with
//     nothing to resist it but its drag.  Measured on the ch2 bed (docs/mfm.md): a
//     1.5 mm trace (alpha 3e-6) in a freeboard wall cell (alpha_s 3e-5) above a cell of
//     alpha_s 0.006 was pushed down 0.1 m/s per step by 0.72 (u_s,N - u_s,P), fed back
//     through the face flux into the cell below and reached 100 m/s at 0.29 s.  The two
//     forms differ by tau_s . grad s_i, a Burnett-order term (§8.4: the partition among
//     species is not fixed at Navier-Stokes order); the mixture force is unchanged.
//     Segregation force -G_i and thermal force t_i grad ln theta (explicit).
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


    const tmp<fvVectorMatrix> inertia
    (
        rhos[i]*
        (
            alphaEffs[i]*fvm::ddt(Us[i])
          + fvm::div(alphaPhis[i], Us[i], "div(alphaPhi." + s + ",U." + s + ')')
          - fvm::Sp(fvc::div(alphaPhis[i]), Us[i])
        )
    );
    tmp<fvVectorMatrix> tEqn;
    if (nSpecies == 1)
    {
        // denseTfmFoam's stress terms, in its order (N = 1 equals the TFM to round-off).
        tEqn =
            inertia
          - fvm::laplacian(muI[i], Us[i], "laplacian(mu,U." + s + ')')
          - fvc::div(muI[i]*dev2(T(gradUmix)), "div(stress." + s + ')')
          - fvc::grad(lambdaI[i]*divPhiMix)
          + fvm::Sp(betas[i], Us[i])
          + segregationForce[i]
          - thermalForce[i]*gradLnTheta;
    }
    else
    {
        tEqn =
            inertia
          + fvm::Sp(betas[i], Us[i])
          + segregationForce[i]
          - thermalForce[i]*gradLnTheta;
        // The species' shares of the mixture stress in each cell.
        volScalarField shareMu
        (
            IOobject("shareMu." + s, mesh.time().timeName(), mesh), mesh, dimensionedScalar(dimless, Zero)
        );
        volScalarField shareLambda("shareLambda." + s, shareMu);
        forAll(shareMu, c)
        {
            scalar massSum = 0;
            for (label k = 0; k < nSpecies; ++k)
            {
                massSum += models.density(k)*max(alphas[k][c], residualAlpha);
            }
            const scalar w = models.density(i)*max(alphas[i][c], residualAlpha)/massSum;
            shareMu[c] = muS[c] > 0 && !models.viscousByMass() ? muI[i][c]/muS[c] : w;
            shareLambda[c] = lambdaS[c] != 0 && !models.viscousByMass() ? lambdaI[i][c]/lambdaS[c] : w;
        }
        // s_i laplacian(mu_s, u_s) as s_i laplacian(mu_s, U_i) (implicit) plus
        // s_i laplacian(mu_s, u_s - U_i) (explicit).
        tEqn.ref() -= shareMu()*fvm::laplacian(muS, Us[i], "laplacian(mu,U." + s + ')');
        tEqn.ref() -=
            shareMu
           *(
                fvc::laplacian(muS, Umix - Us[i], "laplacian(mu,U." + s + ')')
              + fvc::div(muS*dev2(T(gradUmix)), "div(stress." + s + ')')
            )
          + shareLambda*fvc::grad(lambdaS*divPhiMix);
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
