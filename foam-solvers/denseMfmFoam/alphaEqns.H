// Species continuity (mfm-closures.md (C_i), constant rho_i):
//     d(alpha_i)/dt + div(alpha_i phi_i) = 0,
// by the phase-system core (src/densePhaseSystem/solidsContinuity.H):
// an explicit MULES step per species bounded to [0, eps_max], then the
// implicit solids-pressure correction with
//     Gamma_i = alpha_s,f R_i,f P'_f,   P' = sum_k w_k dP/d alpha_k,
// R_i the face response of phi_i to the normal-stress force shared as y_j on
// all species (y_j: the stiffness shares of x_j grad p_s + w_j grad P_f,
// updateClosures.H; facePartialElimination.H), and the change of P taken at the
// cell's composition (w_k = alpha_k/alpha_s), delta P = P' delta alpha_i/w_i.
// For N identical species every Gamma_i is the same, so they stay
// proportional; for N = 1 it is denseTfmFoam's Gamma.  Limited so that no cell
// loses more of a species than it holds and the inflow of all species
// never fills a cell past eps_max; the final alpha_i come from the final
// fluxes, so every species volume is conserved to round-off.
{
    const scalarField alphaMaxCells(maxPackingField.primitiveField());
    for (label i = 0; i < nSpecies; ++i)
    {
        densePhase::explicitSolidsStep(alphas[i], phis[i], phi, alphaPhis[i], alphaMaxCells);
    }

    // Total after the MULES step (alpha*), as the TFM's Gamma uses alpha*.
    alphaS = alphas[0];
    for (label i = 1; i < nSpecies; ++i)
    {
        alphaS += alphas[i];
    }

    // P' = sum_k w_k dP/d alpha_k at the cell composition.
    volScalarField pPrimeMix("pPrime.solids", 0*dPdAlpha[0]);
    forAll(pPrimeMix, c)
    {
        const scalar a = alphaS[c];
        for (label k = 0; k < nSpecies; ++k)
        {
            const scalar w = a > 0 ? max(alphas[k][c], 0.0)/a : 1.0/nSpecies;
            pPrimeMix[c] += w*dPdAlpha[k][c];
        }
    }
    pPrimeMix.correctBoundaryConditions();
    const surfaceScalarField alphaSf(fvc::interpolate(alphaS));
    const surfaceScalarField pPrimeMixf(fvc::interpolate(pPrimeMix));

    PtrList<surfaceScalarField> Gammas(nSpecies);
    UPtrList<volScalarField> alphaRefs(nSpecies);
    UPtrList<surfaceScalarField> alphaPhiRefs(nSpecies), GammaRefs(nSpecies);
    for (label i = 0; i < nSpecies; ++i)
    {
        Gammas.set
        (
            i,
            new surfaceScalarField
            (
                "Gamma." + speciesNames[i],
                alphaSf*selfSensitivity[i]*pPrimeMixf
            )
        );
        alphaRefs.set(i, &alphas[i]);
        alphaPhiRefs.set(i, &alphaPhis[i]);
        GammaRefs.set(i, &Gammas[i]);
    }
    const label nLimited =
        densePhase::implicitSolidsPressureCorrection(alphaRefs, alphaPhiRefs, GammaRefs, alphaMaxCells);
    if (nLimited)
    {
        Info<< "species: solids-pressure correction limited on " << nLimited << " faces" << endl;
    }

    alphaS = alphas[0];
    for (label i = 1; i < nSpecies; ++i)
    {
        alphaS += alphas[i];
    }
    alphaG = 1.0 - alphaS;
    alphaPhiG = phi;
    for (label i = 0; i < nSpecies; ++i)
    {
        alphaPhiG -= alphaPhis[i];
    }

    for (label i = 0; i < nSpecies; ++i)
    {
        Info<< "alpha." << speciesNames[i] << ": min " << gMin(alphas[i].primitiveField())
            << " max " << gMax(alphas[i].primitiveField())
            << " volume " << setprecision(16)
            << gSum(alphas[i].primitiveField()*mesh.V().field()) << setprecision(6) << endl;
    }
    // The per-species bounds do not bound the total: count every cell the
    // step left above its eps_max (the frictional stress is what holds a
    // packed bed; docs/mfm.md), never silently.
    {
        label nOver = 0;
        scalar worst = 0;
        forAll(alphaS, c)
        {
            if (alphaS[c] > maxPackingField[c] + 1e-9)
            {
                ++nOver;
                worst = max(worst, alphaS[c] - maxPackingField[c]);
            }
        }
        reduce(nOver, sumOp<label>());
        reduce(worst, maxOp<scalar>());
        if (nOver)
        {
            overPackedCells += nOver;
            Info<< "alpha.solids above eps_max in " << nOver << " cells (by up to " << worst << ")" << endl;
        }
    }

    Info<< "alpha.solids: min " << gMin(alphaS.primitiveField())
        << " max " << gMax(alphaS.primitiveField())
        << " solids volume " << setprecision(16)
        << gSum(alphaS.primitiveField()*mesh.V().field())
        << " gas volume " << gSum(alphaG.primitiveField()*mesh.V().field())
        << setprecision(6) << endl;
}
