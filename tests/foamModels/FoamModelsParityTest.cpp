// Layer parity: every model of libdenseFoamModels, evaluated by OpenFOAM v1912 on the fluidisedBed
// mesh, equals the closure it wraps to 1e-12 relative (style.md convention 7: the lists are iterated,
// so a law added to DragLaws.h or an RDF added to RadialDistributions.h is tested here unchanged).
//
// Run as: foamModelsParityTests -case <prepared laminar/fluidisedBed case> (tests/foamModels/CMakeLists.txt).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "denseBed/closures/drag/DragLaws.h"
#include "denseBed/closures/kineticTheory/TwoFluidClosures.h"

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "gravityMeshObject.H"
#include "mathematicalConstants.H"
#include "twoPhaseSystem.H"
#include "orderedPhasePair.H"
#include "dragModel.H"
#include "radialModel.H"
#include "granularPressureModel.H"
#include "viscosityModel.H"
#include "conductivityModel.H"

namespace {

namespace drag = denseBed::closures::drag;
namespace kt = denseBed::closures::kineticTheory;

constexpr double tolerance = 1e-12;

Foam::Time* runTime = nullptr;
Foam::fvMesh* mesh = nullptr;

template <class T>
struct Tag {
    using type = T;
};

template <class... Laws, class F>
void forEachDragLaw(drag::DragLawList<Laws...>, F f) {
    (f(Tag<Laws>{}), ...);
}

template <class... Models, class F>
void forEachRadialModel(kt::RadialDistributionList<Models...>, F f) {
    (f(Tag<Models>{}), ...);
}

double largestRelativeDifference = 0;  // over every comparison of the current test

::testing::AssertionResult relativelyEqual(double actual, double expected, const std::string& where) {
    const double scale = std::max(std::abs(expected), 1e-300);
    largestRelativeDifference = std::max(largestRelativeDifference, std::abs(actual - expected) / scale);
    if (std::isfinite(actual) && std::abs(actual - expected) <= tolerance * scale)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << where << ": got " << actual << ", expected " << expected
                                         << " (relative difference " << std::abs(actual - expected) / scale
                                         << ")";
}

// expected(i, patch) for every cell (patch = -1) and every boundary face value of result.
void expectEverywhere(const Foam::volScalarField& result, const std::function<double(Foam::label, Foam::label)>& expected,
                      const std::string& what, const std::function<bool(Foam::label, Foam::label)>& where = nullptr) {
    int checked = 0;
    largestRelativeDifference = 0;
    for (Foam::label i = 0; i < result.size(); ++i) {
        if (where && !where(i, -1)) continue;
        ASSERT_TRUE(relativelyEqual(result[i], expected(i, -1), what + " cell " + std::to_string(i)));
        ++checked;
    }
    forAll(result.boundaryField(), patchi) {
        const Foam::fvPatchScalarField& p = result.boundaryField()[patchi];
        forAll(p, i) {
            if (where && !where(i, patchi)) continue;
            ASSERT_TRUE(relativelyEqual(p[i], expected(i, patchi), what + " patch " + std::to_string(patchi) +
                                                                        " face " + std::to_string(i)));
            ++checked;
        }
    }
    EXPECT_GT(checked, 100) << what;
    std::cout << "  " << what << ": " << checked << " values, largest relative difference "
              << largestRelativeDifference << std::endl;
    largestRelativeDifference = 0;
}

double valueAt(const Foam::volScalarField& f, Foam::label i, Foam::label patchi) {
    return patchi < 0 ? f[i] : f.boundaryField()[patchi][i];
}

// A calculated field with fn(cell index) in cells and fn(-1 - face) on the patches.
std::unique_ptr<Foam::volScalarField> makeField(const char* name, const Foam::dimensionSet& dims,
                                                const std::function<double(Foam::label)>& fn) {
    auto f = std::make_unique<Foam::volScalarField>(
        Foam::IOobject(name, runTime->timeName(), *mesh, Foam::IOobject::NO_READ, Foam::IOobject::NO_WRITE, false),
        *mesh, Foam::dimensionedScalar(dims, Foam::Zero));
    forAll(*f, i) (*f)[i] = fn(i);
    Foam::volScalarField::Boundary& b = f->boundaryFieldRef();
    forAll(b, patchi) forAll(b[patchi], i) b[patchi][i] = fn(-1 - i - 7 * patchi);
    return f;
}

// ------------------------------------------------------------------------------------------------
// Drag: K of denseBed::<Law> equals the closure's beta = 18 mu eps_g eps_s F/d^2.

class FoamModelsDrag : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const Foam::meshObjects::gravity& g = Foam::meshObjects::gravity::New(*runTime);
        fluid = new Foam::twoPhaseSystem(*mesh, g);
        Foam::phaseModel& particles = fluid->phase1();
        Foam::phaseModel& air = fluid->phase2();
        ASSERT_EQ(particles.name(), "particles");

        // A spread of states: phi in [0, 0.6] across the 0.2 switch, exact 0 and values below
        // residualAlpha, slip 1e-3 .. 100 m/s (Re up to about 2000).
        Foam::volScalarField& alpha1 = particles;
        Foam::volScalarField& alpha2 = air;
        forAll(alpha1, i) {
            const double phi = (i % 3 == 0) ? 0.6 * ((i / 3) % 101) / 100.0 : (i % 7 == 1 ? 1e-8 : 0.59 * ((i * 37) % 1000) / 1000.0);
            alpha1[i] = phi;
            air.U()[i] = Foam::vector(0, 1e-3 * std::pow(10.0, 5.0 * ((i * 13) % 997) / 997.0), 0.01 * (i % 5));
            particles.U()[i] = Foam::vector(0.02 * (i % 3), 0, 0);
        }
        alpha1.correctBoundaryConditions();
        alpha2 = Foam::scalar(1) - alpha1;  // as twoPhaseEulerFoam does, boundary values included
        air.U().correctBoundaryConditions();
        particles.U().correctBoundaryConditions();

        pair = new Foam::orderedPhasePair(particles, air, g, Foam::phasePair::scalarTable(fluid->lookup("sigma")),
                                          Foam::phasePair::dictTable());
    }
    static void TearDownTestSuite() {
        delete pair;
        delete fluid;
    }
    static Foam::twoPhaseSystem* fluid;
    static Foam::orderedPhasePair* pair;
};
Foam::twoPhaseSystem* FoamModelsDrag::fluid = nullptr;
Foam::orderedPhasePair* FoamModelsDrag::pair = nullptr;

TEST_F(FoamModelsDrag, EveryLawIsSelectableByItsClosureName) {
    forEachDragLaw(drag::AllDragLaws{}, [](auto tag) {
        using Law = typename decltype(tag)::type;
        const Foam::word name = Foam::word("denseBed::") + Law::name;
        EXPECT_TRUE(Foam::dragModel::dictionaryConstructorTablePtr_->found(name)) << name;
    });
    EXPECT_TRUE(Foam::dragModel::dictionaryConstructorTablePtr_->found("GidaspowErgunWenYu"));  // stock kept
}

TEST_F(FoamModelsDrag, EveryLawsKEqualsTheClosureBeta) {
    const Foam::phaseModel& particles = pair->dispersed();
    const Foam::phaseModel& air = pair->continuous();
    const Foam::volScalarField magUr(pair->magUr());
    const Foam::volScalarField d(particles.d());
    const Foam::volScalarField& rho = air.rho();
    const Foam::volScalarField nu(air.nu());
    const double residualAlpha = particles.residualAlpha().value();
    ASSERT_GT(residualAlpha, 0.0);

    Foam::dictionary swarm;
    swarm.add("type", Foam::word("none"));
    Foam::dictionary dict;
    dict.add("swarmCorrection", swarm);

    int nWenYuBranch = 0, nErgunBranch = 0, nResidual = 0;
    forEachDragLaw(drag::AllDragLaws{}, [&](auto tag) {
        using Law = typename decltype(tag)::type;
        const Foam::word name = Foam::word("denseBed::") + Law::name;
        dict.set("type", name);
        auto ctor = Foam::dragModel::dictionaryConstructorTablePtr_->cfind(name);
        ASSERT_TRUE(ctor.found()) << name;
        Foam::autoPtr<Foam::dragModel> model(ctor()(dict, *pair, false));
        EXPECT_EQ(model->type(), name);
        const Foam::volScalarField K(model->K());
        EXPECT_EQ(K.dimensions(), Foam::dragModel::dimK);

        expectEverywhere(
            K,
            [&](Foam::label i, Foam::label p) {
                const double phi = valueAt(particles, i, p);
                const double rhoG = valueAt(rho, i, p);
                const auto s = drag::DragState::monodisperse(phi, valueAt(magUr, i, p), valueAt(d, i, p), rhoG,
                                                             rhoG * valueAt(nu, i, p));
                const auto r = Law::evaluate(s);
                if (phi >= residualAlpha) return r.beta;
                // Below residualAlpha_d v1912 keeps K = residualAlpha_d Ki (dragModel.C)
                return residualAlpha * 18.0 * s.gasViscosity * s.gasFraction() * r.F / (s.diameter * s.diameter);
            },
            name);

        if (name == "denseBed::ErgunWenYu") {
            forAll(K, i) {
                const double phi = particles[i];
                if (phi < residualAlpha) ++nResidual;
                else if (phi > drag::ergunWenYuSwitch) ++nErgunBranch;
                else ++nWenYuBranch;
            }
        }
    });
    // The states covered both branches of the switch and the residual range.
    EXPECT_GT(nWenYuBranch, 100);
    EXPECT_GT(nErgunBranch, 100);
    EXPECT_GT(nResidual, 100);
}

// OpenFOAM's own Ergun, WenYu and GidaspowErgunWenYu are the same correlations written in v1912's
// conventions (CdRe, Re = |U_r| d/nu): they must give our K, an independent check of the conversion.
TEST_F(FoamModelsDrag, ErgunWenYuLawsEqualTheStockModels) {
    Foam::dictionary swarm;
    swarm.add("type", Foam::word("none"));
    Foam::dictionary dict;
    dict.add("swarmCorrection", swarm);
    dict.add("residualRe", 1e-3);
    auto K = [&](const char* name) {
        auto ctor = Foam::dragModel::dictionaryConstructorTablePtr_->cfind(name);
        EXPECT_TRUE(ctor.found()) << name;
        Foam::autoPtr<Foam::dragModel> model(ctor()(dict, *pair, false));
        return Foam::volScalarField(model->K());
    };
    const Foam::phaseModel& particles = pair->dispersed();
    for (const auto& [ours, stock] : {std::pair<const char*, const char*>{"denseBed::Ergun", "Ergun"},
                                      {"denseBed::WenYu", "WenYu"},
                                      {"denseBed::ErgunWenYu", "GidaspowErgunWenYu"}}) {
        const Foam::volScalarField Kours(K(ours)), Kstock(K(stock));
        expectEverywhere(
            Kours, [&](Foam::label i, Foam::label p) { return valueAt(Kstock, i, p); },
            std::string(ours) + " vs stock " + stock,
            // Stock Ergun uses 1 - alpha_c for phi, which loses digits as phi -> 0 (5e-9 relative at
            // phi = 1e-8, cancellation, not a convention difference): compare where phi >= 1e-3.
            [&](Foam::label i, Foam::label p) { return valueAt(particles, i, p) >= 1e-3; });
    }
}

// ------------------------------------------------------------------------------------------------
// Kinetic theory: g0, g0prime, P_s/Theta and its derivative, nu, kappa.

class FoamModelsKineticTheory : public ::testing::Test {
protected:
    static constexpr double alphaMax = 0.60;  // the thesis value
    static constexpr double rhoS = 2500.0;
    static constexpr double dS = 3e-4;

    static void SetUpTestSuite() {
        // alpha spans [0, alphaMax) including exact 0 and the 0.999 alphaMax cap region
        alpha = makeField("alpha", Foam::dimless, [](Foam::label i) {
                    const Foam::label k = i < 0 ? -i : i;
                    if (k % 11 == 0) return 0.0;
                    if (k % 13 == 0) return 0.9995 * alphaMax;
                    return 0.999 * alphaMax * ((k * 7919) % 10007) / 10007.0;
                }).release();
        Theta = makeField("Theta", Foam::dimensionSet(0, 2, -2, 0, 0), [](Foam::label i) {
                    const Foam::label k = i < 0 ? -i : i;
                    return k % 17 == 0 ? 0.0 : 1e-6 * std::pow(10.0, 6.0 * ((k * 31) % 1009) / 1009.0);
                }).release();
        rho = makeField("rho", Foam::dimDensity, [](Foam::label) { return rhoS; }).release();
        da = makeField("d", Foam::dimLength, [](Foam::label i) { return dS * (1.0 + 0.5 * ((i < 0 ? -i : i) % 3)); })
                 .release();
        coeffs.add("alphaMax", alphaMax);
        coeffs.add("radialModel", Foam::word("denseBed::MaAhmadi"));
        coeffs.add("granularPressureModel", Foam::word("denseBed::Nieuwland"));
        coeffs.add("viscosityModel", Foam::word("denseBed::Nieuwland"));
        coeffs.add("conductivityModel", Foam::word("denseBed::Nieuwland"));
    }
    static void TearDownTestSuite() {
        delete alpha;
        delete Theta;
        delete rho;
        delete da;
    }
    static Foam::volScalarField *alpha, *Theta, *rho, *da;
    static Foam::dictionary coeffs;
};
Foam::volScalarField* FoamModelsKineticTheory::alpha = nullptr;
Foam::volScalarField* FoamModelsKineticTheory::Theta = nullptr;
Foam::volScalarField* FoamModelsKineticTheory::rho = nullptr;
Foam::volScalarField* FoamModelsKineticTheory::da = nullptr;
Foam::dictionary FoamModelsKineticTheory::coeffs;

TEST_F(FoamModelsKineticTheory, EveryRadialModelEqualsTheClosure) {
    const Foam::dimensionedScalar aMax("alphaMax", Foam::dimless, alphaMax);
    const Foam::dimensionedScalar aMinFriction("alphaMinFriction", Foam::dimless, 0.5);
    forEachRadialModel(kt::AllRadialDistributions{}, [&](auto tag) {
        using Model = typename decltype(tag)::type;
        const Foam::word name = Foam::word("denseBed::") + Model::name;
        Foam::dictionary dict(coeffs);
        dict.set("radialModel", name);
        Foam::autoPtr<Foam::kineticTheoryModels::radialModel> model(
            Foam::kineticTheoryModels::radialModel::New(dict));
        const Foam::volScalarField g0(model->g0(*alpha, aMinFriction, aMax));
        const Foam::volScalarField g0prime(model->g0prime(*alpha, aMinFriction, aMax));
        expectEverywhere(g0, [&](Foam::label i, Foam::label p) { return Model::g0(valueAt(*alpha, i, p), alphaMax); },
                         name + " g0");
        // SinclairJackson's dg0 is infinite at 0: the wrapper floors alpha at 1e-3 there (as stock)
        const bool sj = name == "denseBed::SinclairJackson";
        expectEverywhere(
            g0prime,
            [&](Foam::label i, Foam::label p) {
                const double a = valueAt(*alpha, i, p);
                return Model::dg0(sj ? std::max(a, 1e-3) : a, alphaMax);
            },
            name + " g0prime");
    });
}

TEST_F(FoamModelsKineticTheory, AlphaAtOrAboveAlphaMaxIsEvaluatedAtTheClosureCap) {
    const Foam::dimensionedScalar aMax("alphaMax", Foam::dimless, alphaMax);
    const Foam::dimensionedScalar aMinFriction("alphaMinFriction", Foam::dimless, 0.5);
    std::unique_ptr<Foam::volScalarField> dense(
        makeField("alphaDense", Foam::dimless, [](Foam::label i) { return i % 2 ? alphaMax : 0.7; }));
    Foam::autoPtr<Foam::kineticTheoryModels::radialModel> model(Foam::kineticTheoryModels::radialModel::New(coeffs));
    const Foam::volScalarField g0(model->g0(*dense, aMinFriction, aMax));
    const double capped = kt::MaAhmadi::g0(kt::radialDistributionCapFraction * alphaMax, alphaMax);
    forAll(g0, i) {
        ASSERT_TRUE(relativelyEqual(g0[i], capped, "cell " + std::to_string(i)));
    }
}

TEST_F(FoamModelsKineticTheory, NieuwlandPressureViscosityConductivityEqualTheClosures) {
    const Foam::dimensionedScalar aMax("alphaMax", Foam::dimless, alphaMax);
    const Foam::dimensionedScalar aMinFriction("alphaMinFriction", Foam::dimless, 0.5);
    using namespace Foam::kineticTheoryModels;
    Foam::autoPtr<radialModel> radial(radialModel::New(coeffs));
    Foam::autoPtr<granularPressureModel> pressure(granularPressureModel::New(coeffs));
    Foam::autoPtr<viscosityModel> viscosity(viscosityModel::New(coeffs));
    Foam::autoPtr<conductivityModel> conductivity(conductivityModel::New(coeffs));

    const Foam::volScalarField g0(radial->g0(*alpha, aMinFriction, aMax));
    const Foam::volScalarField g0prime(radial->g0prime(*alpha, aMinFriction, aMax));

    for (const double e : {0.8, 0.97, 1.0}) {
        const Foam::dimensionedScalar ed("e", Foam::dimless, e);
        const std::string tag = " e = " + std::to_string(e);
        auto state = [&](Foam::label i, Foam::label p) {
            return kt::GranularState{valueAt(*alpha, i, p), valueAt(*da, i, p),        valueAt(*rho, i, p),
                                     valueAt(*Theta, i, p), e,                         valueAt(g0, i, p)};
        };

        const Foam::volScalarField PsCoeff(pressure->granularPressureCoeff(*alpha, g0, *rho, ed));
        EXPECT_EQ(PsCoeff.dimensions(), Foam::dimDensity);
        // kineticTheoryModel: P_s = PsCoeff*Theta
        const Foam::volScalarField Ps(PsCoeff * *Theta);
        expectEverywhere(Ps, [&](Foam::label i, Foam::label p) { return kt::solidsPressure(state(i, p)); },
                         "P_s" + tag, [&](Foam::label i, Foam::label p) { return valueAt(*Theta, i, p) > 0; });

        // The derivative along g0(alpha) against the analytic one, rho (1 + alpha (1 + e)(4 g0 + 2 g0' alpha))
        const Foam::volScalarField PsPrime(pressure->granularPressureCoeffPrime(*alpha, g0, g0prime, *rho, ed));
        expectEverywhere(
            PsPrime,
            [&](Foam::label i, Foam::label p) {
                const double a = valueAt(*alpha, i, p), g = valueAt(g0, i, p), gp = valueAt(g0prime, i, p);
                return valueAt(*rho, i, p) * (1.0 + a * (1.0 + e) * (4.0 * g + 2.0 * gp * a));
            },
            "dP_s/dalpha" + tag);

        // kineticTheoryModel: rho*nut is the mixture-volume shear viscosity
        const Foam::volScalarField nu(viscosity->nu(*alpha, *Theta, g0, *rho, *da, ed));
        EXPECT_EQ(nu.dimensions(), Foam::dimViscosity);
        const Foam::volScalarField mu(*rho * nu);
        expectEverywhere(mu, [&](Foam::label i, Foam::label p) { return kt::solidsShearViscosity(state(i, p)); },
                         "mu_s" + tag, [&](Foam::label i, Foam::label p) { return valueAt(*Theta, i, p) > 0; });

        const Foam::volScalarField kappa(conductivity->kappa(*alpha, *Theta, g0, *rho, *da, ed));
        EXPECT_EQ(kappa.dimensions(), Foam::dimensionSet(1, -1, -1, 0, 0));
        expectEverywhere(kappa,
                         [&](Foam::label i, Foam::label p) { return kt::granularConductivity(state(i, p)); },
                         "kappa_s" + tag, [&](Foam::label i, Foam::label p) { return valueAt(*Theta, i, p) > 0; });

        // What v1912's kineticTheoryModel computes itself (kineticTheoryModel.C correct()) and no
        // sub-model can replace: bulk viscosity and the dissipation rate equal the closures.
        const double sqrtPi = std::sqrt(Foam::constant::mathematical::pi);
        forAll(*alpha, i) {
            const double a = (*alpha)[i], th = (*Theta)[i];
            if (th <= 0) continue;
            const double lambda = (4.0 / 3.0) * a * a * (*da)[i] * g0[i] * (1.0 + e) * std::sqrt(th) / sqrtPi;
            ASSERT_TRUE(relativelyEqual(rhoS * lambda, kt::solidsBulkViscosity(state(i, -1)), "lambda" + tag));
            const double gammaCoeff = 12.0 * (1.0 - e * e) * a * a * rhoS * g0[i] / (*da)[i] * std::sqrt(th) / sqrtPi;
            if (e < 1.0 && a > 0) {
                ASSERT_TRUE(relativelyEqual(gammaCoeff * th, kt::collisionalDissipationRate(state(i, -1)),
                                            "gamma0" + tag));
            }
        }
    }
}

TEST_F(FoamModelsKineticTheory, OurNamesAreInEveryKineticTheoryTable) {
    using namespace Foam::kineticTheoryModels;
    for (const char* n : {"denseBed::MaAhmadi", "denseBed::CarnahanStarling", "denseBed::LunSavage",
                          "denseBed::SinclairJackson"})
        EXPECT_TRUE(radialModel::dictionaryConstructorTablePtr_->found(n)) << n;
    EXPECT_TRUE(granularPressureModel::dictionaryConstructorTablePtr_->found("denseBed::Nieuwland"));
    EXPECT_TRUE(viscosityModel::dictionaryConstructorTablePtr_->found("denseBed::Nieuwland"));
    EXPECT_TRUE(conductivityModel::dictionaryConstructorTablePtr_->found("denseBed::Nieuwland"));
    EXPECT_TRUE(radialModel::dictionaryConstructorTablePtr_->found("SinclairJackson"));  // stock kept
}

}  // namespace

// OpenFOAM serial needs MPI_Init by us before argList (platform.md §3, MPI init rule).
int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    ::testing::InitGoogleTest(&argc, argv);
    Foam::argList::noBanner();
    Foam::argList::noParallel();
    Foam::argList args(argc, argv);
    Foam::Time time(Foam::Time::controlDictName, args);
    Foam::fvMesh fvm(Foam::IOobject(Foam::fvMesh::defaultRegion, time.timeName(), time, Foam::IOobject::MUST_READ));
    runTime = &time;
    mesh = &fvm;
    const int rc = RUN_ALL_TESTS();
    runTime = nullptr;
    mesh = nullptr;
    return rc;
}
