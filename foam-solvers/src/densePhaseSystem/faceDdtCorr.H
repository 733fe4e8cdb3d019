/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Description
    The Rhie-Chow time-derivative correction of a phase's face flux,
    c/dt (phi^o - U^o_f . S), with c = 1 on faces where the phase is present
    (alpha_f >= alphaFace) and v1912's fvc::ddtCorr coefficient
    1 - min(|phi^o - U^o_f . S|/|phi^o|, 1) elsewhere; 0 on boundary faces
    whose velocity is fixed, as fvc::ddtCorr.

    Why: with the face-balanced gravity and pressure forces of the partial
    elimination, phi^o and the interpolated reconstructed U^o differ near the
    bed surface.  v1912's coefficient then keeps a fraction of that
    difference per step, a spurious face force ~ 1/dt: a settled bed kept
    creeping (denseTfmFoam.staticBed) and the fluidisedBed pressure drop was
    7% above the bed weight, falling with dt (docs/benchmarks.md).  c = 1 is
    the face-momentum form (the old face flux is the old face momentum).  In
    faces of a nearly absent phase (the freeboard solids) c = 1 made the
    meaningless solids flux grow 1.5x per step, so there the v1912
    coefficient stays.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_faceDdtCorr_H
#define densePhase_faceDdtCorr_H

#include "fvCFD.H"

namespace Foam
{
namespace densePhase
{

inline tmp<surfaceScalarField> faceDdtCorr
(
    const volVectorField& U,
    const surfaceScalarField& phi,
    const surfaceScalarField& alphaf,
    const scalar alphaFace
)
{
    const fvMesh& mesh = U.mesh();
    const surfaceScalarField phiCorr
    (
        "phiCorr", phi.oldTime() - fvc::dotInterpolate(mesh.Sf(), U.oldTime())
    );
    surfaceScalarField coeff
    (
        "ddtCouplingCoeff",
        1.0 - min
        (
            mag(phiCorr)/(mag(phi.oldTime()) + dimensionedScalar("small", phi.dimensions(), SMALL)),
            scalar(1)
        )
    );
    // Face-momentum form (c = 1) at and above alphaFace.  (A linear ramp from alphaFace/2 to
    // 2 alphaFace was tried: the jet case of tests/mpi then grew perturbations of the solver tolerance
    // to 1e-5 in 500 steps, against 1e-12 with the switch.)
    const auto faceMomentumWherePresent = [alphaFace](const scalarField& a, scalarField& c)
    {
        forAll(c, facei)
        {
            if (a[facei] >= alphaFace) c[facei] = 1;
        }
    };
    faceMomentumWherePresent(alphaf.primitiveField(), coeff.primitiveFieldRef());
    surfaceScalarField::Boundary& cb = coeff.boundaryFieldRef();
    forAll(cb, patchi)
    {
        if (U.boundaryField()[patchi].fixesValue())
        {
            cb[patchi] = 0.0;
        }
        else if (U.boundaryField()[patchi].coupled())
        {
            faceMomentumWherePresent(alphaf.boundaryField()[patchi], cb[patchi]);
        }
    }
    return coeff*phiCorr/mesh.time().deltaT();
}

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
