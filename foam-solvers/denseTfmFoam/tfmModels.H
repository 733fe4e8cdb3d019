/*---------------------------------------------------------------------------*\
    denseBed: denseTfmFoam
-------------------------------------------------------------------------------
Class
    Foam::denseTfm::tfmModels

Description
    What denseTfmFoam reads from constant/tfmProperties, and every call into
    the closures library (coupling/closures): the drag law, the radial
    distribution and the KTGF families (solidsPressureModel, viscosityModel,
    conductivityModel, dissipationModel; KineticTheoryModels.h, default the
    thesis's Nieuwland set of models.md §3.2) by name, in the mixture-volume
    convention of GranularState.h.  No correlation constant
    of the thesis is written here.  The optional frictional stress (normal:
    Johnson-Jackson, shear: Schaeffer; off by default, as in the thesis;
    docs/tfm.md explains why the static-bed tests switch the normal stress
    on) is the phase-system core's densePhase::frictionalPressure.

    The KTGF coefficients are evaluated per cell at theta = 1 and scaled by
    theta^n (P_s, gamma_1 ~ theta; mu_s, lambda_s, kappa_s ~ theta^1/2;
    gamma_0 ~ theta^3/2).  That homogeneity is what the algebraic
    (local-equilibrium) theta needs; the constructor checks it against the
    closures at theta = 4 and stops if a closure ever loses it.

    Out-of-range states are never clipped silently: a solids fraction
    brought into [0, 0.999 maxPacking] for the closures is counted
    (closureLimiter), and a ClosureError becomes a FatalError naming the
    cell and the closure's message.

\*---------------------------------------------------------------------------*/

#ifndef denseTfm_tfmModels_H
#define denseTfm_tfmModels_H

#include "fvCFD.H"
#include "closureFields.H"
#include "frictionalPressure.H"
#include "dictionarySelection.H"

#include "denseBed/closures/drag/DragLaws.h"
#include "denseBed/closures/kineticTheory/TwoFluidClosures.h"

#include <cmath>
#include <string>

namespace Foam
{
namespace denseTfm
{

//- KTGF coefficient fields at theta = 1 (cell values; zeroGradient patches)
struct ktgfCoeffs
{
    volScalarField p1;      // P_s/theta [kg/m^3]
    volScalarField dp1;     // d(P_s/theta)/d alpha along g0(alpha) [kg/m^3]
    volScalarField mu1;     // mu_s/sqrt(theta) (mixture volume) [kg/m^2/s * s/m]
    volScalarField lambda1; // lambda_s/sqrt(theta)
    volScalarField kappa1;  // kappa_s/sqrt(theta)
    volScalarField gamma01; // gamma_0/theta^3/2
    volScalarField gamma11; // gamma_1/theta
    volScalarField g0;      // radial distribution [-]

    explicit ktgfCoeffs(const volScalarField& alpha)
    :
        p1(make(alpha, "p1", dimDensity)),
        dp1(make(alpha, "dp1", dimDensity)),
        mu1(make(alpha, "mu1", dimDensity*dimLength)),
        lambda1(make(alpha, "lambda1", dimDensity*dimLength)),
        kappa1(make(alpha, "kappa1", dimDensity*dimLength)),
        gamma01(make(alpha, "gamma01", dimDensity/dimLength)),
        gamma11(make(alpha, "gamma11", dimDensity)),
        g0(make(alpha, "g0", dimless))
    {}

    static volScalarField make
    (
        const volScalarField& alpha,
        const word& name,
        const dimensionSet& dims
    )
    {
        return volScalarField
        (
            IOobject
            (
                IOobject::groupName(name, alpha.group()),
                alpha.time().timeName(),
                alpha.mesh(),
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            alpha.mesh(),
            dimensionedScalar(dims, Zero),
            zeroGradientFvPatchScalarField::typeName
        );
    }
};


class tfmModels
{
public:

    enum class thetaModel { algebraic, transport };

private:

    IOdictionary dict_;

    word dragName_;
    bool noDrag_;
    ::denseBed::closures::drag::DragLawEntry drag_;
    ::denseBed::closures::kineticTheory::RadialDistributionModel rdf_;
    ::denseBed::closures::kineticTheory::SolidsPressureModel pressure_;
    ::denseBed::closures::kineticTheory::ShearViscosityModel viscosity_;
    ::denseBed::closures::kineticTheory::ConductivityModel conductivity_;
    ::denseBed::closures::kineticTheory::DissipationModel dissipation_;

    scalar maxPacking_;
    scalar restitution_;
    thetaModel thetaModel_;
    scalar dp_;
    scalar rhoS_;
    scalar rhoG_;
    scalar muG_;
    scalar residualAlpha_;
    scalar residualAlphaKtgf_;
    scalar thetaMax_;
    scalar velocityLimit_;        // a solids or gas speed above this stops the run [m/s]
    bool benchmarkNoSkip_;        // benchmarking only: do the work an algebraic theta skips

    autoPtr<densePhase::frictionalPressure> friction_;

    mutable denseFoamModels::closureLimiter alphaLimiter_;
    mutable denseFoamModels::closureLimiter thetaLimiter_;


    // Private helpers

    template<class T>
    T readPositive(const dictionary& d, const word& key) const
    {
        return densePhase::positiveEntry<T>(d, "tfmProperties", key);
    }

    ::denseBed::closures::kineticTheory::GranularState state
    (
        scalar alpha,
        scalar theta
    ) const
    {
        return ::denseBed::closures::kineticTheory::granularState
        (
            alpha, dp_, rhoS_, theta, restitution_, maxPacking_, rdf_
        );
    }

    //- P_s/theta at (alpha, g0) with g0 given (P_s is linear in g0)
    scalar p1At(scalar alpha, scalar g0) const
    {
        ::denseBed::closures::kineticTheory::GranularState s
            {alpha, dp_, rhoS_, 1.0, restitution_, g0};
        return pressure_.pressure(s);
    }


public:

    explicit tfmModels(const fvMesh& mesh)
    :
        dict_
        (
            IOobject
            (
                "tfmProperties",
                mesh.time().constant(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            )
        ),
        noDrag_(false),
        drag_{nullptr, nullptr, nullptr},
        rdf_(::denseBed::closures::kineticTheory::defaultRadialDistributionModel()),
        pressure_(::denseBed::closures::kineticTheory::solidsPressureTable().front()),
        viscosity_(::denseBed::closures::kineticTheory::shearViscosityTable().front()),
        conductivity_(::denseBed::closures::kineticTheory::conductivityTable().front()),
        dissipation_(::denseBed::closures::kineticTheory::dissipationTable().front()),
        alphaLimiter_
        (
            "denseTfmFoam closures",
            "alpha.solids outside [0, 0.999 maxPacking]: closures evaluated at the nearest bound"
        ),
        thetaLimiter_
        (
            "denseTfmFoam algebraic Theta",
            "Theta above thetaMax: set to thetaMax"
        )
    {
        using namespace ::denseBed::closures;

        noDrag_ = !densePhase::selectDragLaw(dict_, "tfmProperties", dragName_, drag_);

        rdf_ = densePhase::selectRadialDistribution(dict_, "tfmProperties");
        {
            namespace kt = ::denseBed::closures::kineticTheory;
            const word file("tfmProperties");
            pressure_ = densePhase::selectKineticTheoryModel
            (
                dict_, file, "solidsPressureModel", kt::findSolidsPressureModel,
                kt::solidsPressureModelNames, pressure_
            );
            viscosity_ = densePhase::selectKineticTheoryModel
            (
                dict_, file, "viscosityModel", kt::findShearViscosityModel,
                kt::shearViscosityModelNames, viscosity_
            );
            conductivity_ = densePhase::selectKineticTheoryModel
            (
                dict_, file, "conductivityModel", kt::findConductivityModel,
                kt::conductivityModelNames, conductivity_
            );
            dissipation_ = densePhase::selectKineticTheoryModel
            (
                dict_, file, "dissipationModel", kt::findDissipationModel,
                kt::dissipationModelNames, dissipation_
            );
        }

        maxPacking_ = dict_.get<scalar>("maxPacking");
        if (!(maxPacking_ > 0 && maxPacking_ < 1))
        {
            FatalIOErrorInFunction(dict_)
                << "tfmProperties: maxPacking = " << maxPacking_
                << " must lie in (0, 1) (thesis default 0.60)" << exit(FatalIOError);
        }
        restitution_ = dict_.get<scalar>("restitution");
        if (!(restitution_ > 0 && restitution_ <= 1))
        {
            FatalIOErrorInFunction(dict_)
                << "tfmProperties: restitution = " << restitution_
                << " must lie in (0, 1]" << exit(FatalIOError);
        }

        const word thetaName = dict_.get<word>("granularTemperature");
        if (thetaName == "algebraic")
        {
            thetaModel_ = thetaModel::algebraic;
        }
        else if (thetaName == "transport")
        {
            thetaModel_ = thetaModel::transport;
        }
        else
        {
            FatalIOErrorInFunction(dict_)
                << "tfmProperties: granularTemperature " << thetaName
                << " is unknown; valid values: algebraic, transport"
                << exit(FatalIOError);
        }

        const dictionary& particles = dict_.subDict("particles");
        dp_ = readPositive<scalar>(particles, "diameter");
        rhoS_ = readPositive<scalar>(particles, "density");
        const dictionary& gas = dict_.subDict("gas");
        rhoG_ = readPositive<scalar>(gas, "density");
        muG_ = readPositive<scalar>(gas, "viscosity");

        residualAlpha_ = dict_.getOrDefault<scalar>("residualAlpha", 1e-6);
        // Below this solids fraction the algebraic theta is 0 (no KTGF
        // stress): the dilute mixture-volume viscosity of a near-empty cell
        // is finite at alpha -> 0 and, heated by the meaningless solids
        // velocity there, makes the explicit stress terms unstable.
        residualAlphaKtgf_ = dict_.getOrDefault<scalar>("residualAlphaKtgf", 1e-3);
        thetaMax_ = dict_.getOrDefault<scalar>("thetaMax", 100.0);
        velocityLimit_ = dict_.found("velocityLimit") ? readPositive<scalar>(dict_, "velocityLimit") : 100.0;
        // Benchmarking switch (bench/skip/run_skip.sh, issue 9 §2): with an algebraic theta also evaluate
        // the conductivity and assemble and solve the theta transport equation, then discard both. The
        // results are bitwise those without it; only the cost of the skipped work is added.
        benchmarkNoSkip_ = dict_.getOrDefault<Switch>("benchmarkDisableSkips", false);
        if (benchmarkNoSkip_)
        {
            Info<< "tfmProperties: benchmarkDisableSkips yes: the work skipped for an algebraic theta is "
                << "done and discarded (benchmarking only)" << endl;
        }

        friction_.reset(new densePhase::frictionalPressure(dict_, "tfmProperties", maxPacking_));

        checkHomogeneity();

        Info<< "denseTfmFoam models:" << nl
            << "    dragModel          " << dragName_
            << (noDrag_ ? word(" (no coupling)") : word(word(" (") + drag_.citation + ")")) << nl
            << "    radialDistribution " << rdf_.name << " (" << rdf_.citation << ")" << nl
            << "    solidsPressureModel " << pressure_.name << " (" << pressure_.citation << ")" << nl
            << "    viscosityModel     " << viscosity_.name << " (" << viscosity_.citation << ")" << nl
            << "    conductivityModel  " << conductivity_.name << " (" << conductivity_.citation << ")" << nl
            << "    dissipationModel   " << dissipation_.name << " (" << dissipation_.citation << ")" << nl
            << "    maxPacking " << maxPacking_ << ", restitution " << restitution_ << nl
            << "    granularTemperature " << thetaName << nl
            << "    particles d = " << dp_ << " m, rho = " << rhoS_ << " kg/m3" << nl
            << "    gas rho = " << rhoG_ << " kg/m3, mu = " << muG_ << " Pa s" << nl
            << "    frictionalPressure " << friction_->name()
            << ", frictionalViscosity " << friction_->viscosityName() << nl << endl;
    }


    // Access

        scalar dp() const { return dp_; }
        scalar rhoS() const { return rhoS_; }
        scalar rhoG() const { return rhoG_; }
        scalar muG() const { return muG_; }
        scalar maxPacking() const { return maxPacking_; }
        scalar velocityLimit() const { return velocityLimit_; }
        scalar residualAlpha() const { return residualAlpha_; }
        bool transportTheta() const { return thetaModel_ == thetaModel::transport; }
        //- Benchmarking: solve (and discard) the theta equation of an algebraic theta
        bool benchmarkNoSkip() const { return benchmarkNoSkip_; }
        //- The conductivity kappa_s: only the theta transport equation uses it
        bool needConductivity() const { return transportTheta() || benchmarkNoSkip_; }


    //- Solids fraction the closures see, counted when it is moved
    scalar closureAlpha(scalar a, label& nLimited) const
    {
        const scalar cap =
            ::denseBed::closures::kineticTheory::radialDistributionCapFraction*maxPacking_;
        if (a < 0)
        {
            ++nLimited;
            return 0;
        }
        if (a > cap)
        {
            ++nLimited;
            return cap;
        }
        return a;
    }


    //- Check the theta-homogeneity the scaling relies on (theta = 1 vs 4)
    void checkHomogeneity() const
    {
        using namespace ::denseBed::closures::kineticTheory;
        const scalar a = 0.4*maxPacking_;
        const GranularState s1 = state(a, 1.0), s4 = state(a, 4.0);
        const scalar g1 = dissipation_.divergenceCoefficient(s1);
        const scalar r[5] =
        {
            pressure_.pressure(s4)/pressure_.pressure(s1),
            viscosity_.shearViscosity(s4)/viscosity_.shearViscosity(s1),
            conductivity_.conductivity(s4)/conductivity_.conductivity(s1),
            g1 > 0 ? dissipation_.divergenceCoefficient(s4)/g1 : 4.0,
            dissipation_.rate(s4)/max(dissipation_.rate(s1), VSMALL)
        };
        const scalar expect[5] = {4, 2, 2, 4, 8};
        const char* closure[5] =
        {
            "solidsPressureModel", "viscosityModel", "conductivityModel",
            "dissipationModel (div u)", "dissipationModel"
        };
        for (int i = 0; i < (restitution_ < 1 ? 5 : 3); ++i)
        {
            if (mag(r[i] - expect[i]) > 1e-9*expect[i])
            {
                FatalErrorInFunction
                    << closure[i] << " is not homogeneous in theta (ratio "
                    << r[i] << ", expected " << expect[i]
                    << "): denseTfmFoam's theta scaling needs updating"
                    << exit(FatalError);
            }
        }
    }


    //- KTGF coefficients at theta = 1 for every cell
    void updateKtgf(const volScalarField& alpha, ktgfCoeffs& k) const
    {
        using namespace ::denseBed::closures::kineticTheory;
        label nLimited = 0;
        label celli = 0;
        const bool conductivity = needConductivity();
        try
        {
            forAll(alpha, i)
            {
                celli = i;
                const scalar a = closureAlpha(alpha[i], nLimited);
                const scalar g0 = rdf_.g0(a, maxPacking_);
                const GranularState s{a, dp_, rhoS_, 1.0, restitution_, g0};
                k.g0[i] = g0;
                k.p1[i] = pressure_.pressure(s);
                k.mu1[i] = viscosity_.shearViscosity(s);
                k.lambda1[i] = solidsBulkViscosity(s);
                if (conductivity)
                {
                    // Only the theta transport equation uses kappa_s: an
                    // algebraic theta leaves it at zero (issue 9 §2).
                    k.kappa1[i] = conductivity_.conductivity(s);
                }
                k.gamma01[i] = dissipation_.rate(s);
                k.gamma11[i] = dissipation_.divergenceCoefficient(s);

                // d(P_s/theta)/d alpha from the closure alone: P_s is
                // quadratic in alpha at fixed g0 (3-point difference is
                // exact) and linear in g0 (difference g0 -> 2 g0).
                const scalar h = 1e-2;
                const scalar dPda =
                    (p1At(a + h, g0) - p1At(max(a - h, 0.0), g0))
                   /(a + h - max(a - h, 0.0));
                const scalar dPdg0 = (p1At(a, 2*g0) - p1At(a, g0))/g0;
                k.dp1[i] = dPda + dPdg0*rdf_.dg0(max(a, 1e-3*maxPacking_), maxPacking_);
            }
        }
        catch (const ::denseBed::ClosureError& err)
        {
            FatalErrorInFunction
                << "KTGF closures rejected the state at cell " << celli
                << " (alpha.solids = " << alpha[celli] << ")" << nl
                << "    " << err.what() << exit(FatalError);
        }
        alphaLimiter_.add(nLimited);
        k.p1.correctBoundaryConditions();
        k.dp1.correctBoundaryConditions();
        k.mu1.correctBoundaryConditions();
        k.lambda1.correctBoundaryConditions();
        k.kappa1.correctBoundaryConditions();
        k.gamma01.correctBoundaryConditions();
        k.gamma11.correctBoundaryConditions();
        k.g0.correctBoundaryConditions();
    }


    //- Exchange coefficient beta from the named drag law (cells);
    //  evaluated at max(alpha, residualAlpha) so that a dilute solids
    //  velocity still relaxes to the gas.
    void updateBeta
    (
        const volScalarField& alpha,
        const volVectorField& Ug,
        const volVectorField& Us,
        volScalarField& beta
    ) const
    {
        if (noDrag_)
        {
            beta = dimensionedScalar(beta.dimensions(), Zero);
            return;
        }
        using namespace ::denseBed::closures::drag;
        label nLimited = 0;
        label celli = 0;
        try
        {
            forAll(alpha, i)
            {
                celli = i;
                const scalar a =
                    max(closureAlpha(alpha[i], nLimited), residualAlpha_);
                const DragState s = DragState::monodisperse
                (
                    a, mag(Ug[i] - Us[i]), dp_, rhoG_, muG_
                );
                beta[i] = drag_.evaluate(s).beta;
            }
        }
        catch (const ::denseBed::ClosureError& err)
        {
            FatalErrorInFunction
                << "drag law " << dragName_ << " rejected the state at cell "
                << celli << nl << "    " << err.what() << exit(FatalError);
        }
        alphaLimiter_.add(nLimited);
        beta.correctBoundaryConditions();
    }


    //- Frictional normal stress and its alpha derivative (the phase-system
    //  core's densePhase::frictionalPressure); zero when it is none.
    void frictionalPressure
    (
        const volScalarField& alpha,
        volScalarField& Pf,
        volScalarField& dPf
    ) const
    {
        forAll(alpha, i)
        {
            friction_->evaluate(alpha[i], maxPacking_, Pf[i], dPf[i]);
        }
        Pf.correctBoundaryConditions();
        dPf.correctBoundaryConditions();
    }


    //- Frictional shear viscosity mu_f (Schaeffer) from P_f and the
    //  solids strain rate; untouched (zero) when frictionalViscosity is none.
    void frictionalViscosity
    (
        const volScalarField& Pf,
        const volVectorField& Us,
        volScalarField& muF
    ) const
    {
        if (!friction_->viscous())
        {
            return;
        }
        const volTensorField gradUs(fvc::grad(Us));
        label celli = 0;
        try
        {
            forAll(muF, i)
            {
                celli = i;
                muF[i] = friction_->viscosity(Pf[i], symm(gradUs[i]));
            }
        }
        catch (const ::denseBed::ClosureError& err)
        {
            FatalErrorInFunction
                << "frictional viscosity rejected the state at cell " << celli << nl
                << "    " << err.what() << exit(FatalError);
        }
        muF.correctBoundaryConditions();
    }


    //- Algebraic (local-equilibrium) theta of T4-5 without transport:
    //  0 = -P_s div u + lambda (div u)^2 + 2 mu devD:devD - 3 beta theta
    //      - gamma_0 + gamma_1 div u,
    //  (theta = 0 where alpha <= residualAlphaKtgf), with the theta^n scaling, a quadratic in s = sqrt(theta):
    //  gamma01 s^2 + [(p1 - gamma11) div u + 3 beta] s
    //      - [lambda1 (div u)^2 + 2 mu1 devD:devD] = 0.
    void algebraicTheta
    (
        const volScalarField& alpha,
        const ktgfCoeffs& k,
        const volScalarField& beta,
        const volTensorField& gradUs,
        volScalarField& theta
    ) const
    {
        label nLimited = 0;
        forAll(theta, i)
        {
            const symmTensor D = symm(gradUs[i]);
            const scalar divU = tr(D);
            const symmTensor devD = dev(D);
            const scalar a = k.gamma01[i];
            const scalar b = (k.p1[i] - k.gamma11[i])*divU + 3*beta[i];
            const scalar c = k.lambda1[i]*sqr(divU) + 2*k.mu1[i]*(devD && devD);
            scalar s = 0;
            // No solids, no granular temperature (the dilute mixture-volume
            // viscosity would otherwise heat empty cells without bound).
            if (c > 0 && alpha[i] > residualAlphaKtgf_)
            {
                const scalar disc = std::sqrt(max(sqr(b) + 4*a*c, 0.0));
                if (b >= 0)
                {
                    s = 2*c/(b + disc + VSMALL);
                }
                else if (a > 0)
                {
                    s = (-b + disc)/(2*a);
                }
                else
                {
                    s = std::sqrt(thetaMax_);
                }
            }
            scalar th = sqr(s);
            if (th > thetaMax_)
            {
                ++nLimited;
                th = thetaMax_;
            }
            theta[i] = th;
        }
        thetaLimiter_.add(nLimited);
        theta.correctBoundaryConditions();
    }
};


} // End namespace denseTfm
} // End namespace Foam

#endif

// ************************************************************************* //
