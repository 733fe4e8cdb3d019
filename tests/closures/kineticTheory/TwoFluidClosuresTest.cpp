// TFM (Nieuwland/Kuipers) KTGF closures against the independent Python reference tfm() of
// shared/reference/mfm/mfm_reference.py (numbers copied into mfm_golden.csv, case "tfm"), the
// first-Sonine values printed in mfm_reference_output.txt, and analytic limits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "denseBed/closures/kineticTheory/TwoFluidClosures.h"

using namespace denseBed::closures::kineticTheory;
using denseBed::ClosureError;
using denseBed::closures::pi;
using ::testing::HasSubstr;

namespace {

// Scalars of case "tfm" in mfm_golden.csv (written by tests/closures/data/make_mfm_golden.py).
std::map<std::string, double> tfmGolden() {
    std::ifstream in(std::string(DENSEBED_TEST_DATA) + "/mfm_golden.csv");
    EXPECT_TRUE(in.good());
    std::map<std::string, double> out;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string kase, quantity, i, j, value;
        std::getline(ss, kase, ',');
        std::getline(ss, quantity, ',');
        std::getline(ss, i, ',');
        std::getline(ss, j, ',');
        std::getline(ss, value, ',');
        if (kase == "tfm") out[quantity] = std::stod(value);
    }
    return out;
}

// The reference state: 1.5 mm glass, eps = 0.4, theta' = 0.01 m^2/s^2, e = 0.97, Ma-Ahmadi eps_max 0.60.
GranularState referenceState() { return granularState(0.4, 1.5e-3, 2526.0, 0.01, 0.97, 0.60); }

}  // namespace

// Same formulas evaluated independently in numpy: relative tolerance 1e-12.
TEST(ClosuresKineticTheoryTfm, MatchesPythonReferenceTfm) {
    const auto ref = tfmGolden();
    ASSERT_EQ(ref.size(), 8u);
    const auto s = referenceState();
    EXPECT_NEAR(s.radialDistribution, ref.at("g0"), 1e-12 * ref.at("g0"));
    EXPECT_NEAR(solidsPressure(s), ref.at("P"), 1e-12 * ref.at("P"));
    EXPECT_NEAR(solidsBulkViscosity(s), ref.at("lam"), 1e-12 * ref.at("lam"));
    EXPECT_NEAR(solidsShearViscosity(s), ref.at("mu"), 1e-12 * ref.at("mu"));           // c_mu = 1.016
    EXPECT_NEAR(granularConductivity(s), ref.at("kap"), 1e-12 * ref.at("kap"));         // c_kappa = 1.02513
    EXPECT_NEAR(collisionalDissipationRate(s), ref.at("gam0"), 1e-12 * ref.at("gam0"));
    EXPECT_NEAR(collisionalDissipationDivergenceCoefficient(s), ref.at("gam1"), 1e-12 * ref.at("gam1"));
    EXPECT_NEAR(collisionalDissipation(s, -2.0), ref.at("gam0") + 2.0 * ref.at("gam1"), 1e-12 * ref.at("gam0"));
}

// First Sonine (c = 1): mfm_reference_output.txt prints 3.14998251e-01 Pa s and 1.26047251 kg/(m s)
// (9 significant digits, tolerance 5e-9 relative).
TEST(ClosuresKineticTheoryTfm, FirstSonineValues) {
    const auto s = referenceState();
    EXPECT_NEAR(solidsShearViscosity(s, 1.0), 3.14998251e-01, 5e-9 * 0.315);
    EXPECT_NEAR(granularConductivity(s, 1.0), 1.26047251, 5e-9 * 1.26);
    // the Sonine factor multiplies the kinetic part only
    const double kin = solidsShearViscosity(s, 2.0) - solidsShearViscosity(s, 1.0);
    EXPECT_NEAR(solidsShearViscosity(s, 1.016) - solidsShearViscosity(s, 1.0), 0.016 * kin, 1e-12);
}

// Hand value of the elastic dilute-ish state eps = 0.1, d = 1 mm, rho = 1000, theta = pi m^2/s^2 (so
// sqrt(theta/pi) = 1), e = 1, g0 = 2 given: P = (1 + 2*2*0.1*2)*0.1*1000*pi = 1.8*100 pi;
// lambda = (4/3)*0.01*1000*1e-3*2*2 = 0.16/3; gamma = 0 (elastic).
TEST(ClosuresKineticTheoryTfm, HandValuesAndElasticLimit) {
    const GranularState s{0.1, 1e-3, 1000.0, pi, 1.0, 2.0};
    EXPECT_NEAR(solidsPressure(s), 180.0 * pi, 1e-12 * 565.0);
    EXPECT_NEAR(solidsBulkViscosity(s), 0.16 / 3.0, 1e-15);
    // mu = (5/96) pi * 1000 * 1e-3 * (1 + 0.8*2*0.1*2)^2/(1*2) + 0.8*0.01*1000*1e-3*2*2  (c_mu = 1)
    EXPECT_NEAR(solidsShearViscosity(s, 1.0), (5.0 / 96.0) * pi * 1.32 * 1.32 / 2.0 + 0.032, 1e-15);
    // kappa = (75/384) pi * 1000 * 1e-3 * (1 + 1.2*2*0.1*2)^2/2 + 2*0.01*1000*1e-3*2*2   (c_kappa = 1)
    EXPECT_NEAR(granularConductivity(s, 1.0), (75.0 / 384.0) * pi * 1.48 * 1.48 / 2.0 + 0.08, 1e-15);
    EXPECT_EQ(collisionalDissipationRate(s), 0.0);
    EXPECT_EQ(collisionalDissipation(s, 3.0), 0.0);
    // theta = 0: no pressure, no transport
    const GranularState cold{0.4, 1e-3, 2500.0, 0.0, 0.9, 3.0};
    EXPECT_EQ(solidsPressure(cold), 0.0);
    EXPECT_EQ(solidsShearViscosity(cold), 0.0);
}

TEST(ClosuresKineticTheoryTfm, RejectsBadInput) {
    auto s = referenceState();
    s.diameter = -1e-3;
    try {
        solidsShearViscosity(s);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("kineticTheory::solidsShearViscosity: diameter = -0.001 is outside (0, inf)"));
    }
    s = referenceState();
    s.restitution = 1.1;
    EXPECT_THROW(solidsPressure(s), ClosureError);
    s = referenceState();
    s.granularTemperature = -1.0;
    EXPECT_THROW(granularConductivity(s), ClosureError);
    try {
        granularState(0.62, 1.5e-3, 2526.0, 0.01, 0.97, 0.60);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("solidsFraction = 0.62 is outside [0, maxPacking = 0.6)"));
    }
    EXPECT_THROW(solidsShearViscosity(referenceState(), 0.0), ClosureError);
    EXPECT_THROW(collisionalDissipation(referenceState(), std::nan("")), ClosureError);
}
