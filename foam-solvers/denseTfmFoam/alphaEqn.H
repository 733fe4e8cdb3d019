// Solids continuity (T4-2, constant rho_s): d(alpha1)/dt + div(alpha1 phi1) = 0.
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
    const volScalarField alpha10(alpha1.oldTime());

    alphaPhi1 = fvc::flux(phi1, alpha1, "div(phi.solids,alpha.solids)");
    MULES::explicitSolve
    (
        geometricOneField(),
        alpha1,
        phi1,
        alphaPhi1,
        zeroField(),
        zeroField(),
        scalarField(mesh.nCells(), alphaMax),
        scalarField(mesh.nCells(), 0.0)
    );
    const scalarField alphaStar(alpha1.primitiveField());

    surfaceScalarField Gamma
    (
        "Gamma.solids",
        fvc::interpolate(alpha1)*rA1Pf*fvc::interpolate(pPrime)
    );
    // No solids-pressure flux through any patch (cyclics included, so the
    // matrix and the limited fluxes below stay one discretisation).
    forAll(Gamma.boundaryField(), patchi)
    {
        Gamma.boundaryFieldRef()[patchi] = 0;
    }

    fvScalarMatrix alpha1Eqn
    (
        fvm::ddt(alpha1) - fvc::ddt(alpha1)
      - fvm::laplacian(Gamma, alpha1, "laplacian(Gamma,alpha.solids)")
      + fvc::laplacian(Gamma, alpha10, "laplacian(Gamma,alpha.solids)")
    );
    alpha1Eqn.solve();

    // The correction flux, from the same discretisation as the matrix ...
    surfaceScalarField alphaPhiCorr
    (
        "alphaPhiCorr",
        -Gamma*fvc::snGrad(alpha1 - alpha10, "snGrad(alpha.solids)")*mesh.magSf()
    );

    // ... limited (one Zalesak-type pass) so that no cell loses more solids
    // than the MULES step left in it, nor gains more than fills it to
    // maxPacking: 0 <= alpha1 <= alphaMax after the correction.
    {
        const scalar dt = runTime.deltaTValue();
        const scalarField& V = mesh.V().field();
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        scalarField& F = alphaPhiCorr.primitiveFieldRef();
        scalarField qOut(mesh.nCells(), 0.0), qIn(mesh.nCells(), 0.0);
        forAll(F, facei)
        {
            const label from = F[facei] > 0 ? own[facei] : nei[facei];
            const label to = F[facei] > 0 ? nei[facei] : own[facei];
            qOut[from] += mag(F[facei]);
            qIn[to] += mag(F[facei]);
        }
        const scalarField& aStar = alphaStar;
        scalarField lOut(mesh.nCells(), 1.0), lIn(mesh.nCells(), 1.0);
        forAll(lOut, celli)
        {
            if (qOut[celli] > 0)
            {
                lOut[celli] = min(1.0, max(aStar[celli], 0.0)*V[celli]/(dt*qOut[celli]));
            }
            if (qIn[celli] > 0)
            {
                lIn[celli] = min(1.0, max(alphaMax - aStar[celli], 0.0)*V[celli]/(dt*qIn[celli]));
            }
        }
        label nLimited = 0;
        forAll(F, facei)
        {
            const label from = F[facei] > 0 ? own[facei] : nei[facei];
            const label to = F[facei] > 0 ? nei[facei] : own[facei];
            const scalar lambda = min(lOut[from], lIn[to]);
            if (lambda < 1)
            {
                ++nLimited;
                F[facei] *= lambda;
            }
        }
        reduce(nLimited, sumOp<label>());
        if (nLimited)
        {
            Info<< "alpha.solids: solids-pressure correction limited on "
                << nLimited << " faces" << endl;
        }
    }
    alphaPhi1 += alphaPhiCorr;

    // Final alpha from the final fluxes (a* is alpha10 - dt div(MULES flux)).
    alpha1.primitiveFieldRef() =
        alpha10.primitiveField()
      - runTime.deltaTValue()*fvc::surfaceIntegrate(alphaPhi1)().primitiveField();
    alpha1.correctBoundaryConditions();

    alpha2 = 1.0 - alpha1;
    alphaPhi2 = phi - alphaPhi1;

    Info<< "alpha.solids: min " << gMin(alpha1.primitiveField())
        << " max " << gMax(alpha1.primitiveField())
        << " solids volume " << setprecision(16)
        << gSum(alpha1.primitiveField()*mesh.V().field())
        << " gas volume " << gSum(alpha2.primitiveField()*mesh.V().field())
        << setprecision(6) << endl;
}
