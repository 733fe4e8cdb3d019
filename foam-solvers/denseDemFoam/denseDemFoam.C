/*---------------------------------------------------------------------------*\
Application
    denseDemFoam

Description
    CFD-DEM solver for dense gas-fluidized beds (Olaofe 2013, models.md §2):
    volume-averaged gas continuity and momentum in the "model A" form
    (-eps grad p on the gas, -V_p grad p on each particle), laminar,
    constant gas density or the thesis' isothermal ideal gas (equationOfState
    in couplingProperties), PIMPLE; LIGGGHTS runs in the same process with
    denseBed's styles and sub-cycles the DEM each flow step. The drag law,
    void-fraction kernel and LIGGGHTS script are selected by name in
    constant/couplingProperties. Serial, or MPI-parallel with -parallel:
    OpenFOAM's decomposePar decomposition for the gas, LIGGGHTS' own spatial
    decomposition for the particles, particle data exchanged rank to rank
    (cfdDemCoupling.H, docs/parallel.md).

\*---------------------------------------------------------------------------*/

#include <mpi.h>

#include <chrono>

#include "fvCFD.H"
#include "pimpleControl.H"
#include "cfdDemCoupling.H"
#include "fluxReconstruction.H"
#include "fixedFluxPressureFvPatchScalarField.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "CFD-DEM solver for dense gas-fluidized beds, coupled in-process with LIGGGHTS"
    );

    // Serial OpenFOAM does not start MPI, which LIGGGHTS needs (platform.md §3).
    bool parallelArg = false;
    for (int i = 1; i < argc; ++i)
    {
        parallelArg = parallelArg || std::string(argv[i]) == "-parallel";
    }
    if (!parallelArg)
    {
        MPI_Init(&argc, &argv);
    }

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"

    #include "readGravitationalAcceleration.H"
    #include "createFields.H"
    const denseFv::fluxReconstruction reconstructFlux(mesh);  // fvc::reconstruct, mesh tensor cached

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl;

        // DEM: the gas at the particles (frozen over the sub-cycle), then the sub-cycle.
        const volVectorField gradP(fvc::grad(p));
        coupling.setGasAtParticles(U, alpha, gradP, rho);
        coupling.evolveDem();

        // Particles -> cells: void fraction, Ksl, Us at the new particle state.
        // The void fraction of the last flow step becomes the old-time value before the mapping overwrites
        // it (oldTime() stores it and marks this time index stored; an explicit storeOldTime() does not
        // mark it, so the mapping's correctBoundaryConditions() then stored the new alpha as the old one and
        // d(eps)/dt vanished from the gas equations).
        alpha.oldTime();
        #include "mapParticles.H"
        alphaf = fvc::interpolate(alpha);
        alphaRhoPhi = alphaf*fvc::interpolate(rho)*phi;

        const auto gasStart = std::chrono::steady_clock::now();
        while (pimple.loop())
        {
            #include "UEqn.H"
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }
        coupling.report
        (
            alpha, U, Ksl, Us,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - gasStart).count()
        );

        runTime.write();
        coupling.write(runTime);
        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;
    return 0;
}
