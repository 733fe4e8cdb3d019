/*---------------------------------------------------------------------------*\
    denseBed: denseMfmFoam
-------------------------------------------------------------------------------
Class
    Foam::denseMfm::mfmModels

Description
    What denseMfmFoam reads from constant/mfmProperties, and every call into
    the closures library: the N-species MFM constitutive relations
    (multiFluid::multiFluidClosures, mfm-closures.md), the gas-species drag
    by name with the local Sauter mean, the radial distribution by name and
    the maximum packing (fixed, or the shifted Brouwers relation of thesis
    Eq. 2.48).  No correlation constant of the thesis is written here.

    Out-of-range states are never clipped silently: species fractions
    scaled into the closures' range are counted (closureLimiter), and a
    ClosureError becomes a FatalError naming the cell.

\*---------------------------------------------------------------------------*/

#ifndef denseMfm_mfmModels_H
#define denseMfm_mfmModels_H

#include "fvCFD.H"
#include "closureFields.H"
#include "frictionalPressure.H"
#include "dictionarySelection.H"

#include "denseBed/closures/drag/DragLaws.h"
#include "denseBed/closures/drag/SauterMean.h"
#include "denseBed/closures/kineticTheory/MaxPacking.h"
#include "denseBed/closures/kineticTheory/RadialDistributions.h"
#include "denseBed/closures/multiFluid/MfmConstitutive.h"

#include <cmath>

namespace Foam
{
namespace denseMfm
{

namespace mf = ::denseBed::closures::multiFluid;
namespace kt = ::denseBed::closures::kineticTheory;

class mfmModels
{
public:

    enum class packingModel { fixed, shiftedBrouwers };

private:

    IOdictionary dict_;

    wordList names_;
    scalarList diameter_;
    scalarList density_;

    word dragName_;
    bool noDrag_;
    ::denseBed::closures::drag::DragLawEntry drag_;
    kt::RadialDistributionModel rdf_;

    packingModel packing_;
    scalar maxPacking_;            // fixed value, or eps_max at a 50/50 mixture
    scalar packingAnchor_;         // c_L where eps_max is the given value (0.5 or 0)
    kt::Brouwers2006Options brouwers_;
    scalar restitution_;
    mf::MfmOptions options_;

    scalar rhoG_;
    scalar muG_;
    scalar residualAlpha_;
    scalar residualAlphaKtgf_;
    scalar thetaMin_;
    scalar thetaMax_;             // cap of Theta [J]: thetaMax [m2/s2] x the lightest particle mass
    scalar velocityLimit_;        // a species or gas speed above this stops the run [m/s]

    autoPtr<densePhase::frictionalPressure> friction_;
    bool frictionByMass_;         // P_f shared by mass fraction (default) or by number fraction
    bool viscousByMass_;          // mixture viscous stress shared by mass fraction, not mu_i/mu_s

    mutable denseFoamModels::closureLimiter alphaLimiter_;


    template<class T>
    T readPositive(const dictionary& d, const word& key, const T def) const
    {
        return d.found(key) ? readPositive<T>(d, key) : def;
    }

    template<class T>
    T readPositive(const dictionary& d, const word& key) const
    {
        return densePhase::positiveEntry<T>(d, "mfmProperties", key);
    }


public:

    explicit mfmModels(const fvMesh& mesh)
    :
        dict_
        (
            IOobject
            (
                "mfmProperties",
                mesh.time().constant(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            )
        ),
        noDrag_(false),
        drag_{nullptr, nullptr, nullptr},
        rdf_(kt::defaultRadialDistributionModel()),
        packing_(packingModel::fixed),
        packingAnchor_(0.5),
        alphaLimiter_
        (
            "denseMfmFoam closures",
            "species fractions outside [0, 0.999 maxPacking]: closures evaluated at the nearest bound"
        )
    {
        using namespace ::denseBed::closures;

        // Species, in the order of the species dictionary.
        const dictionary& sp = dict_.subDict("species");
        names_ = sp.toc();
        const label N = names_.size();
        if (N < 1 || N > mf::maxSpecies)
        {
            FatalIOErrorInFunction(sp)
                << "mfmProperties: species has " << N << " entries; 1 to "
                << mf::maxSpecies << " species are supported" << exit(FatalIOError);
        }
        diameter_.setSize(N);
        density_.setSize(N);
        forAll(names_, i)
        {
            if (names_[i] == "gas" || names_[i] == "solids")
            {
                FatalIOErrorInFunction(sp)
                    << "mfmProperties: species." << names_[i] << ": the names gas and solids are"
                    << " taken (U.gas, alpha.solids = the total); name the species otherwise"
                    << exit(FatalIOError);
            }
            if (!sp.isDict(names_[i]))
            {
                FatalIOErrorInFunction(sp)
                    << "mfmProperties: species." << names_[i]
                    << " must be a dictionary { diameter <m>; density <kg/m3>; }"
                    << exit(FatalIOError);
            }
            const dictionary& s = sp.subDict(names_[i]);
            diameter_[i] = readPositive<scalar>(s, "diameter");
            density_[i] = readPositive<scalar>(s, "density");
        }

        noDrag_ = !densePhase::selectDragLaw(dict_, "mfmProperties", dragName_, drag_);

        rdf_ = densePhase::selectRadialDistribution(dict_, "mfmProperties");

        // maxPacking 0.60;  or  maxPacking { model shiftedBrouwers; valueAtHalf 0.60; } (thesis Eq. 2.48
        // recipe: the run label is eps_max of a 50/50 cell) or { model shiftedBrouwers; monodisperseValue
        // 0.60; } (a one-species region has eps_max = 0.60, the fixed value of a TFM run); optional
        // exponentPlacement amplitude|skew|none and skewSign negative|positive.
        if (dict_.isDict("maxPacking"))
        {
            const dictionary& mp = dict_.subDict("maxPacking");
            const word model = mp.get<word>("model");
            if (model == "fixed")
            {
                packing_ = packingModel::fixed;
                maxPacking_ = mp.get<scalar>("value");
            }
            else if (model == "shiftedBrouwers")
            {
                packing_ = packingModel::shiftedBrouwers;
                if (mp.found("valueAtHalf") == mp.found("monodisperseValue"))
                {
                    FatalIOErrorInFunction(mp)
                        << "mfmProperties: maxPacking (shiftedBrouwers) needs exactly one of"
                        << " valueAtHalf (eps_max of a 50/50 cell, the thesis label) or"
                        << " monodisperseValue (eps_max of a one-species cell)" << exit(FatalIOError);
                }
                packingAnchor_ = mp.found("valueAtHalf") ? 0.5 : 0.0;
                maxPacking_ = mp.get<scalar>(packingAnchor_ > 0 ? "valueAtHalf" : "monodisperseValue");
                if (N != 2)
                {
                    FatalIOErrorInFunction(mp)
                        << "mfmProperties: maxPacking.model shiftedBrouwers is the binary"
                        << " relation of thesis Eq. 2.48 and needs 2 species, not " << N
                        << exit(FatalIOError);
                }
                try
                {
                    if (mp.found("exponentPlacement"))
                    {
                        brouwers_.exponentPlacement =
                            kt::brouwersExponentPlacementByName(mp.get<word>("exponentPlacement"));
                    }
                    if (mp.found("skewSign"))
                    {
                        brouwers_.skewSign = kt::brouwersSkewSignByName(mp.get<word>("skewSign"));
                    }
                }
                catch (const ::denseBed::ClosureError& err)
                {
                    FatalIOErrorInFunction(mp)
                        << "mfmProperties: maxPacking: " << err.what() << exit(FatalIOError);
                }
            }
            else
            {
                FatalIOErrorInFunction(mp)
                    << "mfmProperties: maxPacking.model " << model
                    << " is unknown; valid values: fixed, shiftedBrouwers" << exit(FatalIOError);
            }
        }
        else
        {
            maxPacking_ = dict_.get<scalar>("maxPacking");
        }
        if (!(maxPacking_ > 0 && maxPacking_ < 1))
        {
            FatalIOErrorInFunction(dict_)
                << "mfmProperties: maxPacking = " << maxPacking_
                << " must lie in (0, 1) (thesis default 0.60)" << exit(FatalIOError);
        }

        restitution_ = dict_.get<scalar>("restitution");
        if (!(restitution_ > 0 && restitution_ <= 1))
        {
            FatalIOErrorInFunction(dict_)
                << "mfmProperties: restitution = " << restitution_
                << " must lie in (0, 1]" << exit(FatalIOError);
        }

        options_.sonineDiffusion = dict_.getOrDefault<label>("sonineDiffusion", 2);
        if (options_.sonineDiffusion != 1 && options_.sonineDiffusion != 2)
        {
            FatalIOErrorInFunction(dict_)
                << "mfmProperties: sonineDiffusion = " << options_.sonineDiffusion
                << " must be 1 (first approximation K(0), no thermal force) or 2"
                << " (second Sonine term: Schur-corrected friction and thermal force)"
                << exit(FatalIOError);
        }

        const dictionary& gas = dict_.subDict("gas");
        rhoG_ = readPositive<scalar>(gas, "density");
        muG_ = readPositive<scalar>(gas, "viscosity");

        // Inertia and drag floor of a species (as denseTfmFoam).  A larger
        // floor (1e-3) kept a trace species stable but also made it a tracer
        // of the gas: its weight, carried by the actual alpha on the faces,
        // no longer matched its floored inertia, and the small species was
        // blown into the freeboard (docs/mfm.md, "Open defect").
        residualAlpha_ = dict_.getOrDefault<scalar>("residualAlpha", 1e-6);
        // Thesis (L2867-2877): particle-particle interaction needs 0.01% solids.
        residualAlphaKtgf_ = dict_.getOrDefault<scalar>("residualAlphaKtgf", 1e-4);
        // theta floor of the closures [J]: they need theta > 0.
        thetaMin_ = dict_.getOrDefault<scalar>("thetaMin", 1e-20);
        // Cap of the fluctuation energy per unit mass of the lightest species [m2/s2] (as
        // denseTfmFoam's thetaMax): dilute cells, whose mixture-volume viscosity stays finite as
        // alpha -> 0, can otherwise heat without bound.  Each use is counted and reported.
        {
            scalar mMin = GREAT;
            forAll(names_, i)
            {
                mMin = min(mMin, particleMass(i));
            }
            thetaMax_ = readPositive<scalar>(dict_, "thetaMax", 100.0)*mMin;
        }
        velocityLimit_ = readPositive<scalar>(dict_, "velocityLimit", 100.0);

        friction_.reset(new densePhase::frictionalPressure(dict_, "mfmProperties", maxPacking_));
        // Share of the frictional normal stress among the species (docs/mfm.md): massFraction, as
        // every mixture stress outside the thermodynamic force in the diffusion force of
        // mfm-closures.md (6.3), so that it drives no relative motion; numberFraction, the share of
        // the kinetic pressure, was the earlier choice (it drives the small particles up a packed bed).
        frictionByMass_ =
            !densePhase::isSecondChoice(dict_, "mfmProperties", "frictionalStressShare", "massFraction", "numberFraction");
        // Share of the mixture viscous stress among the species (mfm-closures.md §8.4: the split is
        // not fixed at Navier-Stokes order, and tau_i = w_i tau_s is an acceptable alternative):
        // kineticTheory, mu_i/mu_s and lambda_i/lambda_s of the cell; massFraction, w_i.  Above a
        // packed bed the kinetic-theory share gives a trace species in a dilute cell up to 2.6
        // times its mass share of the stress that the dense cell below transmits, and on the
        // thesis grid with residualAlphaKtgf 1e-4 that relative motion grows about 1.5x per 20
        // steps whatever the time step (docs/mfm.md); the mass-fraction share drives none.
        viscousByMass_ =
            densePhase::isSecondChoice(dict_, "mfmProperties", "viscousStressShare", "kineticTheory", "massFraction");
        if (friction_->viscous())
        {
            FatalIOErrorInFunction(dict_)
                << "mfmProperties: frictionalViscosity " << friction_->viscosityName()
                << " is a denseTfmFoam model; denseMfmFoam has the frictional normal stress "
                << "only: set frictionalViscosity none" << exit(FatalIOError);
        }

        Info<< "denseMfmFoam models:" << nl << "    " << N << " species:";
        forAll(names_, i)
        {
            Info<< " " << names_[i] << " (d = " << diameter_[i] << " m, rho = "
                << density_[i] << " kg/m3)";
        }
        Info<< nl
            << "    dragModel          " << dragName_
            << (noDrag_ ? word(" (no coupling)") : word(word(" (") + drag_.citation + ")")) << nl
            << "    radialDistribution " << rdf_.name << " (" << rdf_.citation << ")" << nl
            << "    maxPacking "
            << (packing_ == packingModel::fixed ? "fixed " : packingAnchor_ > 0 ? "shiftedBrouwers, at 50/50 " : "shiftedBrouwers, monodisperse ")
            << maxPacking_ << ", restitution " << restitution_
            << ", sonineDiffusion " << options_.sonineDiffusion << nl
            << "    gas rho = " << rhoG_ << " kg/m3, mu = " << muG_ << " Pa s" << nl
            << "    frictionalPressure " << friction_->name() << ", shared by "
            << (frictionByMass_ ? "mass fraction" : "number fraction") << nl
            << "    viscous stress shared by " << (viscousByMass_ ? "mass fraction" : "kinetic theory (mu_i/mu_s)")
            << nl << endl;
    }


    // Access

        label nSpecies() const { return names_.size(); }
        const wordList& names() const { return names_; }
        scalar diameter(label i) const { return diameter_[i]; }
        scalar density(label i) const { return density_[i]; }
        scalar particleVolume(label i) const { return constant::mathematical::pi*pow3(diameter_[i])/6; }
        scalar particleMass(label i) const { return density_[i]*particleVolume(i); }
        scalar rhoG() const { return rhoG_; }
        scalar muG() const { return muG_; }
        scalar residualAlpha() const { return residualAlpha_; }
        scalar residualAlphaKtgf() const { return residualAlphaKtgf_; }
        scalar thetaMin() const { return thetaMin_; }
        scalar thetaMax() const { return thetaMax_; }
        scalar velocityLimit() const { return velocityLimit_; }
        bool compositionDependentPacking() const { return packing_ != packingModel::fixed; }
        const densePhase::frictionalPressure& friction() const { return *friction_; }
        bool frictionByMass() const { return frictionByMass_; }
        bool viscousByMass() const { return viscousByMass_; }
        const denseFoamModels::closureLimiter& limiter() const { return alphaLimiter_; }


    //- Maximum packing of a cell from its species fractions; the same value
    //  goes to g0 (and A_s, the chemical potential) and to the bounds.
    scalar cellMaxPacking(const scalar* eps) const
    {
        if (packing_ == packingModel::fixed)
        {
            return maxPacking_;
        }
        // Species 0/1 ordered by size: "large" is the larger diameter.
        const label L = diameter_[1] > diameter_[0] ? 1 : 0;
        const label S = 1 - L;
        const scalar total = max(eps[0], 0.0) + max(eps[1], 0.0);
        const scalar cL = total > 0 ? max(eps[L], 0.0)/total : 0.5;
        const scalar u = diameter_[L]/diameter_[S];
        return kt::anchoredBrouwersMaxPacking(cL, u, maxPacking_, packingAnchor_, brouwers_);
    }


    //- Species fractions the closures see: each >= 0, total <= 0.999 eps_max
    //  (scaled together), counted when moved.
    void closureFractions(const scalar* eps, const scalar epsMax, scalar* out, label& nLimited) const
    {
        const label N = nSpecies();
        scalar total = 0;
        bool moved = false;
        for (label i = 0; i < N; ++i)
        {
            out[i] = eps[i];
            if (out[i] < 0)
            {
                out[i] = 0;
                moved = true;
            }
            total += out[i];
        }
        const scalar cap = kt::radialDistributionCapFraction*epsMax;
        if (total > cap)
        {
            for (label i = 0; i < N; ++i)
            {
                out[i] *= cap/total;
            }
            moved = true;
        }
        if (moved)
        {
            ++nLimited;
        }
    }


    //- Closure input of one cell
    void setInput
    (
        mf::MfmInput& in,
        const scalar* eps,
        const scalar epsMax,
        const scalar theta,
        const scalar divU
    ) const
    {
        const label N = nSpecies();
        in.numberOfSpecies = N;
        for (label i = 0; i < N; ++i)
        {
            in.diameter[i] = diameter_[i];
            in.density[i] = density_[i];
            in.solidsFraction[i] = eps[i];
        }
        in.setRestitution(restitution_);
        in.granularTemperature = max(theta, thetaMin_);
        in.maxPacking = epsMax;
        in.radialDistribution = rdf_;
        in.velocityDivergence = divU;
        in.options = options_;
    }


    //- Gas-species exchange coefficient beta_i, at max(eps_i, residualAlpha),
    //  with the local Sauter mean diameter (thesis Eq. 5.4)
    scalar beta(const label i, const scalar* eps, const scalar slip) const
    {
        if (noDrag_)
        {
            return 0;
        }
        using namespace ::denseBed::closures::drag;
        const label N = nSpecies();
        const scalar epsI = max(eps[i], residualAlpha_);
        scalar phi = 0;
        for (label j = 0; j < N; ++j)
        {
            phi += j == i ? epsI : eps[j];
        }
        const scalar dS = N == 1 ? diameter_[0] : sauterMeanDiameter(eps, diameter_.cdata(), N, diameter_[i]);
        const DragState s = DragState::polydisperse(phi, epsI, slip, diameter_[i], dS, rhoG_, muG_);
        return drag_.evaluate(s).beta;
    }


    void addLimited(label n) const { alphaLimiter_.add(n); }
};


} // End namespace denseMfm
} // End namespace Foam

#endif

// ************************************************************************* //
