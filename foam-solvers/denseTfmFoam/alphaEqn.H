// Solids continuity (T4-2, constant rho_s): d(alpha1)/dt + div(alpha1 phi1) = 0.
// The three stages are the phase-system core's (src/densePhaseSystem/
// solidsContinuity.H), shared with denseMfmFoam:
// 1. explicit MULES step with the solids flux of the last pressure solve,
//    bounded to [0, alphaMax] (limited high-order flux, scheme
//    div(phi.solids,alpha.solids) in fvSchemes);
// 2. implicit solids-pressure correction: phi1 carries -grad(Ps) at the old
//    alpha; the change of that term to the new alpha is made implicit,
//        (a - a*)/dt = laplacian(G, a) - laplacian(G, a_old),
//        G = alpha1_f (A2/det)_f pPrime_f
//    ((A2/det)_f the face sensitivity of phi1 to the Ps force, from pEqn.H),
//    which is what keeps the packing stable at large dPs/dalpha;
//    Its flux is limited face by face so that 0 <= alpha1 <= alphaMax holds
//    after it (the MULES step alone bounds the explicit part);
// 3. alpha1 = alpha1_old - dt div(alphaPhi1) from the final fluxes, so that
//    the solids volume is conserved to round-off whatever the solver
//    tolerance.
{
    const scalarField alphaMaxCells(mesh.nCells(), alphaMax);
    densePhase::explicitSolidsStep(alpha1, phi1, phi, alphaPhi1, alphaMaxCells);

    surfaceScalarField Gamma
    (
        "Gamma.solids",
        fvc::interpolate(alpha1)*rA1Pf*fvc::interpolate(pPrime)
    );
    UPtrList<volScalarField> alphas(1);
    alphas.set(0, &alpha1);
    UPtrList<surfaceScalarField> alphaPhis(1);
    alphaPhis.set(0, &alphaPhi1);
    UPtrList<surfaceScalarField> Gammas(1);
    Gammas.set(0, &Gamma);
    const label nLimited =
        densePhase::implicitSolidsPressureCorrection(alphas, alphaPhis, Gammas, alphaMaxCells);
    if (nLimited)
    {
        Info<< "alpha.solids: solids-pressure correction limited on "
            << nLimited << " faces" << endl;
    }

    alpha2 = 1.0 - alpha1;
    alphaPhi2 = phi - alphaPhi1;

    Info<< "alpha.solids: min " << gMin(alpha1.primitiveField())
        << " max " << gMax(alpha1.primitiveField())
        << " solids volume " << setprecision(16)
        << gSum(alpha1.primitiveField()*mesh.V().field())
        << " gas volume " << gSum(alpha2.primitiveField()*mesh.V().field())
        << setprecision(6) << endl;
}
