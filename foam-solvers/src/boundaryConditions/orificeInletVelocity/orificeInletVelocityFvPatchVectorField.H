/*---------------------------------------------------------------------------*\
  denseBed: orificeInletVelocity

  Inlet velocity of a distributor with a single orifice (thesis Ch4, cases.md §5.2-5.3): the
  background velocity (U_mf) over the whole patch, and the jet velocity through a slot of the given
  width while the orifice is open, [startTime, startTime + duration). A face that straddles an edge of
  the slot gets the area-weighted mix, so the injected flow is exactly
  (jet - background) * width * depth on any grid.

      inlet
      {
          type            orificeInletVelocity;
          background      (0 1.07 0);   // superficial velocity through the distributor [m/s]
          jet             (0 10 0);     // through the orifice while it is open [m/s]
          orificeCentre   (0.105 0 0);  // a point on the centre plane of the slot [m]
          orificeWidth    0.014;        // [m], measured along widthDirection
          widthDirection  (1 0 0);
          startTime       1.0;          // [s]
          duration        0.2;          // [s]
          value           uniform (0 1.07 0);
      }
\*---------------------------------------------------------------------------*/
#ifndef orificeInletVelocityFvPatchVectorField_H
#define orificeInletVelocityFvPatchVectorField_H

#include "fixedValueFvPatchFields.H"

namespace Foam
{

class orificeInletVelocityFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    vector background_;
    vector jet_;
    point orificeCentre_;
    scalar orificeWidth_;
    vector widthDirection_;
    scalar startTime_;
    scalar duration_;

    //- Share of each face inside the slot, in [0, 1] (recomputed when the patch changes).
    mutable scalarField openFraction_;

    void readAndCheck(const dictionary& dict);
    const scalarField& openFraction() const;

public:

    TypeName("orificeInletVelocity");

    orificeInletVelocityFvPatchVectorField(const fvPatch&, const DimensionedField<vector, volMesh>&);
    orificeInletVelocityFvPatchVectorField
    (
        const fvPatch&, const DimensionedField<vector, volMesh>&, const dictionary&
    );
    orificeInletVelocityFvPatchVectorField
    (
        const orificeInletVelocityFvPatchVectorField&, const fvPatch&,
        const DimensionedField<vector, volMesh>&, const fvPatchFieldMapper&
    );
    orificeInletVelocityFvPatchVectorField(const orificeInletVelocityFvPatchVectorField&);
    orificeInletVelocityFvPatchVectorField
    (
        const orificeInletVelocityFvPatchVectorField&, const DimensionedField<vector, volMesh>&
    );

    virtual tmp<fvPatchVectorField> clone() const
    {
        return tmp<fvPatchVectorField>(new orificeInletVelocityFvPatchVectorField(*this));
    }

    virtual tmp<fvPatchVectorField> clone(const DimensionedField<vector, volMesh>& iF) const
    {
        return tmp<fvPatchVectorField>(new orificeInletVelocityFvPatchVectorField(*this, iF));
    }

    //- Whether the orifice is open at time t.
    bool open(scalar t) const { return t >= startTime_ && t < startTime_ + duration_; }

    virtual void autoMap(const fvPatchFieldMapper&);
    virtual void rmap(const fvPatchVectorField&, const labelList&);
    virtual void updateCoeffs();
    virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
