// Pressure from the total volume continuity div(alpha1_f phi1 + alpha2_f phi2) = 0
// with partial elimination of the drag on the faces.
//
// Face momentum of phase k (A_k = U_kEqn.A(), which holds beta; H_k = U_kEqn.H()):
//     A1 phi1 = X1 - alphaW1 snGrad(p)|Sf| + beta phi2
//     A2 phi2 = X2 - alphaW2 snGrad(p)|Sf| + beta phi1
//     X1 = A1 flux(H1/A1) + alpha1 rho_s ddtCorr1 + alphaW1 rho_s g.Sf - snGrad(Ps)|Sf|
//     X2 = A2 flux(H2/A2) + alpha2 rho_g ddtCorr2 + alphaW2 rho_g g.Sf
// (alphaW: the force weights below; alpha_f in the continuity sum: linear).
// ddtCorr_k is densePhase::faceDdtCorr (src/densePhaseSystem/faceDdtCorr.H):
// coefficient 1 (face momentum) where the phase is present (alpha_f >= 0.01),
// v1912's 1 - |phi - flux(U)|/|phi| elsewhere.  With v1912's coefficient
// everywhere a settled bed crept at 3e-3 m/s (staticBed) and the pressure
// drop of a bubbling bed was 7% above its weight.
// The 2x2 system is solved exactly for (phi1, phi2) (det = A1 A2 - beta^2
// = a1 a2 + beta (a1 + a2) > 0), so the drag is fully implicit and the time
// step is not limited by the drag relaxation time:
//     phi_k = phiStar_k - D_k snGrad(p)|Sf|,
//     phiStar1 = (A2 X1 + beta X2)/det,  D1 = (A2 alphaW1 + beta alphaW2)/det
//     phiStar2 = (A1 X2 + beta X1)/det,  D2 = (A1 alphaW2 + beta alphaW1)/det
// and the pressure equation is laplacian(alpha1 D1 + alpha2 D2, p) = div(phiStar).
{
    const surfaceScalarField alpha1f("alpha1f", fvc::interpolate(alpha1));
    const surfaceScalarField alpha2f("alpha2f", 1.0 - alpha1f);
    const surfaceScalarField ghf("ghf", g & mesh.Sf());

    // Face weights of the phase forces (gravity, -alpha grad p): the solids
    // fraction of the cell above the face (densePhase::gravityForceWeights).
    const surfaceScalarField alphaW1f
    (
        densePhase::gravityForceWeights(alpha1, alpha1f, ghf, mag(g).value())
    );
    const surfaceScalarField alphaW2f("alphaW2f", 1.0 - alphaW1f);
    const surfaceScalarField betaf("betaf", fvc::interpolate(beta));

    const volScalarField A1(U1Eqn.A());
    const volScalarField A2(U2Eqn.A());
    const surfaceScalarField A1f("A1f", fvc::interpolate(A1));
    const surfaceScalarField A2f("A2f", fvc::interpolate(A2));
    const volVectorField HbyA1("HbyA1", U1Eqn.H()/A1);
    const volVectorField HbyA2("HbyA2", U2Eqn.H()/A2);

    const surfaceScalarField X1
    (
        "X1",
        A1f*fvc::flux(HbyA1)
      + fvc::interpolate(rhoS*alphaEff1)*densePhase::faceDdtCorr(U1, phi1, alpha1f, 1e-2)
      + alphaW1f*rhoS*ghf
      - fvc::snGrad(Ps)*mesh.magSf()
    );
    const surfaceScalarField X2
    (
        "X2",
        A2f*fvc::flux(HbyA2)
      + fvc::interpolate(rhoG*alpha2)*densePhase::faceDdtCorr(U2, phi2, alpha2f, 1e-2)
      + alphaW2f*rhoG*ghf
    );

    // The 2x2 face system, solved by the phase-system core
    // (src/densePhaseSystem/facePartialElimination.H).
    PtrList<surfaceScalarField> phiStarK, DK, selfK;
    {
        // The solids-stress force acts on the solids alone: Y = (1, 0).
        const surfaceScalarField one("one", 0*alpha1f + 1.0);
        const surfaceScalarField zero("zero", 0*alpha1f);
        UPtrList<const surfaceScalarField> Ak(2), Xk(2), Wk(2), Yk(2);
        Ak.set(0, &A1f); Ak.set(1, &A2f);
        Xk.set(0, &X1); Xk.set(1, &X2);
        Wk.set(0, &alphaW1f); Wk.set(1, &alphaW2f);
        Yk.set(0, &one); Yk.set(1, &zero);
        densePhase::faceCoupling coupling(2);
        coupling.set(0, 1, betaf);
        densePhase::facePartialElimination(Ak, coupling, Xk, Wk, Yk, phiStarK, DK, selfK);
    }
    const surfaceScalarField& phiStar1 = phiStarK[0];
    const surfaceScalarField& phiStar2 = phiStarK[1];
    const surfaceScalarField& D1 = DK[0];
    const surfaceScalarField& D2 = DK[1];
    const surfaceScalarField Dmix("Dmix", alpha1f*D1 + alpha2f*D2);
    surfaceScalarField phiStar("phiStar", alpha1f*phiStar1 + alpha2f*phiStar2);

    // Solids flux sensitivity to the Ps force, for the implicit alpha correction.
    rA1Pf = selfK[0];

    // Patches with prescribed phase velocities (walls, inlets): the gas
    // momentum normal to the face sets snGrad(p) (gas hydrostatics plus the
    // drag at the face), and phiStar is set so that the mixture flux there
    // is exactly alpha1_f U1_b.Sf + alpha2_f U2_b.Sf.
    for (const label patchi : fixedFluxPatches)
    {
        const fvsPatchScalarField& magSfp = mesh.magSf().boundaryField()[patchi];
        const vectorField& Sfp = mesh.Sf().boundaryField()[patchi];
        const scalarField phi1b(U1.boundaryField()[patchi] & Sfp);
        const scalarField phi2b(U2.boundaryField()[patchi] & Sfp);
        const scalarField& a1b = alpha1f.boundaryField()[patchi];
        const scalarField& a2b = alpha2f.boundaryField()[patchi];
        const scalarField snGradp
        (
            (a2b*rhoG.value()*ghf.boundaryField()[patchi]
           + betaf.boundaryField()[patchi]*(phi1b - phi2b))
           /(max(a2b, 1e-6)*magSfp)
        );
        refCast<fixedFluxPressureFvPatchScalarField>(p.boundaryFieldRef()[patchi])
            .updateSnGrad(snGradp);
        phiStar.boundaryFieldRef()[patchi] =
            a1b*phi1b + a2b*phi2b + Dmix.boundaryField()[patchi]*snGradp*magSfp;
    }

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(Dmix, p) == fvc::div(phiStar)
        );
        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve();

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiStar - pEqn.flux();

            const surfaceScalarField snGradpSf(fvc::snGrad(p)*mesh.magSf());
            phi1 = phiStar1 - D1*snGradpSf;
            phi2 = phiStar2 - D2*snGradpSf;
            for (const label patchi : fixedFluxPatches)
            {
                const vectorField& Sfp = mesh.Sf().boundaryField()[patchi];
                phi1.boundaryFieldRef()[patchi] = U1.boundaryField()[patchi] & Sfp;
                phi2.boundaryFieldRef()[patchi] = U2.boundaryField()[patchi] & Sfp;
            }
            // One value per processor face for the fluxes carried to the next step.
            densePhase::syncProcessorFlux(phi);
            densePhase::syncProcessorFlux(phi1);
            densePhase::syncProcessorFlux(phi2);
        }
    }

    U1 = reconstructFlux(phi1);
    U1.correctBoundaryConditions();
    U2 = reconstructFlux(phi2);
    U2.correctBoundaryConditions();
    const scalar maxU1 = gMax(mag(U1)().primitiveField());
    const scalar maxU2 = gMax(mag(U2)().primitiveField());
    densePhase::checkVelocityLimit(runTime, maxU1, maxU2, models.velocityLimit(), "constant/tfmProperties");

    alphaPhi2 = phi - alphaPhi1;

    Info<< "mixture continuity error: "
        << runTime.deltaTValue()*gMax(mag(fvc::div(phi))().primitiveField())
        << " max|U.solids| " << maxU1
        << " max|U.gas| " << maxU2
        << endl;
}
