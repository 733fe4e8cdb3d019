// Mixture granular energy (mfm-closures.md (3.2), §10), theta in J:
//   (3/2)[d(n theta)/dt + div(n theta u)] = div(kappa_s grad theta)
//       - p_s div u_s + lambda_s (div u_s)^2 + 2 mu_s devD:devD
//       - gamma_0 + gamma_1 div u_s - 3 theta sum_i beta_i/m_i
// n = sum_i n_i, transported with the number flux sum_i alphaPhi_i/v_i.
// Linearised in theta like denseTfmFoam's ThetaEqn.H: p_s and gamma_1 are
// implicit (SuSp, with the closures' p_s/theta and gamma_1/theta), gamma_0
// is Sp(gamma_0/theta), the viscous production and kappa_s at the current
// theta.  The optional diffusion-work term is not included (mfm-closures.md
// §3: "default off").  For one species this is the TFM equation times m.
{
    const volSymmTensorField D(symm(fvc::grad(Umix)));
    const volScalarField divU(tr(D));

    surfaceScalarField nPhi("nPhi", alphaPhis[0]/models.particleVolume(0));
    volScalarField nEff("nEff", max(alphas[0], dimensionedScalar("residualAlpha", dimless, residualAlpha))/models.particleVolume(0));
    for (label i = 1; i < nSpecies; ++i)
    {
        nPhi += alphaPhis[i]/models.particleVolume(i);
        nEff += max(alphas[i], dimensionedScalar("residualAlpha", dimless, residualAlpha))/models.particleVolume(i);
    }
    nPhi.dimensions().reset(dimVolume/dimTime/dimVolume);
    nEff.dimensions().reset(dimless/dimVolume);

    fvScalarMatrix ThetaEqn
    (
        1.5*
        (
            nEff()*fvm::ddt(Theta)
          + fvm::div(nPhi, Theta, "div(nPhi,Theta)")
          - fvm::Sp(fvc::div(nPhi), Theta)
        )
      - fvm::laplacian(kappaS, Theta, "laplacian(kappa,Theta)")
      + fvm::SuSp((psByTheta - gamma1ByTheta)*divU, Theta)
      + fvm::Sp(3*betaByMass + gamma0ByTheta, Theta)
     ==
        lambdaS*sqr(divU) + 2*muS*(dev(D) && dev(D))
    );
    ThetaEqn.relax();
    ThetaEqn.solve();
    Theta.max(dimensionedScalar(Theta.dimensions(), Zero));
    label nCapped = 0;
    forAll(Theta, c)
    {
        if (Theta[c] > models.thetaMax())
        {
            Theta[c] = models.thetaMax();
            ++nCapped;
        }
    }
    thetaCapped.add(nCapped);
    Theta.correctBoundaryConditions();
}
Info<< "Theta: min " << gMin(Theta.primitiveField()) << " max " << gMax(Theta.primitiveField())
    << " mean " << setprecision(12) << Theta.weightedAverage(mesh.V()).value() << setprecision(6) << " J" << endl;
