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

    // Faces with a prescribed flux (fixedFluxPressure: the inlet, walls): the face momentum balance of the
    // boundary cell P (Eq. 2.2 at the face), eps_P dp/dn = -Ksl_P (u_b - Us_P).n + eps_P rho g.n, with
    // u_b = U_b eps_b/eps_P the face flux as an interstitial velocity of the cell. Without it
    // constrainHbyA (HbyA = U_b) leaves only the gas head at the face, and the lowest cell row of a bed on
    // the distributor held half the bed's pressure gradient (tests/denseDemFoam/umfRamp/README.md). The
    // face flux itself stays U_b.S: only the boundary pressure changes.
    forAll(p.boundaryField(), patchi)
    {
        if (isA<fixedFluxPressureFvPatchScalarField>(p.boundaryField()[patchi]))
        {
            const scalarField alphaP(alpha.boundaryField()[patchi].patchInternalField());
            const scalarField& alphaB = alpha.boundaryField()[patchi];
            const vectorField uB(U.boundaryField()[patchi]*alphaB/alphaP);
            phiHbyA.boundaryFieldRef()[patchi] -=
                alphaB*rAUf.boundaryField()[patchi]*Ksl.boundaryField()[patchi]/alphaP
               *((uB - Us.boundaryField()[patchi]) & mesh.Sf().boundaryField()[patchi]);
        }
    }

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
            // The face forces per unit volume for the cell velocity. On the prescribed-flux faces the gas
            // fraction of the force is the cell's, eps_P, not the face's (the inlet's eps_b = 1): gas and
            // particles of the boundary cell then share the face pressure force as eps_P : 1 - eps_P,
            // as in the interior, and the bed's momentum balance closes with the face pressure.
            surfaceScalarField faceForces((phiForces + pressureFlux)/rAUf);
            forAll(p.boundaryField(), patchi)
            {
                if (isA<fixedFluxPressureFvPatchScalarField>(p.boundaryField()[patchi]))
                {
                    faceForces.boundaryFieldRef()[patchi] *=
                        alpha.boundaryField()[patchi].patchInternalField()/alpha.boundaryField()[patchi];
                }
            }
            U = HbyA + rAU*reconstructFlux(faceForces);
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
