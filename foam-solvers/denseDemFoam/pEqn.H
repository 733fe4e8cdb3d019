// Pressure from gas continuity d(eps)/dt + div(eps_f phi) = 0 with phi = phiHbyA - eps_f rAU_f snGrad(p)/rho.
{
    volScalarField rAU(1.0/UEqn.A());
    surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiForces("phiForces", alphaf*rAUf*(g & mesh.Sf()));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphaf*rAUf*fvc::ddtCorr(U, phi) + phiForces
    );

    surfaceScalarField Dp("Dp", alphaf*rAUf/rhoGas);
    constrainPressure(p, U, phiHbyA, Dp);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphaf*Dp, p)
         ==
            fvc::ddt(alpha) + fvc::div(alphaf*phiHbyA)
        );
        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve();

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/alphaf;
            p.relax();
            U = HbyA + rAU*fvc::reconstruct((phiForces - pEqn.flux()/alphaf)/rAUf);
            U.correctBoundaryConditions();
        }
    }
    alphaPhi = alphaf*phi;

    // Gas continuity error of this corrector.
    const volScalarField contErr(fvc::ddt(alpha) + fvc::div(alphaPhi));
    Info<< "gas continuity error: "
        << runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value() << endl;
}
