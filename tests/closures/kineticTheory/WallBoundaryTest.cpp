// Johnson & Jackson (1987) partial-slip wall: a value worked by hand, the limits (free slip at
// specularity 0 or with no solids, no slip as the viscosity vanishes), scalings, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "denseBed/closures/kineticTheory/WallBoundary.h"

using namespace denseBed::closures::kineticTheory;
using denseBed::ClosureError;

namespace {

GranularState state(double eps, double theta, double g0) { return GranularState{eps, 2e-3, 2526.0, theta, 0.97, g0}; }

TEST(JohnsonJacksonWall, HandValue) {
    // pi sqrt(3) = 5.441398..., x 0.5 x 2526 x 0.5 x 5 x sqrt(0.01) / (6 x 0.6) = 477.256 kg/m^2/s.
    const double c = johnsonJacksonSlipCoefficient(state(0.5, 0.01, 5.0), 0.5, 0.6);
    EXPECT_NEAR(c, 5.441398092702653 * 0.5 * 2526.0 * 0.5 * 5.0 * 0.1 / 3.6, 1e-9);
    EXPECT_NEAR(c, 477.256, 1e-3);
}

TEST(JohnsonJacksonWall, LimitsAndScalings) {
    EXPECT_EQ(johnsonJacksonSlipCoefficient(state(0.5, 0.01, 5.0), 0.0, 0.6), 0.0);  // specular: free slip
    EXPECT_EQ(johnsonJacksonSlipCoefficient(state(0.0, 0.01, 1.0), 1.0, 0.6), 0.0);  // no solids
    EXPECT_EQ(johnsonJacksonSlipCoefficient(state(0.5, 0.0, 5.0), 1.0, 0.6), 0.0);   // no fluctuations
    const double c1 = johnsonJacksonSlipCoefficient(state(0.3, 0.01, 2.0), 0.2, 0.6);
    EXPECT_NEAR(johnsonJacksonSlipCoefficient(state(0.3, 0.04, 2.0), 0.2, 0.6) / c1, 2.0, 1e-14);  // sqrt(theta)
    EXPECT_NEAR(johnsonJacksonSlipCoefficient(state(0.3, 0.01, 2.0), 0.4, 0.6) / c1, 2.0, 1e-14);  // phi'
    // The wall fraction: 0 with no friction coefficient, -> 1 as mu_s/delta -> 0, c/(c + mu/delta).
    EXPECT_EQ(partialSlipFraction(0.0, 1e-3, 1e-3), 0.0);
    EXPECT_EQ(partialSlipFraction(0.0, 0.0, 1e-3), 0.0);
    EXPECT_NEAR(partialSlipFraction(10.0, 1e-12, 1e-3), 1.0, 1e-9);
    EXPECT_NEAR(partialSlipFraction(10.0, 0.01, 1e-3), 0.5, 1e-15);
}

TEST(JohnsonJacksonWall, BadInput) {
    EXPECT_THROW(johnsonJacksonSlipCoefficient(state(0.5, 0.01, 5.0), 1.5, 0.6), ClosureError);
    EXPECT_THROW(johnsonJacksonSlipCoefficient(state(0.5, 0.01, 5.0), -0.1, 0.6), ClosureError);
    EXPECT_THROW(johnsonJacksonSlipCoefficient(state(0.5, -1.0, 5.0), 0.5, 0.6), ClosureError);
    EXPECT_THROW(johnsonJacksonSlipCoefficient(state(0.5, 0.01, 5.0), 0.5, 0.0), ClosureError);
    EXPECT_THROW(partialSlipFraction(1.0, 1.0, 0.0), ClosureError);
}

// Granular energy at the wall: G = c u^2 with the slip coefficient above (u = 0.3 m/s):
// 477.256 x 0.09 = 42.953 W/m^2; D = sqrt(3) pi (1 - 0.81) 2526 x 0.5 x 5 x 0.01^1.5 / 2.4 = 2.7204 W/m^2.
TEST(JohnsonJacksonWall, EnergyFluxHandValues) {
    const GranularState s = state(0.5, 0.01, 5.0);
    EXPECT_NEAR(johnsonJacksonWallEnergyProduction(s, 0.5, 0.6, 0.3), 42.953036194, 1e-7);
    EXPECT_NEAR(johnsonJacksonWallDissipation(s, 0.9, 0.6), 2.720358959, 1e-7);
    EXPECT_EQ(johnsonJacksonWallDissipation(s, 1.0, 0.6), 0.0);            // elastic walls
    EXPECT_EQ(johnsonJacksonWallEnergyProduction(s, 0.0, 0.6, 0.3), 0.0);  // specular walls
    EXPECT_NEAR(johnsonJacksonWallDissipation(state(0.5, 0.04, 5.0), 0.9, 0.6) /
                    johnsonJacksonWallDissipation(s, 0.9, 0.6), 8.0, 1e-12);  // theta^3/2
    EXPECT_THROW(johnsonJacksonWallDissipation(s, 1.1, 0.6), ClosureError);
    EXPECT_THROW(johnsonJacksonWallEnergyProduction(s, 0.5, 0.6, -1.0), ClosureError);
}

}  // namespace
