// Pressure from the total volume continuity div(sum_k alpha_k,f phi_k) = 0,
// with the drag and the solid-solid friction partially eliminated on the
// faces for gas + N species (phase-system core, facePartialElimination.H):
//     (A_i + sum_j K_ij) phi_i - beta_i phi_g - sum_j K_ij phi_j = X_i - alphaW_i snGrad(p)|Sf|
//     (A_i of the cell matrix holds beta_i, not the friction: UEqns.H)
//     A_g phi_g - sum_i beta_i phi_i             = X_g - alphaW_g snGrad(p)|Sf|
//     X_i = A_i flux(H_i/A_i) + alpha_i rho_i ddtCorr_i + alphaW_i rho_i g.Sf
//     (ddtCorr: densePhase::faceDdtCorr, src/densePhaseSystem/faceDdtCorr.H)
//           - snGrad(n_i theta)|Sf| - x_i,f snGrad(p_s - n theta)|Sf| - w_i,f snGrad(P_f)|Sf|
//           (w_i the mass fraction, or x_i with frictionalStressShare numberFraction)
//           (one species: - snGrad(p_s + P_f)|Sf|, the TFM's term)
//     X_g = A_g flux(H_g/A_g) + alpha_g rho_g ddtCorr_g + alphaW_g rho_g g.Sf
// giving phi_k = phiStar_k - D_k snGrad(p)|Sf| and the pressure equation
// laplacian(sum alpha_k,f D_k, p) = div(sum alpha_k,f phiStar_k).
// For one species this is denseTfmFoam's pEqn.H term by term.
{
    const label M = nSpecies + 1;
    const surfaceScalarField ghf("ghf", g & mesh.Sf());

    PtrList<surfaceScalarField> alphafs(M), alphaWs(M), Afs(M), Xs(M), couplingFields(M*M);
    surfaceScalarField alphaGf("alphaGf", 1.0 - fvc::interpolate(alphas[0]));
    surfaceScalarField alphaWG("alphaWG", alphaGf);
    for (label i = 0; i < nSpecies; ++i)
    {
        alphafs.set(i, new surfaceScalarField("alphaf." + speciesNames[i], fvc::interpolate(alphas[i])));
        if (i > 0)
        {
            alphaGf -= alphafs[i];
        }
        alphaWs.set(i, densePhase::gravityForceWeights(alphas[i], alphafs[i], ghf, mag(g).value()).ptr());
    }
    alphafs.set(nSpecies, new surfaceScalarField("alphaf.gas", alphaGf));
    alphaWG = 1.0 - alphaWs[0];
    for (label i = 1; i < nSpecies; ++i)
    {
        alphaWG -= alphaWs[i];
    }
    alphaWs.set(nSpecies, new surfaceScalarField("alphaW.gas", alphaWG));

    const surfaceScalarField snGradPsSf(fvc::snGrad(Ps)*mesh.magSf());
    // The excess kinetic stress is shared by number fraction (G_i completes it to Pi_i), the
    // frictional stress by mass fraction (docs/mfm.md: an x_i share of P_f drove segregation).
    const surfaceScalarField snGradPexSf(fvc::snGrad(Pex - Pfric)*mesh.magSf());
    const surfaceScalarField snGradPfSf(fvc::snGrad(Pfric)*mesh.magSf());
    PtrList<volScalarField> As(M);
    for (label i = 0; i < nSpecies; ++i)
    {
        As.set(i, new volScalarField(UsEqns[i].A()));
        Afs.set(i, new surfaceScalarField("Af." + speciesNames[i], fvc::interpolate(As[i])));
        const volVectorField HbyA("HbyA." + speciesNames[i], UsEqns[i].H()/As[i]);
        Xs.set
        (
            i,
            new surfaceScalarField
            (
                "X." + speciesNames[i],
                Afs[i]*fvc::flux(HbyA)
              + fvc::interpolate(rhos[i]*alphaEffs[i])*densePhase::faceDdtCorr(Us[i], phis[i], alphafs[i], 1e-2)
              + alphaWs[i]*rhos[i]*ghf
              - (
                    nSpecies == 1
                  ? tmp<surfaceScalarField>(snGradPsSf)
                  : fvc::snGrad(idealPressure[i])*mesh.magSf()
                  + fvc::interpolate(numberFraction[i])*snGradPexSf
                  + fvc::interpolate(frictionShare[i])*snGradPfSf
                )
            )
        );
    }
    As.set(nSpecies, new volScalarField(UgEqn.A()));
    Afs.set(nSpecies, new surfaceScalarField("Af.gas", fvc::interpolate(As[nSpecies])));
    {
        const volVectorField HbyA("HbyA.gas", UgEqn.H()/As[nSpecies]);
        Xs.set
        (
            nSpecies,
            new surfaceScalarField
            (
                "X.gas",
                Afs[nSpecies]*fvc::flux(HbyA)
              + fvc::interpolate(rhoG*alphaG)*densePhase::faceDdtCorr(Ug, phiG, alphafs[nSpecies], 1e-2)
              + alphaWs[nSpecies]*rhoG*ghf
            )
        );
    }

    densePhase::faceCoupling coupling(M);
    PtrList<surfaceScalarField> betafs(nSpecies);
    for (label i = 0; i < nSpecies; ++i)
    {
        betafs.set(i, new surfaceScalarField("betaf." + speciesNames[i], fvc::interpolate(betas[i])));
        coupling.set(i, nSpecies, betafs[i]);
        for (label j = i + 1; j < nSpecies; ++j)
        {
            couplingFields.set
            (
                i*M + j,
                new surfaceScalarField("Kf", fvc::interpolate(friction[i*nSpecies + j]))
            );
            coupling.set(i, j, couplingFields[i*M + j]);
        }
    }

    // The friction's own part sum_j K_ij phi_i joins the face diagonal.
    for (label i = 0; i < nSpecies; ++i)
    {
        for (label j = 0; j < nSpecies; ++j)
        {
            if (j != i)
            {
                Afs[i] += couplingFields[min(i, j)*M + max(i, j)];
            }
        }
    }

    // The solids normal stress acts on the species as x_i grad(p_s) + w_i grad(P_f): its
    // stiffness is shared as Y_i = y_i,f (updateClosures.H).
    PtrList<surfaceScalarField> stressShare(M);
    for (label i = 0; i < nSpecies; ++i)
    {
        stressShare.set(i, new surfaceScalarField("Y." + speciesNames[i], fvc::interpolate(stressShareCell[i])));
    }
    if (nSpecies == 1)
    {
        stressShare[0] = 0*stressShare[0] + 1.0;
    }
    stressShare.set(nSpecies, new surfaceScalarField("Y.gas", 0*alphaGf));

    PtrList<surfaceScalarField> phiStarK, DK, selfK;
    {
        UPtrList<const surfaceScalarField> Ak(M), Xk(M), Wk(M), Yk(M);
        for (label k = 0; k < M; ++k)
        {
            Ak.set(k, &Afs[k]);
            Xk.set(k, &Xs[k]);
            Wk.set(k, &alphaWs[k]);
            Yk.set(k, &stressShare[k]);
        }
        densePhase::facePartialElimination(Ak, coupling, Xk, Wk, Yk, phiStarK, DK, selfK);
    }

    surfaceScalarField Dmix("Dmix", alphafs[0]*DK[0]);
    surfaceScalarField phiStar("phiStar", alphafs[0]*phiStarK[0]);
    for (label k = 1; k < M; ++k)
    {
        Dmix += alphafs[k]*DK[k];
        phiStar += alphafs[k]*phiStarK[k];
    }
    for (label i = 0; i < nSpecies; ++i)
    {
        selfSensitivity[i] = selfK[i];
    }

    // Patches with prescribed phase velocities (walls, inlets): the gas
    // momentum normal to the face sets snGrad(p) (gas hydrostatics plus the
    // drag at the face), and phiStar makes the mixture flux there exactly
    // sum_k alpha_k,f U_k,b.Sf.
    for (const label patchi : fixedFluxPatches)
    {
        const fvsPatchScalarField& magSfp = mesh.magSf().boundaryField()[patchi];
        const vectorField& Sfp = mesh.Sf().boundaryField()[patchi];
        const scalarField phiGb(Ug.boundaryField()[patchi] & Sfp);
        const scalarField& aGb = alphafs[nSpecies].boundaryField()[patchi];
        scalarField dragb(aGb.size(), 0.0);
        scalarField mixb(aGb*phiGb);
        for (label i = 0; i < nSpecies; ++i)
        {
            const scalarField phib(Us[i].boundaryField()[patchi] & Sfp);
            dragb += betafs[i].boundaryField()[patchi]*(phib - phiGb);
            mixb += alphafs[i].boundaryField()[patchi]*phib;
        }
        const scalarField snGradp
        (
            (aGb*rhoG.value()*ghf.boundaryField()[patchi] + dragb)/(max(aGb, 1e-6)*magSfp)
        );
        refCast<fixedFluxPressureFvPatchScalarField>(p.boundaryFieldRef()[patchi])
            .updateSnGrad(snGradp);
        phiStar.boundaryFieldRef()[patchi] = mixb + Dmix.boundaryField()[patchi]*snGradp*magSfp;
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
            for (label i = 0; i < nSpecies; ++i)
            {
                phis[i] = phiStarK[i] - DK[i]*snGradpSf;
            }
            phiG = phiStarK[nSpecies] - DK[nSpecies]*snGradpSf;
            for (const label patchi : fixedFluxPatches)
            {
                const vectorField& Sfp = mesh.Sf().boundaryField()[patchi];
                for (label i = 0; i < nSpecies; ++i)
                {
                    phis[i].boundaryFieldRef()[patchi] = Us[i].boundaryField()[patchi] & Sfp;
                }
                phiG.boundaryFieldRef()[patchi] = Ug.boundaryField()[patchi] & Sfp;
            }
            // One value per processor face for the fluxes carried to the next
            // step (src/densePhaseSystem/processorInterfaces.H).
            densePhase::syncProcessorFlux(phi);
            for (label i = 0; i < nSpecies; ++i)
            {
                densePhase::syncProcessorFlux(phis[i]);
            }
            densePhase::syncProcessorFlux(phiG);
        }
    }

    scalar maxUs = 0;
    for (label i = 0; i < nSpecies; ++i)
    {
        Us[i] = reconstructFlux(phis[i]);
        Us[i].correctBoundaryConditions();
        maxUs = max(maxUs, gMax(mag(Us[i])().primitiveField()));
    }
    Ug = reconstructFlux(phiG);
    Ug.correctBoundaryConditions();
    const scalar maxUg = gMax(mag(Ug)().primitiveField());
    densePhase::checkVelocityLimit
    (
        runTime, maxUs, maxUg, models.velocityLimit(), "constant/mfmProperties"
    );

    alphaPhiG = phi;
    for (label i = 0; i < nSpecies; ++i)
    {
        alphaPhiG -= alphaPhis[i];
    }

    Info<< "mixture continuity error: "
        << runTime.deltaTValue()*gMax(mag(fvc::div(phi))().primitiveField())
        << " max|U.species| " << maxUs
        << " max|U.gas| " << gMax(mag(Ug)().primitiveField())
        << endl;
}
