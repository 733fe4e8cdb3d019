/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Description
    Processor patches of a decomposed case are internal faces of the serial
    mesh cut between two ranks.  The face loops of the core that treat the
    internal faces specially (the solids-pressure correction and its
    limiter, the gravity force weights) must treat these patches the same
    way, or np = 2 is a different discretisation from np = 1 (docs/parallel.md).
    A processorCyclic patch is part of a cyclic, which the serial loops
    treat as a boundary; it stays a boundary here too.

    A face flux carried from one step to the next (phi.oldTime() in
    ddtCorr, the MULES step) has one copy on each rank of a processor face.
    Their difference is a mode that no equation controls (the pressure
    equation sees one snGrad(p) for both), and v1912's ddtCorr coefficient
    1 - |phi - flux(U)|/|phi| can amplify it: measured x1.5 per step on the
    gas flux of a processor face beside the jet of the tests/mpi MFM case,
    from 1e-12 to 1e-5 of the flux between steps 716 and 750, after which
    the species volumes drifted by 2e-11.  syncProcessorFlux makes the
    copies one value.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_processorInterfaces_H
#define densePhase_processorInterfaces_H

#include "fvCFD.H"
#include "processorFvPatch.H"
#include "processorCyclicFvPatch.H"
#include "syncTools.H"

namespace Foam
{
namespace densePhase
{

//- True for a processor patch that splits internal faces of the serial mesh
inline bool isProcessorInterface(const fvPatch& p)
{
    return isA<processorFvPatch>(p) && !isA<processorCyclicFvPatch>(p);
}


//- Both ranks of each processor face keep (own - neighbour's)/2 of phi, which
//  is exactly antisymmetric; a no-op in serial.  Collective.
inline void syncProcessorFlux(surfaceScalarField& phi)
{
    if (!Pstream::parRun())
    {
        return;
    }
    const fvMesh& mesh = phi.mesh();
    const label nInternal = mesh.nInternalFaces();
    scalarField nbr(mesh.nFaces() - nInternal, 0.0);
    forAll(mesh.boundary(), patchi)
    {
        if (isProcessorInterface(mesh.boundary()[patchi]))
        {
            SubList<scalar>(nbr, phi.boundaryField()[patchi].size(), mesh.boundary()[patchi].start() - nInternal) =
                phi.boundaryField()[patchi];
        }
    }
    syncTools::swapBoundaryFaceList(mesh, nbr);
    forAll(mesh.boundary(), patchi)
    {
        if (isProcessorInterface(mesh.boundary()[patchi]))
        {
            scalarField& pf = phi.boundaryFieldRef()[patchi];
            const label offset = mesh.boundary()[patchi].start() - nInternal;
            forAll(pf, facei)
            {
                pf[facei] = 0.5*(pf[facei] - nbr[offset + facei]);
            }
        }
    }
}

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
