// Fixed and composition-dependent maximum packing (models.md §4.6) against hand values and the two
// numbers quoted there for 1.5/2.5 mm at c_L = 0.5 (0.688 linear, 0.676 with (u - 1)^1.7).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "denseBed/closures/kineticTheory/MaxPacking.h"

using namespace denseBed::closures::kineticTheory;
using denseBed::ClosureError;
using ::testing::HasSubstr;

namespace {
constexpr double u = 2.5 / 1.5;  // thesis size ratio 5/3
}

TEST(ClosuresKineticTheoryPacking, FixedValue) {
    EXPECT_EQ(fixedMaxPacking(0.6), 0.6);
    EXPECT_EQ(maAhmadiMaxPacking, 0.64356);
    try {
        fixedMaxPacking(1.2);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("maxPacking = 1.2 is outside (0, 1)"));
    }
}

// Eq. 2.47 at X_L = 0.5, u = 5/3: 0.64 + 4*0.2*0.36*0.25*(2/3) = 0.64 + 0.048 = 0.688 (hand).
TEST(ClosuresKineticTheoryPacking, MangelsdorfWashington) {
    EXPECT_NEAR(mangelsdorfWashingtonMaxPacking(0.5, u), 0.688, 1e-15);
    EXPECT_NEAR(mangelsdorfWashingtonMaxPacking(0.0, u), 0.64, 1e-15);
    EXPECT_NEAR(mangelsdorfWashingtonMaxPacking(0.5, 1.0), 0.64, 1e-15);
    EXPECT_THROW(mangelsdorfWashingtonMaxPacking(0.5, 0.8), ClosureError);
    // number fraction from volume fraction: c_L = 0.5, u = 2 -> X_L = (0.5/8)/(0.5/8 + 0.5) = 1/9
    EXPECT_NEAR(largeNumberFraction(0.5, 2.0), 1.0 / 9.0, 1e-15);
}

// Eq. 2.48 at c_L = 0.5 (skew term vanishes): "none" 0.688; "amplitude"
// 1 - 0.36 (1 - 0.2 (2/3)^1.7) = 1 - 0.36 (1 - 0.2*0.50193197131) = 0.67613910193 (models.md: 0.676).
TEST(ClosuresKineticTheoryPacking, Brouwers2006Variants) {
    Brouwers2006Options none;
    none.exponentPlacement = brouwersExponentPlacementByName("none");
    EXPECT_NEAR(brouwers2006MaxPacking(0.5, u, none), 0.688, 1e-15);
    EXPECT_NEAR(brouwers2006MaxPacking(0.5, u), 0.6761391019346, 1e-12);
    EXPECT_NEAR(brouwers2006MaxPacking(0.5, u), 0.676, 5e-4);
    Brouwers2006Options skew;
    skew.exponentPlacement = brouwersExponentPlacementByName("skew");
    EXPECT_NEAR(brouwers2006MaxPacking(0.5, u, skew), 0.688, 1e-15);
    // hand, c_L = 0.25, "skew", negative: 1 - 0.36 [1 - 0.8*0.25*0.75*(2/3)(1 - 0.08 (2/3)^1.7 * 0.5)]
    const double hand = 1.0 - 0.36 * (1.0 - 0.1 * (1.0 - 0.04 * std::pow(2.0 / 3.0, 1.7)));
    EXPECT_NEAR(brouwers2006MaxPacking(0.25, u, skew), hand, 1e-15);
    // the default negative skew puts the peak at c_L > 0.5 ("skewed towards the large particle")
    EXPECT_LT(brouwers2006MaxPacking(0.3, u), brouwers2006MaxPacking(0.7, u));
    Brouwers2006Options positive;
    positive.skewSign = brouwersSkewSignByName("positive");
    EXPECT_GT(brouwers2006MaxPacking(0.3, u, positive), brouwers2006MaxPacking(0.7, u, positive));
    // monosized ends
    EXPECT_NEAR(brouwers2006MaxPacking(0.0, u), 0.64, 1e-15);
    EXPECT_NEAR(brouwers2006MaxPacking(1.0, u), 0.64, 1e-15);
}

// eps_max,cell = phi_B(c_L) + [eps_max(0.5) - phi_B(0.5)] (models.md §4.6 recipe).
TEST(ClosuresKineticTheoryPacking, ShiftedBrouwersCurve) {
    EXPECT_NEAR(shiftedBrouwersMaxPacking(0.5, u, 0.60), 0.60, 1e-15);
    for (double c : {0.0, 0.2, 0.8, 1.0})
        EXPECT_NEAR(shiftedBrouwersMaxPacking(c, u, 0.62) - 0.62,
                    brouwers2006MaxPacking(c, u) - brouwers2006MaxPacking(0.5, u), 1e-15);
    // monodisperse end of the 0.60 label: 0.64 + 0.60 - 0.67613910193 = 0.56386089807
    EXPECT_NEAR(shiftedBrouwersMaxPacking(0.0, u, 0.60), 0.64 + 0.60 - 0.6761391019346, 1e-12);
    EXPECT_NEAR(largeVolumeFraction(0.1, 0.3), 0.75, 1e-15);
    EXPECT_EQ(largeVolumeFraction(0.0, 0.0), 0.5);
}

// Anchored at a monodisperse composition: both pure ends give the anchor value (phi_B(0) = phi_B(1) = 0.64);
// anchored at 0.5 it is the thesis recipe.
TEST(ClosuresKineticTheoryPacking, AnchoredBrouwersCurve) {
    EXPECT_NEAR(anchoredBrouwersMaxPacking(0.0, u, 0.60, 0.0), 0.60, 1e-15);
    EXPECT_NEAR(anchoredBrouwersMaxPacking(1.0, u, 0.60, 0.0), 0.60, 1e-15);
    // mixed: 0.60 + (0.6761391019346 - 0.64) above the monodisperse value at 50/50
    EXPECT_NEAR(anchoredBrouwersMaxPacking(0.5, u, 0.60, 0.0), 0.60 + 0.6761391019346 - 0.64, 1e-12);
    for (double c : {0.0, 0.3, 0.5, 0.9})
        EXPECT_NEAR(anchoredBrouwersMaxPacking(c, u, 0.62, 0.5), shiftedBrouwersMaxPacking(c, u, 0.62), 1e-15);
    EXPECT_THROW(anchoredBrouwersMaxPacking(0.5, u, 0.60, 1.5), ClosureError);
    EXPECT_THROW(anchoredBrouwersMaxPacking(0.5, u, 1.2, 0.0), ClosureError);
}

TEST(ClosuresKineticTheoryPacking, RejectsBadInput) {
    try {
        brouwers2006MaxPacking(0.5, 3.0);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("sizeRatio = 3 is outside [1, 2.5]"));
    }
    try {
        brouwersExponentPlacementByName("Amplitude");
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("valid: amplitude, skew, none"));
    }
    try {
        brouwersSkewSignByName("minus");
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("valid: negative, positive"));
    }
    EXPECT_THROW(brouwers2006MaxPacking(1.5, u), ClosureError);
    EXPECT_THROW(shiftedBrouwersMaxPacking(0.5, u, 1.0), ClosureError);
}
