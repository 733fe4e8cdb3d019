/*---------------------------------------------------------------------------*\
  denseBed: johnsonJacksonTheta
  Johnson & Jackson (1987) granular-energy wall for the transported Theta of denseTfmFoam:
      kappa_s dTheta/dn = G - D,
  G = pi sqrt(3) phi' rho eps g0 sqrt(Theta) |U.solids|^2/(6 eps_max) the production by slip and
  D = sqrt(3) pi (1 - e_w^2) rho eps g0 Theta^3/2/(4 eps_max) the dissipation at the wall (closures
  library, kineticTheory/WallBoundary.h), kappa_s the case's conductivityModel. Written as a mixed
  condition, D linearised about the cell's Theta: dTheta/dn = c (refValue - Theta_w) with
  c = D/(kappa_s Theta_c), refValue = G Theta_c/D; a fixed gradient G/kappa_s when D = 0 (e_w = 1).
  The slip speed is that of the solids wall velocity (johnsonJacksonSlip, slip or noSlip).
  specularity 0 with wallRestitution 1 is zeroGradient.
      walls
      {
          type            johnsonJacksonTheta;
          specularity     0.5;          // phi' in [0, 1], as the solids' johnsonJacksonSlip
          wallRestitution 0.9;          // e_w in [0, 1]
          value           uniform 1e-4;
      }
\*---------------------------------------------------------------------------*/
#ifndef johnsonJacksonThetaFvPatchScalarField_H
#define johnsonJacksonThetaFvPatchScalarField_H

#include "mixedFvPatchFields.H"

namespace Foam
{

class johnsonJacksonThetaFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    scalar specularity_;
    scalar wallRestitution_;

public:

    TypeName("johnsonJacksonTheta");

    johnsonJacksonThetaFvPatchScalarField(const fvPatch&, const DimensionedField<scalar, volMesh>&);
    johnsonJacksonThetaFvPatchScalarField
    (
        const fvPatch&, const DimensionedField<scalar, volMesh>&, const dictionary&
    );
    johnsonJacksonThetaFvPatchScalarField
    (
        const johnsonJacksonThetaFvPatchScalarField&, const fvPatch&,
        const DimensionedField<scalar, volMesh>&, const fvPatchFieldMapper&
    );
    johnsonJacksonThetaFvPatchScalarField(const johnsonJacksonThetaFvPatchScalarField&);
    johnsonJacksonThetaFvPatchScalarField
    (
        const johnsonJacksonThetaFvPatchScalarField&, const DimensionedField<scalar, volMesh>&
    );

    virtual tmp<fvPatchScalarField> clone() const
    {
        return tmp<fvPatchScalarField>(new johnsonJacksonThetaFvPatchScalarField(*this));
    }
    virtual tmp<fvPatchScalarField> clone(const DimensionedField<scalar, volMesh>& iF) const
    {
        return tmp<fvPatchScalarField>(new johnsonJacksonThetaFvPatchScalarField(*this, iF));
    }

    virtual void updateCoeffs();
    virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
