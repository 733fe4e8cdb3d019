// Monodisperse and mixture radial distribution functions against hand-computed values, the shared
// reference (scipy quad of mfm_reference.py), finite differences and the divergence at eps_max.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "denseBed/closures/kineticTheory/MixtureRadialDistribution.h"
#include "denseBed/closures/kineticTheory/RadialDistributions.h"

using namespace denseBed::closures::kineticTheory;
using denseBed::ClosureError;
using ::testing::HasSubstr;

namespace {

template <class Model>
void expectDerivativesByFiniteDifferences(double eps, double epsMax) {
    const double h = 1e-6;
    const double dg0 = (Model::g0(eps + h, epsMax) - Model::g0(eps - h, epsMax)) / (2 * h);
    const double dAs =
        (Model::reducedExcessFreeEnergy(eps + h, epsMax) - Model::reducedExcessFreeEnergy(eps - h, epsMax)) / (2 * h);
    // central differences, h = 1e-6: truncation ~1e-12 g''', rounding ~1e-10 -> relative 1e-7
    EXPECT_NEAR(Model::dg0(eps, epsMax), dg0, 1e-7 * std::abs(dg0)) << Model::name << " eps " << eps;
    // A_s' = 4 g0 (mfm-closures.md §4.3)
    EXPECT_NEAR(dAs, 4.0 * Model::g0(eps, epsMax), 1e-7 * 4.0 * Model::g0(eps, epsMax)) << Model::name;
}

template <class Model>
void expectDivergesAtMaxPacking(double epsMax) {
    const double half = Model::g0(0.5 * epsMax, epsMax);
    // the bare formula grows without bound ...
    EXPECT_GT(Model::uncappedG0(0.9999 * epsMax, epsMax), 100.0 * half) << Model::name;
    EXPECT_GT(Model::uncappedG0(0.999999 * epsMax, epsMax), Model::uncappedG0(0.9999 * epsMax, epsMax)) << Model::name;
    // ... the capped g0 is frozen at 0.999 eps_max (explicit, models.md §3.3), finite, never NaN
    const double atCap = Model::g0(radialDistributionCapFraction * epsMax, epsMax);
    EXPECT_GT(atCap, 100.0 * half) << Model::name;
    for (double f : {0.9991, 0.9999, 1.0 - 1e-15}) {
        EXPECT_EQ(Model::g0(f * epsMax, epsMax), atCap) << Model::name;
        EXPECT_TRUE(std::isfinite(Model::dg0(f * epsMax, epsMax))) << Model::name;
        EXPECT_TRUE(std::isfinite(Model::reducedExcessFreeEnergy(f * epsMax, epsMax))) << Model::name;
    }
    // monotone below the cap
    double last = Model::g0(0.0, epsMax);
    for (int k = 1; k <= 99; ++k) {
        const double g = Model::g0(0.01 * k * epsMax, epsMax);
        EXPECT_GT(g, last) << Model::name << " at " << 0.01 * k;
        last = g;
    }
}

}  // namespace

// Every g0 is 1 at eps = 0 (ideal gas); A_s(0) = 0.
TEST(ClosuresKineticTheoryRadial, DiluteLimitIsOne) {
    for (const auto& m : radialDistributionTable()) {
        EXPECT_EQ(m.g0(0.0, 0.6), 1.0) << m.name;
        EXPECT_EQ(m.reducedExcessFreeEnergy(0.0, 0.6), 0.0) << m.name;
    }
    EXPECT_EQ(CarnahanStarling::g0(0.0, 0.6), 1.0);
    EXPECT_DOUBLE_EQ(CarnahanStarling::dg0(0.0, 0.6), 2.5);  // (2.5 - 0)/1
}

// Hand values (tolerance 1e-13 relative: the same few flops in double).
TEST(ClosuresKineticTheoryRadial, CarnahanStarlingHandValues) {
    // eps = 0.3: g0 = (1 - 0.15)/0.7^3 = 0.85/0.343; g0' = (2.5 - 0.3)/0.7^4 = 2.2/0.2401;
    // A_s = (4*0.3 - 3*0.09)/0.7^2 = 0.93/0.49
    EXPECT_NEAR(CarnahanStarling::g0(0.3, 0.6), 0.85 / 0.343, 1e-13);
    EXPECT_NEAR(CarnahanStarling::dg0(0.3, 0.6), 2.2 / 0.2401, 1e-13 * 9.2);
    EXPECT_NEAR(CarnahanStarling::reducedExcessFreeEnergy(0.3, 0.6), 0.93 / 0.49, 1e-13);
}

TEST(ClosuresKineticTheoryRadial, MaAhmadiHandValues) {
    // eps = 0.3, eps_max = 0.6: N = 1 + 0.75 + 4.5904*0.09 + 4.515439*0.027 = 2.285052853,
    // 1 - (0.3/0.6)^3 = 0.875, 0.875^0.67802 = exp(0.67802 ln 0.875) = 0.91344057723846,
    // g0 = 2.285052853/0.91344057723846 = 2.50158894835638.
    // g0' = N'/D^b + N b D^-(b+1) 3 eps^2/eps_max^3, N' = 2.5 + 2*4.5904*0.3 + 3*4.515439*0.09 = 6.47340853
    //     = 6.47340853/0.91344057723846 + 2.285052853*0.67802*0.875^-1.67802*0.27/0.216 = 9.50988048908
    EXPECT_NEAR(MaAhmadi::g0(0.3, 0.6), 2.50158894835638, 1e-13 * 2.5);
    EXPECT_NEAR(MaAhmadi::dg0(0.3, 0.6), 9.50988048908197, 1e-12 * 9.5);
    // models.md §3.3 with the original constant: g0(0.4; 0.64356) and the thesis value g0(0.4; 0.60)
    // = 3.836858957101038 (mfm_reference_output.txt N = 1 case).
    EXPECT_NEAR(MaAhmadi::g0(0.4, 0.6), 3.836858957101038, 1e-13 * 3.8);
    EXPECT_NEAR(MaAhmadi::g0(0.4, 0.64356), 3.64214338, 1e-8 * 3.6);  // mfm_reference_output.txt, 9 digits
}

// A_s by the graded 12-point Gauss-Legendre rule against scipy.integrate.quad (epsrel 1e-12) of the
// shared reference, mfm_extra_output.txt: A_s(0.40; 0.60) = 3.142215130684193,
// A_s(0.59; 0.60) = 10.228267668244538. mfm-closures.md §4.3 quotes GL12 errors 1e-15 and 5e-13.
TEST(ClosuresKineticTheoryRadial, MaAhmadiFreeEnergyMatchesAdaptiveQuadrature) {
    EXPECT_NEAR(MaAhmadi::reducedExcessFreeEnergy(0.40, 0.60), 3.142215130684193, 1e-13 * 3.14);
    EXPECT_NEAR(MaAhmadi::reducedExcessFreeEnergy(0.59, 0.60), 10.228267668244538, 1e-12 * 10.2);
}

TEST(ClosuresKineticTheoryRadial, LunSavageHandValues) {
    // eps = 0.3, eps_max = 0.6: y = 0.5, g0 = 0.5^-1.5 = 2 sqrt 2, g0' = 2.5 * 0.5^-2.5 = 10 sqrt 2,
    // A_s = 4*0.6/(1 - 1.5) * (1 - 0.5^-0.5) = -4.8 (1 - sqrt 2) = 4.8 (sqrt 2 - 1)
    EXPECT_NEAR(LunSavage::g0(0.3, 0.6), 2.0 * std::sqrt(2.0), 1e-13 * 2.8);
    EXPECT_NEAR(LunSavage::dg0(0.3, 0.6), 10.0 * std::sqrt(2.0), 1e-13 * 14.1);
    EXPECT_NEAR(LunSavage::reducedExcessFreeEnergy(0.3, 0.6), 4.8 * (std::sqrt(2.0) - 1.0), 1e-13 * 2.0);
    // eps_max = 0.4 makes the exponent 1 - 2.5 eps_max vanish: A_s = -4 eps_max ln(1 - eps/eps_max)
    EXPECT_NEAR(LunSavage::reducedExcessFreeEnergy(0.2, 0.4), -1.6 * std::log(0.5), 1e-13);
}

TEST(ClosuresKineticTheoryRadial, SinclairJacksonHandValues) {
    // eps = 0.075, eps_max = 0.6: (eps/eps_max)^(1/3) = 0.125^(1/3) = 0.5, g0 = 1/(1 - 0.5) = 2,
    // g0' = U/(3 eps (1 - U)^2) = 0.5/(0.225*0.25) = 8.888..., A_s = 12*0.6 (ln 2 - 0.5 - 0.125)
    EXPECT_NEAR(SinclairJackson::g0(0.075, 0.6), 2.0, 1e-14);
    EXPECT_NEAR(SinclairJackson::dg0(0.075, 0.6), 0.5 / 0.05625, 1e-13 * 8.9);
    EXPECT_NEAR(SinclairJackson::reducedExcessFreeEnergy(0.075, 0.6), 7.2 * (std::log(2.0) - 0.625), 1e-13);
    // small-U series branch (U < 0.1) against the same closed form at U = 0.05 (eps = 0.6 * 1.25e-4)
    const double U = 0.05, closed = 7.2 * (-std::log1p(-U) - U - 0.5 * U * U);
    EXPECT_NEAR(SinclairJackson::reducedExcessFreeEnergy(0.6 * U * U * U, 0.6), closed, 1e-9 * closed);
    // g0' is infinite at eps = 0: an error, never inf
    EXPECT_THROW(SinclairJackson::dg0(0.0, 0.6), ClosureError);
}

TEST(ClosuresKineticTheoryRadial, DerivativesMatchFiniteDifferences) {
    for (double eps : {0.05, 0.3, 0.55}) {
        expectDerivativesByFiniteDifferences<CarnahanStarling>(eps, 0.6);
        expectDerivativesByFiniteDifferences<MaAhmadi>(eps, 0.6);
        expectDerivativesByFiniteDifferences<MaAhmadi>(eps, 0.64356);
        expectDerivativesByFiniteDifferences<LunSavage>(eps, 0.6);
        expectDerivativesByFiniteDifferences<SinclairJackson>(eps, 0.6);
    }
}

TEST(ClosuresKineticTheoryRadial, DivergingModelsGrowWithoutBoundAndAreCapped) {
    expectDivergesAtMaxPacking<MaAhmadi>(0.60);
    expectDivergesAtMaxPacking<MaAhmadi>(0.64356);
    expectDivergesAtMaxPacking<LunSavage>(0.60);
    expectDivergesAtMaxPacking<SinclairJackson>(0.60);
    // Carnahan-Starling does not diverge at eps_max (models.md §4.3) and is not capped
    EXPECT_LT(CarnahanStarling::g0(0.9999 * 0.6, 0.6), 100.0 * CarnahanStarling::g0(0.3, 0.6));
    EXPECT_GT(CarnahanStarling::g0(0.9999 * 0.6, 0.6), CarnahanStarling::g0(0.999 * 0.6, 0.6));
}

TEST(ClosuresKineticTheoryRadial, LookupByNameAndDefault) {
    EXPECT_STREQ(findRadialDistribution("MaAhmadi").name, "MaAhmadi");
    EXPECT_STREQ(defaultRadialDistributionModel().name, "MaAhmadi");
    EXPECT_EQ(findRadialDistribution("LunSavage").g0(0.3, 0.6), LunSavage::g0(0.3, 0.6));
    EXPECT_EQ(radialDistributionNames(), "MaAhmadi, CarnahanStarling, LunSavage, SinclairJackson");
    try {
        findRadialDistribution("maAhmadi");
        FAIL() << "no throw";
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("unknown radial distribution 'maAhmadi'"));
        EXPECT_THAT(e.what(), HasSubstr("valid: MaAhmadi, CarnahanStarling, LunSavage, SinclairJackson"));
    }
}

TEST(ClosuresKineticTheoryRadial, RejectsSolidsFractionOutsideRange) {
    for (const auto& m : radialDistributionTable()) {
        try {
            m.g0(-0.1, 0.6);
            FAIL() << m.name;
        } catch (const ClosureError& e) {
            EXPECT_THAT(e.what(), HasSubstr("solidsFraction = -0.1 is outside [0, maxPacking = 0.6)")) << m.name;
        }
        EXPECT_THROW(m.g0(0.6, 0.6), ClosureError) << m.name;
        EXPECT_THROW(m.dg0(0.61, 0.6), ClosureError) << m.name;
        EXPECT_THROW(m.reducedExcessFreeEnergy(std::nan(""), 0.6), ClosureError) << m.name;
        try {
            m.g0(0.3, 1.2);
            FAIL() << m.name;
        } catch (const ClosureError& e) {
            EXPECT_THAT(e.what(), HasSubstr("maxPacking = 1.2 is outside (0, 1)")) << m.name;
        }
    }
}

// Santos-Yuste-Lopez de Haro mapping: identical species give g0; a hand value for 1.5/2.5 mm at
// 0.2/0.2: <sigma> = 0.4/(0.2/1.5 + 0.2/2.5) mm = 1.875 mm, z_12 = 1.5*2.5/(2*1.875) = 1,
// z_11 = 1.5*1.5/(1.5*1.875) = 0.8, z_22 = 2.5/1.875 = 4/3 (and golden g_ij, mfm_golden.csv binary).
TEST(ClosuresKineticTheoryRadial, SantosMixtureContactValue) {
    const double eps[2] = {0.2, 0.2}, d[2] = {1.5e-3, 2.5e-3};
    const double sauter = sauterMeanDiameter(eps, d, 2);
    EXPECT_NEAR(sauter, 1.875e-3, 1e-15);
    const double g0 = MaAhmadi::g0(0.4, 0.6), dil = 1.0 / 0.6;
    EXPECT_NEAR(mixtureContactValue(d[0], d[1], sauter, 0.4, g0), g0, 1e-14 * g0);
    EXPECT_NEAR(mixtureContactValue(d[0], d[0], sauter, 0.4, g0), dil + 0.8 * (g0 - dil), 1e-14 * g0);
    EXPECT_NEAR(mixtureContactValue(d[1], d[1], sauter, 0.4, g0), dil + 4.0 / 3.0 * (g0 - dil), 1e-14 * g0);
    EXPECT_NEAR(mixtureContactValue(d[0], d[0], sauter, 0.4, g0), 3.4028204990141635, 1e-12 * 3.4);
    EXPECT_NEAR(mixtureContactValue(d[1], d[1], sauter, 0.4, g0), 4.560256387245828, 1e-12 * 4.6);
    EXPECT_DOUBLE_EQ(mixtureContactValue(2e-3, 2e-3, 2e-3, 0.3, 2.5), 2.5);
    try {
        mixtureContactValue(-1e-3, 1e-3, 1e-3, 0.3, 2.0);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("diameterI = -0.001 is outside (0, inf)"));
    }
}
