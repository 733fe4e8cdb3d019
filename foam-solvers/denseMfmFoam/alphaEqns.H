// Species continuity (mfm-closures.md (C_i), constant rho_i):
//     d(alpha_i)/dt + div(alpha_i phi_i) = 0,
// by the phase-system core (src/densePhaseSystem/solidsContinuity.H):
// an explicit MULES step per species bounded to [0, eps_max], then the
// implicit solids-pressure correction with
//     Gamma_i = alpha_i,f S_i,f (x_i dP/d alpha_i)_f
// (S_i the face sensitivity of phi_i to a force on species i, x_i grad P
// the share of the normal stress on species i), limited so that no cell
// loses more of a species than it holds and the inflow of all species
// never fills a cell past eps_max; the final alpha_i come from the final
// fluxes, so every species volume is conserved to round-off.
{
    const scalarField alphaMaxCells(maxPackingField.primitiveField());
    for (label i = 0; i < nSpecies; ++i)
    {
        densePhase::explicitSolidsStep(alphas[i], phis[i], alphaPhis[i], alphaMaxCells);
    }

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
                fvc::interpolate(alphas[i])*selfSensitivity[i]
               *fvc::interpolate(numberFraction[i]*dPdAlpha[i])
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
    alphaS.correctBoundaryConditions();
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
    Info<< "alpha.solids: min " << gMin(alphaS.primitiveField())
        << " max " << gMax(alphaS.primitiveField())
        << " solids volume " << setprecision(16)
        << gSum(alphaS.primitiveField()*mesh.V().field())
        << " gas volume " << gSum(alphaG.primitiveField()*mesh.V().field())
        << setprecision(6) << endl;
}
