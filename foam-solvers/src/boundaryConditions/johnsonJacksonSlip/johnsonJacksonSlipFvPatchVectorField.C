#include "johnsonJacksonSlipFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "IOdictionary.H"
#include "volFields.H"

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/kineticTheory/KineticTheoryModels.h"
#include "denseBed/closures/kineticTheory/Viscosity.h"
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
    const objectRegistry& db = this->db();
    if (!db.foundObject<IOdictionary>("tfmProperties"))
    {
        FatalErrorInFunction
            << "johnsonJacksonSlip on patch " << patch().name() << " of " << internalField().name()
            << " needs constant/tfmProperties (a denseTfmFoam case)" << exit(FatalError);
    }
    const dictionary& props = db.lookupObject<IOdictionary>("tfmProperties");
    const dictionary& particles = props.subDict("particles");
    const scalar d = particles.get<scalar>("diameter");
    const scalar rho = particles.get<scalar>("density");
    const scalar e = props.get<scalar>("restitution");
    const scalar alphaMax = props.get<scalar>("maxPacking");
    const kt::RadialDistributionModel rdf = kt::findRadialDistribution(props.get<word>("radialDistribution"));
    // The solver's viscosity family (tfmModels.H reads the same key, with the same default).
    const kt::ShearViscosityModel viscosity = kt::findShearViscosityModel
    (
        props.getOrDefault<word>("viscosityModel", kt::shearViscosityTable().front().name)
    );

    const scalarField& alpha = patch().lookupPatchField<volScalarField, scalar>("alpha.solids");
    const scalarField& theta = patch().lookupPatchField<volScalarField, scalar>("Theta");
    const scalarField& deltaCoeffs = patch().deltaCoeffs();
    scalarField& f = valueFraction();
    try
    {
        forAll(f, facei)
        {
            // As the solver's closures: alpha within [0, 0.999 maxPacking], theta >= 0.
            const scalar a = min(max(alpha[facei], 0.0), 0.999*alphaMax);
            const kt::GranularState s = kt::granularState(a, d, rho, max(theta[facei], 0.0), e, alphaMax, rdf);
            const scalar c = kt::johnsonJacksonSlipCoefficient(s, specularity_, alphaMax);
            f[facei] = kt::partialSlipFraction(c, viscosity.shearViscosity(s), 1.0/deltaCoeffs[facei]);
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
