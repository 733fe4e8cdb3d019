// Minimum fluidization against the thesis: Table 2.5 (0.84 m/s), L3553 (1.25 m/s), Table 6.2 predicted
// column (Cheung, Obata), and the independent recomputation of cases.md §8.1.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/fluidization/MinimumFluidization.h"

using namespace denseBed::closures::fluidization;
using ::testing::HasSubstr;

namespace {
double umf(double d, double rho = 2526.0) { return ergunMinimumFluidizationVelocity({d, rho}); }
}  // namespace

TEST(ClosuresFluidization, ErgunThesisValues) {
    EXPECT_NEAR(umf(1.5e-3), 0.84, 0.005);   // Table 2.5, printed to 0.01 m/s
    EXPECT_NEAR(umf(2.5e-3), 1.25, 0.025);   // L3553 "1.25 m/s"; Ergun gives 1.228 (cases.md §8.1: within 0.02)
}

// cases.md §8.1, printed to 1e-3 m/s.
TEST(ClosuresFluidization, ErgunRecomputedSeries) {
    const double d[] = {1.0e-3, 1.5e-3, 2.0e-3, 2.5e-3, 3.0e-3, 3.5e-3};
    const double expected[] = {0.565, 0.838, 1.051, 1.228, 1.382, 1.519};
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(umf(d[i]), expected[i], 0.0005) << d[i];
}

// Ch4 background velocities 0.58/1.07/1.40 m/s for 1/2/3 mm (models.md §2.10: within 0.02).
TEST(ClosuresFluidization, Chapter4Backgrounds) {
    EXPECT_NEAR(umf(1e-3), 0.58, 0.02);
    EXPECT_NEAR(umf(2e-3), 1.07, 0.02);
    EXPECT_NEAR(umf(3e-3), 1.40, 0.02);
}

// Table 6.2 "predicted": Ergun + Cheung with the Table 6.1 densities, printed to 0.01 m/s.
TEST(ClosuresFluidization, CheungTable62CasesOneToFive) {
    const double s15 = umf(1.5e-3, 2525), b25 = umf(2.5e-3, 2530), r25 = umf(2.5e-3, 2575), g35 = umf(3.5e-3, 2510);
    EXPECT_NEAR(cheungMixtureUmf(s15, b25, 0.50), 0.92, 0.005);
    EXPECT_NEAR(cheungMixtureUmf(s15, b25, 0.75), 1.04, 0.005);
    EXPECT_NEAR(cheungMixtureUmf(s15, b25, 0.25), 0.86, 0.005);
    EXPECT_NEAR(cheungMixtureUmf(r25, g35, 0.50), 1.30, 0.005);
    EXPECT_NEAR(cheungMixtureUmf(r25, g35, 0.75), 1.39, 0.005);
    // Limits of the rule: pure species.
    EXPECT_DOUBLE_EQ(cheungMixtureUmf(s15, b25, 0.0), s15);
    EXPECT_NEAR(cheungMixtureUmf(s15, b25, 1.0), b25, 1e-15);
}

// Table 6.2 Case VI, "Ergun + Obata": 1.17 m/s (reproduced by the geometric mean, models.md §2.10).
TEST(ClosuresFluidization, TernaryCaseSix) {
    const double u[] = {umf(1.5e-3, 2620), umf(2.5e-3, 2530), umf(3.5e-3, 2510)};
    const double x[] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    EXPECT_NEAR(geometricMeanMixtureUmf(u, x, 3), 1.17, 0.005);
}

TEST(ClosuresFluidization, BadInput) {
    using denseBed::ClosureError;
    try {
        umf(-1e-3);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("diameter = -0.001 is outside (0, inf)"));
    }
    try {
        umf(1e-3, 1.0);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("particleDensity = 1 is outside (gasDensity, inf)"));
    }
    try {
        cheungMixtureUmf(0.8, 1.2, 1.5);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("massFractionLarge = 1.5 is outside [0, 1]"));
    }
    const double u[] = {1.0, 2.0}, x[] = {0.3, 0.3};
    EXPECT_THROW(geometricMeanMixtureUmf(u, x, 2), ClosureError);
}
