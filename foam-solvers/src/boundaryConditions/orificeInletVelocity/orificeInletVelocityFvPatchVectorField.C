#include "orificeInletVelocityFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "fvPatchFieldMapper.H"
#include "volFields.H"

void Foam::orificeInletVelocityFvPatchVectorField::readAndCheck(const dictionary& dict)
{
    background_ = dict.get<vector>("background");
    jet_ = dict.get<vector>("jet");
    orificeCentre_ = dict.get<point>("orificeCentre");
    orificeWidth_ = dict.get<scalar>("orificeWidth");
    widthDirection_ = dict.get<vector>("widthDirection");
    startTime_ = dict.get<scalar>("startTime");
    duration_ = dict.get<scalar>("duration");
    const word where = "orificeInletVelocity on patch " + patch().name() + ": ";
    if (!(orificeWidth_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << where << "orificeWidth = " << orificeWidth_ << " must be > 0 [m]" << exit(FatalIOError);
    }
    if (!(duration_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << where << "duration = " << duration_ << " must be >= 0 [s]" << exit(FatalIOError);
    }
    if (mag(widthDirection_) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << where << "widthDirection = " << widthDirection_ << " must be a non-zero vector"
            << exit(FatalIOError);
    }
    widthDirection_ /= mag(widthDirection_);
    openFraction_.clear();
}

// Exact overlap of each face's extent along widthDirection with the slot (faces of a rectilinear
// grid are rectangles aligned with it, so this is the area fraction).
const Foam::scalarField& Foam::orificeInletVelocityFvPatchVectorField::openFraction() const
{
    if (openFraction_.size() == patch().size()) return openFraction_;
    const faceList& faces = patch().patch().localFaces();
    const pointField& points = patch().patch().localPoints();
    openFraction_.setSize(patch().size());
    const scalar half = 0.5*orificeWidth_;
    forAll(faces, facei)
    {
        scalar lo = GREAT, hi = -GREAT;
        for (const label pi : faces[facei])
        {
            const scalar s = (points[pi] - orificeCentre_) & widthDirection_;
            lo = min(lo, s);
            hi = max(hi, s);
        }
        const scalar overlap = max(0.0, min(hi, half) - max(lo, -half));
        openFraction_[facei] = hi > lo ? min(1.0, overlap/(hi - lo)) : 0.0;
    }
    return openFraction_;
}

Foam::orificeInletVelocityFvPatchVectorField::orificeInletVelocityFvPatchVectorField
(
    const fvPatch& p, const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF),
    background_(Zero), jet_(Zero), orificeCentre_(Zero), orificeWidth_(0),
    widthDirection_(1, 0, 0), startTime_(0), duration_(0)
{}

Foam::orificeInletVelocityFvPatchVectorField::orificeInletVelocityFvPatchVectorField
(
    const fvPatch& p, const DimensionedField<vector, volMesh>& iF, const dictionary& dict
)
:
    fixedValueFvPatchVectorField(p, iF, dict, false)
{
    readAndCheck(dict);
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(background_);
    }
}

Foam::orificeInletVelocityFvPatchVectorField::orificeInletVelocityFvPatchVectorField
(
    const orificeInletVelocityFvPatchVectorField& ptf, const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF, const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(ptf, p, iF, mapper),
    background_(ptf.background_), jet_(ptf.jet_), orificeCentre_(ptf.orificeCentre_),
    orificeWidth_(ptf.orificeWidth_), widthDirection_(ptf.widthDirection_),
    startTime_(ptf.startTime_), duration_(ptf.duration_)
{}

Foam::orificeInletVelocityFvPatchVectorField::orificeInletVelocityFvPatchVectorField
(
    const orificeInletVelocityFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    background_(ptf.background_), jet_(ptf.jet_), orificeCentre_(ptf.orificeCentre_),
    orificeWidth_(ptf.orificeWidth_), widthDirection_(ptf.widthDirection_),
    startTime_(ptf.startTime_), duration_(ptf.duration_)
{}

Foam::orificeInletVelocityFvPatchVectorField::orificeInletVelocityFvPatchVectorField
(
    const orificeInletVelocityFvPatchVectorField& ptf, const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    background_(ptf.background_), jet_(ptf.jet_), orificeCentre_(ptf.orificeCentre_),
    orificeWidth_(ptf.orificeWidth_), widthDirection_(ptf.widthDirection_),
    startTime_(ptf.startTime_), duration_(ptf.duration_)
{}

void Foam::orificeInletVelocityFvPatchVectorField::autoMap(const fvPatchFieldMapper& m)
{
    fixedValueFvPatchVectorField::autoMap(m);
    openFraction_.clear();
}

void Foam::orificeInletVelocityFvPatchVectorField::rmap
(
    const fvPatchVectorField& ptf, const labelList& addr
)
{
    fixedValueFvPatchVectorField::rmap(ptf, addr);
    openFraction_.clear();
}

void Foam::orificeInletVelocityFvPatchVectorField::updateCoeffs()
{
    if (updated()) return;
    const scalar t = this->db().time().value();
    if (open(t))
    {
        fvPatchVectorField::operator==(background_ + openFraction()*(jet_ - background_));
    }
    else
    {
        fvPatchVectorField::operator==(background_);
    }
    fixedValueFvPatchVectorField::updateCoeffs();
}

void Foam::orificeInletVelocityFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("background", background_);
    os.writeEntry("jet", jet_);
    os.writeEntry("orificeCentre", orificeCentre_);
    os.writeEntry("orificeWidth", orificeWidth_);
    os.writeEntry("widthDirection", widthDirection_);
    os.writeEntry("startTime", startTime_);
    os.writeEntry("duration", duration_);
    writeEntry("value", os);
}

namespace Foam
{
    makePatchTypeField(fvPatchVectorField, orificeInletVelocityFvPatchVectorField);
}
