/*---------------------------------------------------------------------------*\
Application
    denseMfmFoam

Description
    Multi-Fluid Model solver for dense polydisperse gas-fluidized beds (Van
    Sint Annaland et al. 2009; Olaofe 2013 ch. 2 and 5): an incompressible
    gas and N solid species, each with its own continuity and momentum
    equations, and one mixture granular temperature with algebraic species
    temperatures.  The closures are the closures library's N-species
    revised-Enskog relations (coupling/closures multiFluid, from
    mfm-closures.md): species pressures and thermodynamic (segregation)
    forces consistent with the mixture radial distribution and eps_max,
    partial viscosities, solid-solid friction (implicit, partially
    eliminated on the faces with the gas drag), thermal force, conductivity
    and dissipation.  The numerics are the phase-system core shared with
    denseTfmFoam (src/densePhaseSystem).  docs/mfm.md.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "IOmanip.H"
#include "upwind.H"
#include "OFstream.H"
#include "fluxReconstruction.H"
#include "fixedFluxPressureFvPatchScalarField.H"
#include "mfmModels.H"
#include "facePartialElimination.H"
#include "solidsContinuity.H"
#include "checkSolidsFractions.H"
#include "velocityLimit.H"
#include "faceDdtCorr.H"

#include "denseBed/closures/segregation/SegregationIndex.h"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Multi-Fluid Model (N solid species, revised Enskog theory) solver"
        " for dense polydisperse gas-fluidized beds"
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
    const scalar seriesInterval =
        runTime.controlDict().getOrDefault<scalar>("seriesInterval", -1);

    // Cell heights above the lowest mesh point, along -g.
    const vector up(-g.value()/max(mag(g.value()), VSMALL));
    const scalar bottom = gMin(mesh.points() & up);
    const scalarField cellHeight((mesh.C().primitiveField() & up) - bottom);

    autoPtr<OFstream> seriesPtr;
    auto seriesFile = [&]() -> OFstream&
    {
        if (!seriesPtr.valid())
        {
            const fileName dir(runTime.globalPath()/"postProcessing"/"denseMfmFoam"/runTime.timeName());
            mkDir(dir);
            seriesPtr.reset(new OFstream(dir/"bedSeries.dat"));
            OFstream& os = seriesPtr();
            os << "# time";
            for (label i = 0; i < nSpecies; ++i) os << tab << "h_avg." << speciesNames[i] << "[m]";
            os << tab << "h_avg.solids[m]";
            if (nSpecies == 2) os << tab << "s[-]";
            for (label i = 0; i < nSpecies; ++i) os << tab << "volume." << speciesNames[i] << "[m3]";
            os << endl;
        }
        return seriesPtr();
    };
    scalar nextSeries = runTime.value();
    auto seriesDue = [&]() -> bool
    {
        if (seriesInterval <= 0)
        {
            return runTime.writeTime() || runTime.timeIndex() == runTime.startTimeIndex();
        }
        if (runTime.value() >= nextSeries - 1e-9*runTime.deltaTValue())
        {
            while (nextSeries <= runTime.value() + 1e-9*runTime.deltaTValue())
            {
                nextSeries += seriesInterval;
            }
            return true;
        }
        return false;
    };

    {
        // On restart keep x_i and dP/d alpha_i of the step that wrote the
        // time directory (the start-up closures would see a later Theta).
        PtrList<volScalarField> kept(2*nSpecies);
        for (label i = 0; i < nSpecies; ++i)
        {
            kept.set(2*i, new volScalarField("kept", numberFraction[i]));
            kept.set(2*i + 1, new volScalarField("kept", dPdAlpha[i]));
        }
        #include "updateClosures.H"
        if (resumedState)
        {
            for (label i = 0; i < nSpecies; ++i)
            {
                numberFraction[i] = kept[2*i];
                dPdAlpha[i] = kept[2*i + 1];
            }
        }
    }
    #include "writeSeries.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        {
            UPtrList<const surfaceScalarField> allPhis(nSpecies + 1);
            for (label i = 0; i < nSpecies; ++i)
            {
                allPhis.set(i, &phis[i]);
            }
            allPhis.set(nSpecies, &phiG);
            densePhase::phaseCourantNumber(allPhis, runTime, adjustTimeStep, maxCo, maxDeltaT);
        }
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        while (pimple.loop())
        {
            #include "alphaEqns.H"
            #include "updateClosures.H"
            #include "UEqns.H"
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
            #include "mixtureVelocity.H"
            #include "ThetaEqn.H"
        }

        #include "writeSeries.H"
        runTime.write();
        runTime.printExecutionTime(Info);
    }

    if (overPackedCells)
    {
        Info<< "denseMfmFoam: " << overPackedCells << " cell-steps had a total solids fraction"
            << " above eps_max (see docs/mfm.md: a frictional stress holds a packed bed)" << endl;
    }
    Info<< "End\n" << endl;
    return 0;
}
