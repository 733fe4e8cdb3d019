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

    surfaceScalarField Gamma
    (
        "Gamma.solids",
        fvc::interpolate(alpha1)*rA1Pf*fvc::interpolate(pPrime)
    );
    // No solids-pressure flux through walls, inlets or outlets.
    forAll(Gamma.boundaryField(), patchi)
    {
        if (!Gamma.boundaryField()[patchi].coupled())
        {
            Gamma.boundaryFieldRef()[patchi] = 0;
        }
    }

    fvScalarMatrix alpha1Eqn
    (
        fvm::ddt(alpha1) - fvc::ddt(alpha1)
      - fvm::laplacian(Gamma, alpha1, "laplacian(Gamma,alpha.solids)")
      + fvc::laplacian(Gamma, alpha10, "laplacian(Gamma,alpha.solids)")
    );
    alpha1Eqn.solve();

    // The correction flux, from the same discretisation as the matrix.
    alphaPhi1 +=
        -Gamma*fvc::snGrad(alpha1 - alpha10, "snGrad(alpha.solids)")*mesh.magSf();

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
