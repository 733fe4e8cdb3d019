/*---------------------------------------------------------------------------*\
Application
    denseTfmFoam

Description
    Two-Fluid Model (Euler-Euler) solver for dense gas-fluidized beds with
    the kinetic theory of granular flow (Olaofe 2013, models.md §3, Table
    4.4): incompressible gas + one solids phase; solids continuity bounded
    by MULES with an implicit solids-pressure correction; phase momentum
    with -alpha_k grad p, -grad P_s, the KTGF viscous stress and drag by
    name, the drag partially eliminated on the faces; pressure from the
    total volume continuity; granular temperature algebraic or transported.
    Every closure is the closures library's (coupling/closures), selected by
    name in constant/tfmProperties.  docs/tfm.md.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "MULES.H"
#include "IOmanip.H"
#include "upwind.H"
#include "fixedFluxPressureFvPatchScalarField.H"
#include "tfmModels.H"
#include "facePartialElimination.H"
#include "solidsContinuity.H"
#include "checkSolidsFractions.H"
#include "velocityLimit.H"
#include "faceDdtCorr.H"
#include "fluxReconstruction.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Two-Fluid Model (KTGF) solver for dense gas-fluidized beds"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "readGravitationalAcceleration.H"
    #include "createFields.H"
    const denseFv::fluxReconstruction reconstructFlux(mesh);  // fvc::reconstruct, mesh tensor cached

    const bool adjustTimeStep =
        runTime.controlDict().getOrDefault<Switch>("adjustTimeStep", false);
    const scalar maxCo = runTime.controlDict().getOrDefault<scalar>("maxCo", 0.3);
    const scalar maxDeltaT =
        runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);
    scalar CoNum = 0;
    (void)CoNum;

    {
        // On restart keep the pPrime of the step that wrote the time
        // directory (the start-up closures would see a later Theta).
        const volScalarField pPrimeRead("pPrimeRead", pPrime);
        #include "updateClosures.H"
        if (resumedState)
        {
            pPrime = pPrimeRead;
        }
    }
    Ps.write();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "setDeltaT.H"
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        while (pimple.loop())
        {
            #include "alphaEqn.H"
            #include "updateClosures.H"
            #include "UEqns.H"
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
            #include "ThetaEqn.H"
        }

        runTime.write();
        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;
    return 0;
}
