// The named TFM kinetic-theory families (KineticTheoryModels.h): each closure against numbers from the
// expanded polynomial forms of the papers (the algebra of OpenFOAM v1912's kineticTheoryModels, evaluated
// by hand in Python, not by this code), analytic identities, theta homogeneity, and the name tables.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "denseBed/closures/kineticTheory/TwoFluidClosures.h"

using namespace denseBed::closures::kineticTheory;
using denseBed::ClosureError;
using ::testing::HasSubstr;

namespace {
// eps 0.4, 1.5 mm, 2526 kg/m3, theta 0.01 m2/s2, e 0.97, g0 = 2 given (no RDF in the way).
GranularState state(double theta = 0.01, double e = 0.97) { return {0.4, 1.5e-3, 2526.0, theta, e, 2.0}; }
}  // namespace

// mu = rho d sqrt(theta) [(4/5) eps^2 g0 (1+e)/sqrt(pi) + (1/15) sqrt(pi) g0 (1+e) eps^2 + (1/6) sqrt(pi) eps
//      + (10/96) sqrt(pi)/((1+e) g0)], the expansion of Gidaspow's square: 0.19856124491386581 Pa s.
TEST(ClosuresKineticTheoryModels, GidaspowViscosityMatchesExpandedForm) {
    EXPECT_NEAR(gidaspowShearViscosity(state()), 0.19856124491386581, 1e-13 * 0.2);
}

TEST(ClosuresKineticTheoryModels, SyamlalViscosityMatchesExpandedForm) {
    EXPECT_NEAR(syamlalShearViscosity(state()), 0.1564204208001943, 1e-13 * 0.16);
}

TEST(ClosuresKineticTheoryModels, GidaspowConductivityMatchesExpandedForm) {
    EXPECT_NEAR(gidaspowGranularConductivity(state()), 0.8260928069765883, 1e-13 * 0.83);
}

TEST(ClosuresKineticTheoryModels, SyamlalConductivityMatchesExpandedForm) {
    EXPECT_NEAR(syamlalGranularConductivity(state()), 0.5957559616420038, 1e-13 * 0.6);
}

// 2 rho (1+e) eps^2 g0 theta = 31.847808 Pa; Lun's form adds the kinetic eps rho theta = 10.104 Pa.
TEST(ClosuresKineticTheoryModels, SyamlalRogersOBrienPressureIsTheCollisionalPart) {
    EXPECT_NEAR(syamlalRogersOBrienSolidsPressure(state()), 31.847808, 1e-12);
    EXPECT_NEAR(solidsPressure(state()) - syamlalRogersOBrienSolidsPressure(state()), 0.4 * 2526.0 * 0.01, 1e-12);
}

// 12 (1 - e^2) eps^2 rho g0 theta^1.5/(d sqrt(pi)) = 215.61841838914705 W/m3, with no div(u) term.
TEST(ClosuresKineticTheoryModels, JenkinsSavageDissipationHasNoDivergenceTerm) {
    const DissipationModel js = findDissipationModel("JenkinsSavage");
    EXPECT_NEAR(js.rate(state()), 215.61841838914705, 1e-12 * 216);
    EXPECT_EQ(js.divergenceCoefficient(state()), 0.0);
    const DissipationModel lun = findDissipationModel("Nieuwland");
    EXPECT_GT(lun.divergenceCoefficient(state()), 0.0);
}

// Gidaspow's forms are the thesis's with the Chapman-Cowling factors set to 1, exactly.
TEST(ClosuresKineticTheoryModels, GidaspowIsNieuwlandAtFirstSonine) {
    const GranularState s = state();
    EXPECT_DOUBLE_EQ(gidaspowShearViscosity(s), solidsShearViscosity(s, 1.0));
    EXPECT_DOUBLE_EQ(gidaspowGranularConductivity(s), granularConductivity(s, 1.0));
    EXPECT_GT(solidsShearViscosity(s), gidaspowShearViscosity(s));
}

// Syamlal's coefficients vanish with the solids (no 1/g0 dilute term), linearly:
// mu/eps -> rho d sqrt(pi theta)/(6 (3 - e)), kappa/eps -> 15 rho d sqrt(pi theta)/(4 (41 - 33 eta)).
// Gidaspow's keep their finite dilute (Chapman-Enskog) value.
TEST(ClosuresKineticTheoryModels, SyamlalVanishesInTheDiluteLimit) {
    GranularState s = state();
    s.solidsFraction = 1e-9;
    s.radialDistribution = 1.0;
    const double base = 2526.0 * 1.5e-3 * std::sqrt(denseBed::closures::pi * 0.01);
    const double eta = 0.5 * (1.0 + 0.97);
    EXPECT_NEAR(syamlalShearViscosity(s) / 1e-9, base / (6.0 * (3.0 - 0.97)), 1e-7 * base);
    EXPECT_NEAR(syamlalGranularConductivity(s) / 1e-9, 15.0 * base / (4.0 * (41.0 - 33.0 * eta)), 1e-7 * base);
    EXPECT_GT(gidaspowShearViscosity(s), 1e-4);
}

// The solver scales every coefficient by a power of theta (P, gamma1 ~ theta; mu, kappa ~ theta^1/2;
// gamma0 ~ theta^3/2): every table entry must keep it.
TEST(ClosuresKineticTheoryModels, EveryEntryIsHomogeneousInTheta) {
    const GranularState a = state(1.0), b = state(4.0);
    for (const auto& m : solidsPressureTable()) EXPECT_NEAR(m.pressure(b) / m.pressure(a), 4.0, 1e-12) << m.name;
    for (const auto& m : shearViscosityTable())
        EXPECT_NEAR(m.shearViscosity(b) / m.shearViscosity(a), 2.0, 1e-12) << m.name;
    for (const auto& m : conductivityTable())
        EXPECT_NEAR(m.conductivity(b) / m.conductivity(a), 2.0, 1e-12) << m.name;
    for (const auto& m : dissipationTable()) {
        EXPECT_NEAR(m.rate(b) / m.rate(a), 8.0, 1e-12) << m.name;
        const double g1a = m.divergenceCoefficient(a);
        if (g1a != 0.0) {
            EXPECT_NEAR(m.divergenceCoefficient(b) / g1a, 4.0, 1e-12) << m.name;
        }
    }
}

TEST(ClosuresKineticTheoryModels, DefaultsAreTheThesisClosures) {
    const GranularState s = state();
    EXPECT_EQ(solidsPressureTable().front().pressure(s), solidsPressure(s));
    EXPECT_EQ(shearViscosityTable().front().shearViscosity(s), solidsShearViscosity(s));
    EXPECT_EQ(conductivityTable().front().conductivity(s), granularConductivity(s));
    EXPECT_EQ(dissipationTable().front().rate(s), collisionalDissipationRate(s));
    EXPECT_STREQ(solidsPressureTable().front().name, "Nieuwland");
}

TEST(ClosuresKineticTheoryModels, UnknownNamesListTheValidOnes) {
    try {
        findShearViscosityModel("Gidaspov");
        FAIL() << "no error";
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("viscosityModel 'Gidaspov'"));
        EXPECT_THAT(e.what(), HasSubstr("Nieuwland, Gidaspow, Syamlal"));
    }
    EXPECT_THROW(findSolidsPressureModel("Lun2"), ClosureError);
    EXPECT_THROW(findConductivityModel(""), ClosureError);
    EXPECT_THROW(findDissipationModel("nieuwland"), ClosureError);
    EXPECT_EQ(dissipationModelNames(), "Nieuwland, JenkinsSavage");
    EXPECT_EQ(solidsPressureModelNames(), "Nieuwland, SyamlalRogersOBrien");
}

TEST(ClosuresKineticTheoryModels, OutOfRangeStatesThrow) {
    GranularState s = state();
    s.solidsFraction = 1.2;
    for (const auto& m : shearViscosityTable()) EXPECT_THROW(m.shearViscosity(s), ClosureError) << m.name;
    for (const auto& m : conductivityTable()) EXPECT_THROW(m.conductivity(s), ClosureError) << m.name;
    EXPECT_THROW(syamlalRogersOBrienSolidsPressure(s), ClosureError);
    EXPECT_THROW(jenkinsSavageDivergenceCoefficient(s), ClosureError);
}
