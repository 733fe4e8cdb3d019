// Pressure from gas continuity (Eq. 2.1), d(eps rho)/dt + div(eps_f rho_f phi) = 0, with
// phi = phiHbyA - eps_f rAU_f snGrad(p) |Sf| and rho = rho_0 + psi p (equationOfState; psi = 0 for a
// constant density). The density change is implicit in p, rho_f is that of the last corrector.
{
    volScalarField rAU(1.0/UEqn.A());
    surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
    surfaceScalarField rhof("rhof", fvc::interpolate(rho));
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiForces("phiForces", alphaf*rAUf*rhof*(g & mesh.Sf()));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphaf*rAUf*rhof*fvc::ddtCorr(U, phi) + phiForces
    );

    surfaceScalarField Dp("Dp", alphaf*rAUf);
    constrainPressure(p, U, phiHbyA, Dp);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvc::ddt(alpha, rho) + fvc::div(alphaf*rhof*phiHbyA)
          - fvm::laplacian(alphaf*rhof*Dp, p)
        );
        if (coupling.compressible())
        {
            pEqn += psi*correction(fvm::ddt(alpha, p));
        }
        else
        {
            pEqn.setReference(pRefCell, pRefValue);
        }
        pEqn.solve();

        if (pimple.finalNonOrthogonalIter())
        {
            const surfaceScalarField pressureFlux(pEqn.flux()/(alphaf*rhof));  // -eps_f rAU_f snGrad(p)|Sf|
            phi = phiHbyA + pressureFlux;
            p.relax();
            U = HbyA + rAU*reconstructFlux((phiForces + pressureFlux)/rAUf);
            U.correctBoundaryConditions();
            alphaRhoPhi = alphaf*rhof*phi;
        }
    }
    coupling.correctGasDensity(p, rho);

    // Gas continuity error of this corrector, relative to the density.
    const volScalarField contErr((fvc::ddt(alpha, rho) + fvc::div(alphaRhoPhi))/rho);
    Info<< "gas continuity error: "
        << runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value() << endl;
}
