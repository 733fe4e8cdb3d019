/*---------------------------------------------------------------------------*\
    denseBed: finite-volume tools shared by denseDemFoam, denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Class
    Foam::denseFv::fluxReconstruction

Description
    Cell vectors from face fluxes, as v1912's fvc::reconstruct:
        U_c = [sum_f Sf Sf/|Sf|]^-1 . sum_f (Sf/|Sf|) phi_f,
    with the mesh tensor and its inverse computed once (static meshes).
    fvc::reconstruct builds and inverts that tensor on every call; in the
    coupled bubbling-bed benchmark (bench/cfdDem) that was 7% of the whole
    run, about a quarter of the gas solve (docs/benchmarks.md).  The result
    is the same to the bit: the same operations on the same values.

\*---------------------------------------------------------------------------*/

#ifndef denseFv_fluxReconstruction_H
#define denseFv_fluxReconstruction_H

#include "fvCFD.H"
#include "extrapolatedCalculatedFvPatchFields.H"

namespace Foam
{
namespace denseFv
{

class fluxReconstruction
{
    const fvMesh& mesh_;
    const surfaceVectorField SfHat_;
    const volTensorField inverseMetric_;

public:

    explicit fluxReconstruction(const fvMesh& mesh)
    :
        mesh_(mesh),
        SfHat_("SfHat", mesh.Sf()/mesh.magSf()),
        inverseMetric_("inverseMetric", inv(fvc::surfaceSum(SfHat_*mesh.Sf())))
    {}

    //- The cell vector field of the face flux ssf (boundary: extrapolated)
    tmp<volVectorField> operator()(const surfaceScalarField& ssf) const
    {
        tmp<volVectorField> tU
        (
            new volVectorField
            (
                IOobject
                (
                    "volIntegrate(" + ssf.name() + ')', ssf.instance(), mesh_,
                    IOobject::NO_READ, IOobject::NO_WRITE
                ),
                inverseMetric_ & fvc::surfaceSum(SfHat_*ssf),
                extrapolatedCalculatedFvPatchField<vector>::typeName
            )
        );
        tU.ref().correctBoundaryConditions();
        return tU;
    }

    tmp<volVectorField> operator()(const tmp<surfaceScalarField>& tssf) const
    {
        tmp<volVectorField> tU(operator()(tssf()));
        tssf.clear();
        return tU;
    }
};

} // End namespace denseFv
} // End namespace Foam

#endif
