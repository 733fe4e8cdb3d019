// Frictional stress closures (FrictionalStress.h) against hand-worked values and limits.
#include <gtest/gtest.h>

#include <cmath>

#include "denseBed/closures/kineticTheory/FrictionalStress.h"

using namespace denseBed::closures::kineticTheory;
using denseBed::ClosureError;

namespace {
// The fluidisedBed tutorial's coefficients: Fr 0.05 Pa, eta 2, p 5, eps_min 0.5, delta 0.05.
const JohnsonJacksonFrictionCoefficients tutorial{0.05, 2.0, 5.0, 0.5, 0.05};
}  // namespace

// eps 0.55, eps_max 0.62: 0.05 * 0.05^2 / 0.07^5 = 74.3738 Pa; dP = 0.05 (2 * 0.05 / 0.07^5 +
// 5 * 0.05^2 / 0.07^6) Pa.
TEST(ClosuresFrictionalStress, JohnsonJacksonPressureByHand) {
    double dP = 0;
    const double P = johnsonJacksonFrictionalPressure(0.55, 0.62, tutorial, &dP);
    EXPECT_NEAR(P, 0.05 * 0.0025 / std::pow(0.07, 5), 1e-12 * P);
    EXPECT_NEAR(P, 74.37377283274823, 1e-9);
    const double expected = 0.05 * (2 * 0.05 / std::pow(0.07, 5) + 5 * 0.0025 / std::pow(0.07, 6));
    EXPECT_NEAR(dP, expected, 1e-12 * expected);
    // The derivative is the slope of P (central difference, h = 1e-6).
    const double h = 1e-6;
    const double slope = (johnsonJacksonFrictionalPressure(0.55 + h, 0.62, tutorial) -
                          johnsonJacksonFrictionalPressure(0.55 - h, 0.62, tutorial)) / (2 * h);
    EXPECT_NEAR(dP, slope, 1e-6 * dP);
}

// Below the onset nothing; within delta of eps_max the denominator stops at delta^p (finite P_f).
TEST(ClosuresFrictionalStress, JohnsonJacksonPressureLimits) {
    double dP = 1;
    EXPECT_EQ(johnsonJacksonFrictionalPressure(0.49, 0.62, tutorial, &dP), 0.0);
    EXPECT_EQ(dP, 0.0);
    const double atMax = johnsonJacksonFrictionalPressure(0.62, 0.62, tutorial, &dP);
    EXPECT_NEAR(atMax, 0.05 * std::pow(0.12, 2) / std::pow(0.05, 5), 1e-9 * atMax);
    EXPECT_NEAR(dP, 0.05 * 2 * 0.12 / std::pow(0.05, 5), 1e-9 * dP);  // only the numerator's slope
}

// mu_f = P sin(phi) / (2 sqrt(I2D)): P 1000 Pa, phi 30 deg, I2D 4 1/s^2 -> 1000 * 0.5 / 4 = 125 Pa s.
TEST(ClosuresFrictionalStress, SchaefferViscosityByHand) {
    const double phi = 30.0 * std::acos(-1.0) / 180.0;
    EXPECT_NEAR(schaefferFrictionalViscosity(1000.0, phi, 4.0, 1e3), 125.0, 1e-10);
    EXPECT_EQ(schaefferFrictionalViscosity(1000.0, phi, 0.0, 1e3), 1e3);   // rigid: the cap
    EXPECT_EQ(schaefferFrictionalViscosity(1000.0, phi, 1e-8, 1e3), 1e3);  // cap below 2.5e6
    EXPECT_EQ(schaefferFrictionalViscosity(0.0, phi, 4.0, 1e3), 0.0);      // no contacts, no friction
    EXPECT_EQ(schaefferFrictionalViscosity(1000.0, 0.0, 4.0, 1e3), 0.0);   // frictionless
}

TEST(ClosuresFrictionalStress, SchaefferRejectsBadArguments) {
    EXPECT_THROW(schaefferFrictionalViscosity(-1.0, 0.5, 4.0, 1e3), ClosureError);
    EXPECT_THROW(schaefferFrictionalViscosity(1.0, 2.0, 4.0, 1e3), ClosureError);
    EXPECT_THROW(schaefferFrictionalViscosity(1.0, 0.5, -4.0, 1e3), ClosureError);
    EXPECT_THROW(schaefferFrictionalViscosity(1.0, 0.5, 4.0, 0.0), ClosureError);
}
