/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Description
    Solids continuity of N solids phases (constant material densities):
        d(alpha_i)/dt + div(alpha_i phi_i) = 0,
    solved in three stages (docs/tfm.md, docs/mfm.md):
    1. an explicit MULES step per phase with the flux of the last pressure
       solve, bounded to [0, alphaMax] (scheme div(phi.<i>,alpha.<i>)) about
       the upwind flux of the divergence-free mixture flux phi;
    2. the implicit solids-pressure correction per phase: phi_i carries the
       solids-stress force at the old alpha; its change to the new alpha is
       made implicit,
           (a - a*)/dt = laplacian(G_i, a) - laplacian(G_i, a_old),
       G_i = alpha_i,f S_i,f dP_i/d alpha_i |_f, S_i the face sensitivity of
       phi_i to a force on phase i alone (facePartialElimination.H).  The
       correction fluxes are limited face by face (one Zalesak-type pass):
       no cell loses more of phase i than the MULES step left in it, and the
       inflow of all phases together never fills a cell past alphaMax;
    3. alpha_i = alpha_i,old - dt div(alphaPhi_i) from the final fluxes, so
       that every phase volume is conserved to round-off whatever the
       linear-solver tolerance.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_solidsContinuity_H
#define densePhase_solidsContinuity_H

#include "fvCFD.H"
#include "MULES.H"
#include "syncTools.H"
#include "processorInterfaces.H"

namespace Foam
{
namespace densePhase
{

//- Stage 1: explicit bounded MULES step of one phase (alpha becomes alpha*).
//  The high-order flux is the phase's own, alpha_f phiPhase; the bounded
//  (upwind) base flux MULES limits it against is that of the mixture flux
//  phi, which is divergence-free, so that the upwind base respects the local
//  extrema and the limited step keeps 0 <= alpha* <= alphaMax (as
//  twoPhaseEulerFoam's phic formulation does).  With the phase's own flux as
//  the base, a converging solids flux made the upwind part alone overfill:
//  alpha* 0.647 from 0.589 at Co 0.18 (docs/tfm.md).
inline void explicitSolidsStep
(
    volScalarField& alpha,
    const surfaceScalarField& phiPhase,
    const surfaceScalarField& phi,
    surfaceScalarField& alphaPhi,
    const scalarField& alphaMax
)
{
    alphaPhi = fvc::flux
    (
        phiPhase, alpha, "div(" + phiPhase.name() + ',' + alpha.name() + ')'
    );
    // MULES bounds alpha by the local extrema of the neighbours, widened by
    // extremaCoeff (fvSolution, the alpha solver's dictionary) times
    // (alphaMax - 0).  v1912's default 0 would forbid any compaction above
    // the initial maximum (a bed set at 0.55 stays <= 0.55, 3% too tall on
    // the fluidisedBed case); denseBed's default 1 leaves [0, alphaMax] as
    // the only bound.  A value in fvSolution takes precedence.
    {
        dictionary& controls =
            const_cast<dictionary&>(alpha.mesh().solverDict(alpha.name()));
        if (!controls.found("extremaCoeff"))
        {
            controls.add("extremaCoeff", 1.0);
            Info<< alpha.name() << ": MULES extremaCoeff 1 (the bounds are [0, alphaMax]; "
                << "set extremaCoeff in system/fvSolution to change it)" << endl;
        }
    }
    MULES::explicitSolve
    (
        geometricOneField(),
        alpha,
        phi,
        alphaPhi,
        zeroField(),
        zeroField(),
        alphaMax,
        scalarField(alpha.mesh().nCells(), 0.0)
    );
}


//- Stages 2 and 3 for all phases at once.  alphas hold alpha* on entry and
//  the final fractions on exit; alphaPhis the MULES fluxes on entry and the
//  final fluxes on exit.  Returns the number of limited faces.
inline label implicitSolidsPressureCorrection
(
    UPtrList<volScalarField>& alphas,
    UPtrList<surfaceScalarField>& alphaPhis,
    UPtrList<surfaceScalarField>& Gammas,
    const scalarField& alphaMax
)
{
    const label N = alphas.size();
    const fvMesh& mesh = alphas[0].mesh();
    const scalar dt = mesh.time().deltaTValue();
    const scalarField& V = mesh.V().field();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();

    PtrList<surfaceScalarField> corr(N);
    scalarField totalStar(mesh.nCells(), 0.0);
    scalarField qInTotal(mesh.nCells(), 0.0);
    PtrList<scalarField> lOut(N);

    for (label i = 0; i < N; ++i)
    {
        volScalarField& alpha = alphas[i];
        const volScalarField alpha0(alpha.oldTime());
        surfaceScalarField& Gamma = Gammas[i];
        // No solids-pressure flux through any patch (cyclics included, so
        // the matrix and the limited fluxes stay one discretisation); a
        // processor patch is internal faces of the serial mesh and keeps it.
        forAll(Gamma.boundaryField(), patchi)
        {
            if (!isProcessorInterface(mesh.boundary()[patchi]))
            {
                Gamma.boundaryFieldRef()[patchi] = 0;
            }
        }
        const word lapName("laplacian(Gamma," + alpha.name() + ')');
        const scalarField alphaStar(alpha.primitiveField());
        totalStar += alphaStar;

        fvScalarMatrix alphaEqn
        (
            fvm::ddt(alpha) - fvc::ddt(alpha)
          - fvm::laplacian(Gamma, alpha, lapName)
          + fvc::laplacian(Gamma, alpha0, lapName)
        );
        alphaEqn.solve();

        // The correction flux, from the same discretisation as the matrix.
        corr.set
        (
            i,
            new surfaceScalarField
            (
                "alphaPhiCorr." + alpha.name(),
                -Gamma*fvc::snGrad(alpha - alpha0, "snGrad(" + alpha.name() + ')')
               *mesh.magSf()
            )
        );
        const scalarField& F = corr[i].primitiveField();
        scalarField qOut(mesh.nCells(), 0.0);
        forAll(F, facei)
        {
            const label from = F[facei] > 0 ? own[facei] : nei[facei];
            const label to = F[facei] > 0 ? nei[facei] : own[facei];
            qOut[from] += mag(F[facei]);
            qInTotal[to] += mag(F[facei]);
        }
        // Processor faces: the local cell is the owner (F > 0 leaves it).
        forAll(mesh.boundary(), patchi)
        {
            if (isProcessorInterface(mesh.boundary()[patchi]))
            {
                const scalarField& Fp = corr[i].boundaryField()[patchi];
                const labelUList& cells = mesh.boundary()[patchi].faceCells();
                forAll(Fp, facei)
                {
                    (Fp[facei] > 0 ? qOut : qInTotal)[cells[facei]] += mag(Fp[facei]);
                }
            }
        }
        lOut.set(i, new scalarField(mesh.nCells(), 1.0));
        // Divide only where the limit bites: a tiny q would overflow the ratio.
        forAll(qOut, celli)
        {
            const scalar room = max(alphaStar[celli], 0.0)*V[celli];
            const scalar out = dt*qOut[celli];
            if (out > room)
            {
                lOut[i][celli] = room/out;
            }
        }
        // Stage 2 leaves alpha at the unlimited solution; stage 3 resets it.
        alpha.primitiveFieldRef() = alphaStar;
    }

    scalarField lIn(mesh.nCells(), 1.0);
    forAll(lIn, celli)
    {
        const scalar room = max(alphaMax[celli] - totalStar[celli], 0.0)*V[celli];
        const scalar in = dt*qInTotal[celli];
        if (in > room)
        {
            lIn[celli] = room/in;
        }
    }

    // Limiters of the cells across the processor faces (indexed by boundary
    // face), so that both ranks scale a processor face by the same factor.
    scalarField lInNbr;
    syncTools::swapBoundaryCellList(mesh, lIn, lInNbr);

    label nLimited = 0;
    for (label i = 0; i < N; ++i)
    {
        scalarField& F = corr[i].primitiveFieldRef();
        forAll(F, facei)
        {
            const label from = F[facei] > 0 ? own[facei] : nei[facei];
            const label to = F[facei] > 0 ? nei[facei] : own[facei];
            const scalar lambda = min(lOut[i][from], lIn[to]);
            if (lambda < 1)
            {
                ++nLimited;
                F[facei] *= lambda;
            }
        }
        scalarField lOutNbr;
        syncTools::swapBoundaryCellList(mesh, lOut[i], lOutNbr);
        forAll(mesh.boundary(), patchi)
        {
            const fvPatch& pp = mesh.boundary()[patchi];
            if (!isProcessorInterface(pp))
            {
                continue;
            }
            // Each processor face is counted once, on its owner rank.
            const processorFvPatch& procp = refCast<const processorFvPatch>(pp);
            const bool counts = procp.myProcNo() < procp.neighbProcNo();
            scalarField& Fp = corr[i].boundaryFieldRef()[patchi];
            const labelUList& cells = pp.faceCells();
            const label offset = pp.start() - mesh.nInternalFaces();
            forAll(Fp, facei)
            {
                const label c = cells[facei];
                const scalar lambda =
                    Fp[facei] > 0
                  ? min(lOut[i][c], lInNbr[offset + facei])
                  : min(lOutNbr[offset + facei], lIn[c]);
                if (lambda < 1)
                {
                    if (counts)
                    {
                        ++nLimited;
                    }
                    Fp[facei] *= lambda;
                }
            }
        }
        alphaPhis[i] += corr[i];

        // Final alpha from the final fluxes (alpha* is alpha0 - dt div(MULES flux)).
        volScalarField& alpha = alphas[i];
        alpha.primitiveFieldRef() =
            alpha.oldTime().primitiveField()
          - dt*fvc::surfaceIntegrate(alphaPhis[i])().primitiveField();
        alpha.correctBoundaryConditions();
    }
    reduce(nLimited, sumOp<label>());
    return nLimited;
}


//- Phase Courant number 0.5 max_k max_cells sum|phi_k|/V dt, and the
//  adaptive time step of v1912's setDeltaT.H logic (immediate decrease,
//  damped increase; controlDict adjustTimeStep, maxCo, maxDeltaT).
inline scalar phaseCourantNumber
(
    const UPtrList<const surfaceScalarField>& phis,
    Time& runTime,
    const bool adjustTimeStep,
    const scalar maxCo,
    const scalar maxDeltaT
)
{
    const fvMesh& mesh = phis[0].mesh();
    scalarField sumPhi(mesh.nCells(), 0.0);
    forAll(phis, k)
    {
        sumPhi = max(sumPhi, fvc::surfaceSum(mag(phis[k]))().primitiveField());
    }
    const scalar CoNum = 0.5*gMax(sumPhi/mesh.V().field())*runTime.deltaTValue();
    Info<< "Courant Number max: " << CoNum << endl;

    if (adjustTimeStep)
    {
        const scalar maxDeltaTFact = maxCo/(CoNum + SMALL);
        const scalar deltaTFact = min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);
        runTime.setDeltaT(min(deltaTFact*runTime.deltaTValue(), maxDeltaT));
        Info<< "deltaT = " << runTime.deltaTValue() << endl;
    }
    return CoNum;
}

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
