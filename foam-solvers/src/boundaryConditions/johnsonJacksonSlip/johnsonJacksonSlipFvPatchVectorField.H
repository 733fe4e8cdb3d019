/*---------------------------------------------------------------------------*\
  denseBed: johnsonJacksonSlip

  Johnson & Jackson (1987) partial-slip wall for the solids velocity of denseTfmFoam: the tangential
  wall velocity is u_w = (1 - f) u_c with f = c/(c + mu_s/delta), c the Johnson-Jackson coefficient and
  mu_s the KTGF shear viscosity, both from the closures library (kineticTheory/WallBoundary.h,
  Viscosity.h) at the wall's alpha.solids and Theta, with the particles, restitution, maxPacking and
  radialDistribution of constant/tfmProperties. The normal component is zero (impermeable wall).
  specularity 0 is free slip; larger values approach no slip.

      walls
      {
          type            johnsonJacksonSlip;
          specularity     0.5;          // phi' in [0, 1]
          value           uniform (0 0 0);
      }
\*---------------------------------------------------------------------------*/
#ifndef johnsonJacksonSlipFvPatchVectorField_H
#define johnsonJacksonSlipFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

namespace Foam
{

class johnsonJacksonSlipFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    scalar specularity_;

public:

    TypeName("johnsonJacksonSlip");

    johnsonJacksonSlipFvPatchVectorField(const fvPatch&, const DimensionedField<vector, volMesh>&);
    johnsonJacksonSlipFvPatchVectorField
    (
        const fvPatch&, const DimensionedField<vector, volMesh>&, const dictionary&
    );
    johnsonJacksonSlipFvPatchVectorField
    (
        const johnsonJacksonSlipFvPatchVectorField&, const fvPatch&,
        const DimensionedField<vector, volMesh>&, const fvPatchFieldMapper&
    );
    johnsonJacksonSlipFvPatchVectorField(const johnsonJacksonSlipFvPatchVectorField&);
    johnsonJacksonSlipFvPatchVectorField
    (
        const johnsonJacksonSlipFvPatchVectorField&, const DimensionedField<vector, volMesh>&
    );

    virtual tmp<fvPatchVectorField> clone() const
    {
        return tmp<fvPatchVectorField>(new johnsonJacksonSlipFvPatchVectorField(*this));
    }

    virtual tmp<fvPatchVectorField> clone(const DimensionedField<vector, volMesh>& iF) const
    {
        return tmp<fvPatchVectorField>(new johnsonJacksonSlipFvPatchVectorField(*this, iF));
    }

    virtual void updateCoeffs();
    virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
