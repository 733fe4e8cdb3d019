/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Class
    Foam::densePhase::frictionalPressure

Description
    Optional frictional normal stress of the solids (off by default, as in
    the thesis), as a function of the total solids fraction:
        P_f = Fr (alpha - alpha_min)^eta / max(alpha_max - alpha, delta)^p
    (Johnson & Jackson 1987 form; docs/tfm.md explains why static beds need
    it).  Keys: frictionalPressure none|JohnsonJackson and
    JohnsonJacksonCoeffs { Fr; eta; p; alphaMinFriction; delta; } in the
    solver's properties dictionary.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_frictionalPressure_H
#define densePhase_frictionalPressure_H

#include "fvCFD.H"
#include "dictionarySelection.H"

#include <cmath>

namespace Foam
{
namespace densePhase
{

class frictionalPressure
{
    bool on_;
    word name_;
    scalar Fr_, eta_, p_, alphaMin_, delta_;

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
        Fr_(0), eta_(0), p_(0), alphaMin_(0), delta_(0)
    {
        if (name_ == "JohnsonJackson")
        {
            on_ = true;
            const dictionary& c = dict.subDict("JohnsonJacksonCoeffs");
            Fr_ = positive(c, file, "Fr");
            eta_ = positive(c, file, "eta");
            p_ = positive(c, file, "p");
            alphaMin_ = positive(c, file, "alphaMinFriction");
            delta_ = c.getOrDefault<scalar>("delta", 1e-3);
            if (!(alphaMin_ < maxPacking))
            {
                FatalIOErrorInFunction(c)
                    << file << ": JohnsonJacksonCoeffs.alphaMinFriction = "
                    << alphaMin_ << " must be below maxPacking = " << maxPacking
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
    }

    bool on() const { return on_; }
    const word& name() const { return name_; }

    //- P_f and dP_f/d alpha at total solids fraction a, packing limit aMax
    void evaluate(const scalar a, const scalar aMax, scalar& Pf, scalar& dPf) const
    {
        Pf = 0;
        dPf = 0;
        if (!on_ || !(a > alphaMin_))
        {
            return;
        }
        const scalar gap = max(aMax - a, delta_);
        const scalar num = std::pow(a - alphaMin_, eta_);
        Pf = Fr_*num/std::pow(gap, p_);
        dPf =
            Fr_*
            (
                eta_*std::pow(a - alphaMin_, eta_ - 1)/std::pow(gap, p_)
              + (aMax - a > delta_ ? p_*num/std::pow(gap, p_ + 1) : 0.0)
            );
    }
};

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
