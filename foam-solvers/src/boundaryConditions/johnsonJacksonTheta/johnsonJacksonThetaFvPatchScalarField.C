#include "johnsonJacksonThetaFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "tfmWallState.H"

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/kineticTheory/WallBoundary.h"

namespace
{
Foam::scalar readFraction(const Foam::dictionary& dict, const Foam::fvPatch& p, const char* key, const char* meaning)
{
    using namespace Foam;
    const scalar v = dict.get<scalar>(key);
    if (!(v >= 0 && v <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "johnsonJacksonTheta on patch " << p.name() << ": " << key << " = " << v
            << " must lie in [0, 1] (" << meaning << ")" << exit(FatalIOError);
    }
    return v;
}
}

Foam::johnsonJacksonThetaFvPatchScalarField::johnsonJacksonThetaFvPatchScalarField
(
    const fvPatch& p, const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    specularity_(0),
    wallRestitution_(1)
{
    refValue() = 0;
    refGrad() = 0;
    valueFraction() = 0;
}

Foam::johnsonJacksonThetaFvPatchScalarField::johnsonJacksonThetaFvPatchScalarField
(
    const fvPatch& p, const DimensionedField<scalar, volMesh>& iF, const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    specularity_(readFraction(dict, p, "specularity", "0: specular walls, 1: diffuse")),
    wallRestitution_(readFraction(dict, p, "wallRestitution", "particle-wall restitution, 1: elastic"))
{
    refValue() = 0;
    refGrad() = 0;
    valueFraction() = 0;  // zeroGradient until the first updateCoeffs, which has the fields
    fvPatchScalarField::operator=
    (
        dict.found("value") ? scalarField("value", dict, p.size()) : patchInternalField()()
    );
}

Foam::johnsonJacksonThetaFvPatchScalarField::johnsonJacksonThetaFvPatchScalarField
(
    const johnsonJacksonThetaFvPatchScalarField& ptf, const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF, const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    specularity_(ptf.specularity_),
    wallRestitution_(ptf.wallRestitution_)
{}

Foam::johnsonJacksonThetaFvPatchScalarField::johnsonJacksonThetaFvPatchScalarField
(
    const johnsonJacksonThetaFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    specularity_(ptf.specularity_),
    wallRestitution_(ptf.wallRestitution_)
{}

Foam::johnsonJacksonThetaFvPatchScalarField::johnsonJacksonThetaFvPatchScalarField
(
    const johnsonJacksonThetaFvPatchScalarField& ptf, const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    specularity_(ptf.specularity_),
    wallRestitution_(ptf.wallRestitution_)
{}

void Foam::johnsonJacksonThetaFvPatchScalarField::updateCoeffs()
{
    if (updated()) return;
    namespace kt = ::denseBed::closures::kineticTheory;
    const tfmWallState wall(this->db(), patch(), "johnsonJacksonTheta");
    const scalarField& alpha = patch().lookupPatchField<volScalarField, scalar>("alpha.solids");
    const vectorField& Us = patch().lookupPatchField<volVectorField, vector>("U.solids");
    const scalarField thetaC(patchInternalField());
    const scalarField& deltaCoeffs = patch().deltaCoeffs();
    try
    {
        forAll(thetaC, facei)
        {
            const kt::GranularState s = wall.at(alpha[facei], thetaC[facei]);
            const scalar kappa = wall.conductivity.conductivity(s);
            const scalar G = kt::johnsonJacksonWallEnergyProduction(s, specularity_, wall.maxPacking, mag(Us[facei]));
            const scalar D = kt::johnsonJacksonWallDissipation(s, wallRestitution_, wall.maxPacking);
            refValue()[facei] = 0;
            refGrad()[facei] = 0;
            valueFraction()[facei] = 0;
            if (!(kappa > 0) || !(s.granularTemperature > 0))
            {
                continue;  // no solids or no fluctuations at the wall: no flux
            }
            if (D > 0)
            {
                const scalar c = D/(kappa*s.granularTemperature);
                refValue()[facei] = G*s.granularTemperature/D;
                valueFraction()[facei] = c/(c + deltaCoeffs[facei]);
            }
            else
            {
                refGrad()[facei] = G/kappa;
            }
        }
    }
    catch (const ::denseBed::ClosureError& err)
    {
        FatalErrorInFunction
            << "johnsonJacksonTheta on patch " << patch().name() << ": " << err.what()
            << " (check constant/tfmProperties)" << exit(FatalError);
    }
    mixedFvPatchScalarField::updateCoeffs();
}

void Foam::johnsonJacksonThetaFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("specularity", specularity_);
    os.writeEntry("wallRestitution", wallRestitution_);
    writeEntry("value", os);
}

namespace Foam
{
    makePatchTypeField(fvPatchScalarField, johnsonJacksonThetaFvPatchScalarField);
}
