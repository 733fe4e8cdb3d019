#include "johnsonJacksonSlipFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "tfmWallState.H"

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/kineticTheory/WallBoundary.h"

Foam::johnsonJacksonSlipFvPatchVectorField::johnsonJacksonSlipFvPatchVectorField
(
    const fvPatch& p, const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    specularity_(0)
{}

Foam::johnsonJacksonSlipFvPatchVectorField::johnsonJacksonSlipFvPatchVectorField
(
    const fvPatch& p, const DimensionedField<vector, volMesh>& iF, const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    specularity_(dict.get<scalar>("specularity"))
{
    if (!(specularity_ >= 0 && specularity_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "johnsonJacksonSlip on patch " << p.name() << ": specularity = " << specularity_
            << " must lie in [0, 1] (0: free slip, 1: diffuse walls)" << exit(FatalIOError);
    }
    valueFraction() = 0;  // until the first updateCoeffs, which has the fields
    fvPatchVectorField::operator=
    (
        dict.found("value") ? vectorField("value", dict, p.size()) : vectorField(p.size(), Zero)
    );
}

Foam::johnsonJacksonSlipFvPatchVectorField::johnsonJacksonSlipFvPatchVectorField
(
    const johnsonJacksonSlipFvPatchVectorField& ptf, const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF, const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    specularity_(ptf.specularity_)
{}

Foam::johnsonJacksonSlipFvPatchVectorField::johnsonJacksonSlipFvPatchVectorField
(
    const johnsonJacksonSlipFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    specularity_(ptf.specularity_)
{}

Foam::johnsonJacksonSlipFvPatchVectorField::johnsonJacksonSlipFvPatchVectorField
(
    const johnsonJacksonSlipFvPatchVectorField& ptf, const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    specularity_(ptf.specularity_)
{}

void Foam::johnsonJacksonSlipFvPatchVectorField::updateCoeffs()
{
    if (updated()) return;
    namespace kt = ::denseBed::closures::kineticTheory;
    const tfmWallState wall(this->db(), patch(), "johnsonJacksonSlip");
    const scalarField& alpha = patch().lookupPatchField<volScalarField, scalar>("alpha.solids");
    const scalarField& theta = patch().lookupPatchField<volScalarField, scalar>("Theta");
    const scalarField& deltaCoeffs = patch().deltaCoeffs();
    scalarField& f = valueFraction();
    try
    {
        forAll(f, facei)
        {
            const kt::GranularState s = wall.at(alpha[facei], theta[facei]);
            const scalar c = kt::johnsonJacksonSlipCoefficient(s, specularity_, wall.maxPacking);
            f[facei] = kt::partialSlipFraction(c, wall.viscosity.shearViscosity(s), 1.0/deltaCoeffs[facei]);
        }
    }
    catch (const ::denseBed::ClosureError& err)
    {
        FatalErrorInFunction
            << "johnsonJacksonSlip on patch " << patch().name() << ": " << err.what()
            << " (check constant/tfmProperties)" << exit(FatalError);
    }
    partialSlipFvPatchVectorField::updateCoeffs();
}

void Foam::johnsonJacksonSlipFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("specularity", specularity_);
    writeEntry("value", os);
}

namespace Foam
{
    makePatchTypeField(fvPatchVectorField, johnsonJacksonSlipFvPatchVectorField);
}
