/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Class
    Foam::densePhase::frictionalPressure

Description
    Optional frictional stress of the solids (off by default, as in the
    thesis), from the closures library (kineticTheory/FrictionalStress.h):
    - the normal stress, a function of the total solids fraction,
        P_f = Fr (alpha - alpha_min)^eta / max(alpha_max - alpha, delta)^p
      (Johnson & Jackson 1987; docs/tfm.md explains why static beds need
      it).  Keys: frictionalPressure none|JohnsonJackson and
      JohnsonJacksonCoeffs { Fr; eta; p; alphaMinFriction; delta; };
    - the shear viscosity (denseTfmFoam), mu_f = P_f sin(phi)/(2 sqrt(I_2D))
      (Schaeffer 1987).  Keys: frictionalViscosity none|Schaeffer and
      SchaefferCoeffs { angleOfInternalFriction <degrees>; maxViscosity
      <Pa s, default 1000>; }.  It needs the normal stress.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_frictionalPressure_H
#define densePhase_frictionalPressure_H

#include "fvCFD.H"
#include "dictionarySelection.H"

#include "denseBed/closures/kineticTheory/FrictionalStress.h"

#include <cmath>

namespace Foam
{
namespace densePhase
{

class frictionalPressure
{
    bool on_;
    word name_;
    ::denseBed::closures::kineticTheory::JohnsonJacksonFrictionCoefficients coeffs_;
    word viscosityName_;
    scalar phi_;            // angle of internal friction [rad]
    scalar maxViscosity_;

    static scalar positive(const dictionary& d, const word& file, const word& key)
    {
        return positiveEntry<scalar>(d, file, key);
    }

public:

    //- Read from dict (file: its name for messages); maxPacking bounds alphaMinFriction
    frictionalPressure(const dictionary& dict, const word& file, const scalar maxPacking)
    :
        on_(false),
        name_(dict.getOrDefault<word>("frictionalPressure", "none")),
        coeffs_{0, 0, 0, 0, 0},
        viscosityName_(dict.getOrDefault<word>("frictionalViscosity", "none")),
        phi_(0),
        maxViscosity_(1000)
    {
        if (name_ == "JohnsonJackson")
        {
            on_ = true;
            const dictionary& c = dict.subDict("JohnsonJacksonCoeffs");
            coeffs_.Fr = positive(c, file, "Fr");
            coeffs_.eta = positive(c, file, "eta");
            coeffs_.p = positive(c, file, "p");
            coeffs_.minSolidsFraction = positive(c, file, "alphaMinFriction");
            coeffs_.delta = c.getOrDefault<scalar>("delta", 1e-3);
            if (!(coeffs_.minSolidsFraction < maxPacking))
            {
                FatalIOErrorInFunction(c)
                    << file << ": JohnsonJacksonCoeffs.alphaMinFriction = "
                    << coeffs_.minSolidsFraction << " must be below maxPacking = " << maxPacking
                    << exit(FatalIOError);
            }
        }
        else if (name_ != "none")
        {
            FatalIOErrorInFunction(dict)
                << file << ": frictionalPressure " << name_
                << " is unknown; valid values: none, JohnsonJackson"
                << exit(FatalIOError);
        }

        if (viscosityName_ == "Schaeffer")
        {
            if (!on_)
            {
                FatalIOErrorInFunction(dict)
                    << file << ": frictionalViscosity Schaeffer scales with the frictional "
                    << "normal stress, but frictionalPressure is none; set frictionalPressure "
                    << "JohnsonJackson (with JohnsonJacksonCoeffs) or frictionalViscosity none"
                    << exit(FatalIOError);
            }
            const dictionary& c = dict.subDict("SchaefferCoeffs");
            const scalar phi = c.get<scalar>("angleOfInternalFriction");
            if (!(phi >= 0 && phi < 90))
            {
                FatalIOErrorInFunction(c)
                    << file << ": SchaefferCoeffs.angleOfInternalFriction = " << phi
                    << " must lie in [0, 90) degrees (glass beads: about 25-30)"
                    << exit(FatalIOError);
            }
            phi_ = degToRad(phi);
            if (c.found("maxViscosity"))
            {
                maxViscosity_ = positive(c, file, "maxViscosity");
            }
        }
        else if (viscosityName_ != "none")
        {
            FatalIOErrorInFunction(dict)
                << file << ": frictionalViscosity " << viscosityName_
                << " is unknown; valid values: none, Schaeffer"
                << exit(FatalIOError);
        }
    }

    bool on() const { return on_; }
    const word& name() const { return name_; }
    bool viscous() const { return phi_ > 0; }
    const word& viscosityName() const { return viscosityName_; }

    //- P_f and dP_f/d alpha at total solids fraction a, packing limit aMax
    void evaluate(const scalar a, const scalar aMax, scalar& Pf, scalar& dPf) const
    {
        Pf = 0;
        dPf = 0;
        if (on_)
        {
            Pf = ::denseBed::closures::kineticTheory::johnsonJacksonFrictionalPressure
            (
                a, aMax, coeffs_, &dPf
            );
        }
    }

    //- Frictional shear viscosity [Pa s] at P_f and strain rate D (0 when off)
    scalar viscosity(const scalar Pf, const symmTensor& D) const
    {
        if (!viscous())
        {
            return 0;
        }
        const symmTensor devD(dev(D));
        return ::denseBed::closures::kineticTheory::schaefferFrictionalViscosity
        (
            Pf, phi_, 0.5*(devD && devD), maxViscosity_
        );
    }
};

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
