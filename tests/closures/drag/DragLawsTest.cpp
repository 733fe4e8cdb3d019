// Drag laws against independent numbers: the models.md §2.8.8 table, the beta forms of the original
// papers, and analytic limits.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "denseBed/closures/drag/DragLaws.h"
#include "denseBed/closures/drag/SauterMean.h"

using namespace denseBed::closures::drag;
using denseBed::ClosureError;
using ::testing::HasSubstr;

namespace {

constexpr double d = 1.5e-3, rhoG = 1.2, muG = 1.8e-5;

// A state with the requested porosity-weighted Re for a particle of diameter d.
DragState stateAt(double phi, double Re, double y = 1.0) {
    const double slip = Re * muG / ((1.0 - phi) * rhoG * d);
    return DragState::polydisperse(phi, phi, slip, d, d / y, rhoG, muG);
}

struct ReferenceRow {
    double phi, Re, ergun, wenYu, beetstra, kochHillTotal;
};

std::vector<ReferenceRow> readReference() {
    std::ifstream in(std::string(DENSEBED_TEST_DATA) + "/drag_reference.csv");
    EXPECT_TRUE(in.good());
    std::vector<ReferenceRow> rows;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        ReferenceRow r{};
        char c;
        ss >> r.phi >> c >> r.Re >> c >> r.ergun >> c >> r.wenYu >> c >> r.beetstra >> c >> r.kochHillTotal;
        rows.push_back(r);
    }
    return rows;
}

}  // namespace

// Table values are printed to 4 decimals: relative tolerance 5e-5 covers the rounding.
TEST(ClosuresDrag, ReferenceTableModelsMd288) {
    const auto rows = readReference();
    ASSERT_EQ(rows.size(), 4u);
    for (const auto& r : rows) {
        const auto s = stateAt(r.phi, r.Re);
        EXPECT_NEAR(Ergun::evaluate(s).F, r.ergun, 5e-5 * r.ergun) << "phi " << r.phi;
        EXPECT_NEAR(WenYu::evaluate(s).F, r.wenYu, 5e-5 * r.wenYu) << "phi " << r.phi;
        EXPECT_NEAR(Beetstra::evaluate(s).F, r.beetstra, 5e-5 * r.beetstra) << "phi " << r.phi;
        EXPECT_NEAR(KochHill::evaluate(s).F / (1.0 - r.phi), r.kochHillTotal, 5e-5 * r.kochHillTotal) << "phi " << r.phi;
        EXPECT_NEAR(ErgunWenYu::evaluate(s).F, r.phi > 0.2 ? r.ergun : r.wenYu, 5e-5 * r.ergun);
    }
}

// Ergun's own beta form: 150 phi^2 mu/(eps d^2) + 1.75 phi rho |u - v|/d (models.md §2.8.1).
TEST(ClosuresDrag, ErgunMatchesItsBetaForm) {
    for (double phi : {0.25, 0.4, 0.6}) {
        const auto s = DragState::monodisperse(phi, 0.7, d, rhoG, muG);
        const double eps = 1.0 - phi;
        const double betaErgun = 150.0 * phi * phi * muG / (eps * d * d) + 1.75 * phi * rhoG * 0.7 / d;
        EXPECT_NEAR(Ergun::evaluate(s).beta, betaErgun, 1e-12 * betaErgun);
    }
}

// Wen & Yu's beta = (3/4) C_d phi eps rho |u-v| eps^-2.65 / d with C_d = 24/Re_s (1 + 0.15 Re_s^0.687),
// Re_s = eps rho |u-v| d/mu (models.md §2.8.2).
TEST(ClosuresDrag, WenYuMatchesItsBetaForm) {
    for (double phi : {0.01, 0.1, 0.2}) {
        const double slip = 1.3;
        const auto s = DragState::monodisperse(phi, slip, d, rhoG, muG);
        const double eps = 1.0 - phi;
        const double Re = eps * rhoG * slip * d / muG;
        const double Cd = 24.0 / Re * (1.0 + 0.15 * std::pow(Re, 0.687));
        const double beta = 0.75 * Cd * phi * eps * rhoG * slip * std::pow(eps, -2.65) / d;
        EXPECT_NEAR(WenYu::evaluate(s).beta, beta, 1e-12 * beta);
    }
}

TEST(ClosuresDrag, ErgunWenYuSwitchesAtPhiPointTwo) {
    EXPECT_DOUBLE_EQ(ErgunWenYu::evaluate(stateAt(0.2, 30)).F, WenYu::evaluate(stateAt(0.2, 30)).F);
    EXPECT_DOUBLE_EQ(ErgunWenYu::evaluate(stateAt(0.2000001, 30)).F, Ergun::evaluate(stateAt(0.2000001, 30)).F);
}

// Beetstra F -> 1 for phi -> 0 and Re -> 0 (Stokes drag on an isolated sphere).
TEST(ClosuresDrag, BeetstraStokesLimit) {
    EXPECT_DOUBLE_EQ(Beetstra::evaluate(stateAt(0.0, 0.0)).F, 1.0);
    EXPECT_NEAR(Beetstra::evaluate(stateAt(1e-8, 1e-8)).F, 1.0, 1e-3);
    EXPECT_NEAR(Beetstra::evaluate(stateAt(1e-10, 1e-10)).F, 1.0, 2e-5);
    // Re = 0 at finite phi: the viscous part alone, 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi)).
    EXPECT_NEAR(Beetstra::evaluate(stateAt(0.3, 0.0)).F, 3.0 / 0.49 + 0.49 * (1.0 + 1.5 * std::sqrt(0.3)), 1e-12);
}

// With all diameters equal (y = 1) the polydisperse forms are the monodisperse law.
TEST(ClosuresDrag, PolydisperseBeetstraEqualsMonodisperseForEqualDiameters) {
    for (double phi : {0.05, 0.3, 0.55})
        for (double Re : {0.5, 20.0, 400.0}) {
            const double mono = Beetstra::evaluate(stateAt(phi, Re)).F;
            EXPECT_NEAR(BeetstraPolydisperse::evaluate(stateAt(phi, Re)).F, mono, 1e-14 * mono);
            EXPECT_NEAR(BeetstraPolydisperseCubic::evaluate(stateAt(phi, Re)).F, 1.064 * mono, 1e-14 * mono);
        }
}

// Polydisperse Beetstra uses <Re> with the Sauter mean and multiplies by y_i (thesis Eq. 5.10).
TEST(ClosuresDrag, PolydisperseBeetstraUsesSauterReynolds) {
    const double phi = 0.45, y = 1.4;
    const auto s = stateAt(phi, 80.0, y);  // Re = 80 with the particle's own d, so <Re> = 80/y
    EXPECT_NEAR(BeetstraPolydisperse::evaluate(s).F, y * beetstraF(phi, 80.0 / y), 1e-12);
    EXPECT_NEAR(BeetstraPolydisperse::evaluate(s).Re, 80.0 / y, 1e-12);
    EXPECT_NEAR(BeetstraPolydisperseCubic::evaluate(s).F, (y + 0.064 * y * y * y) * beetstraF(phi, 80.0 / y), 1e-12);
}

TEST(ClosuresDrag, ModifiedErgunScalesErgunOnlyAboveSwitch) {
    EXPECT_NEAR(ErgunModified::evaluate(stateAt(0.5, 60, 0.8)).F, 0.8 * Ergun::evaluate(stateAt(0.5, 60)).F, 1e-12);
    EXPECT_DOUBLE_EQ(ErgunModified::evaluate(stateAt(0.1, 60, 0.8)).F, WenYu::evaluate(stateAt(0.1, 60)).F);
}

// Foscolo et al. at eps -> 1, Re -> 0: 17.3/18 of Stokes; Garside via Syamlal-O'Brien at eps = 1 is the
// Dall Valle drag, C_D = (0.63 + 4.8/sqrt(Re))^2, F = C_D Re/24.
TEST(ClosuresDrag, FoscoloAndGarsideDiluteLimits) {
    EXPECT_NEAR(Foscolo::evaluate(stateAt(0.0, 0.0)).F, 17.3 / 18.0, 1e-14);
    for (double Re : {0.1, 5.0, 300.0}) {
        const double Cd = std::pow(0.63 + 4.8 / std::sqrt(Re), 2);
        EXPECT_NEAR(Garside::evaluate(stateAt(0.0, Re)).F, Cd * Re / 24.0, 1e-12 * Cd * Re);
    }
    EXPECT_NEAR(Garside::evaluate(stateAt(0.0, 0.0)).F, 0.96, 1e-14);
}

// Koch-Hill: F_0 -> 1 at phi -> 0 (Stokes), and the dense branch 10 phi/eps^3 (models.md §2.8.7).
TEST(ClosuresDrag, KochHillLimits) {
    EXPECT_DOUBLE_EQ(KochHill::evaluate(stateAt(0.0, 0.0)).F, 1.0);
    const double phi = 0.5, eps = 0.5;
    const double F3 = 0.0673 + 0.212 * phi + 0.0232 / std::pow(eps, 5);
    EXPECT_NEAR(KochHill::evaluate(stateAt(phi, 40)).F, eps * (10 * phi / std::pow(eps, 3) + 0.5 * F3 * 40), 1e-12);
}

// The particle force coefficient and beta are the same physics: V_p beta/(1 - eps) = 3 pi mu d eps F.
TEST(ClosuresDrag, ParticleCoefficientConsistentWithBeta) {
    const auto s = stateAt(0.35, 70);
    const auto r = ErgunWenYu::evaluate(s);
    const double Vp = M_PI * d * d * d / 6.0;
    EXPECT_NEAR(Vp * r.beta / 0.35, particleDragCoefficient(s, r.F), 1e-12 * particleDragCoefficient(s, r.F));
}

// (Ergun alone gives F = 0 at phi = 0, Re = 0: it has no Stokes term.)
TEST(ClosuresDrag, EveryLawIsFiniteAndPositiveOverItsRange) {
    for (const auto& law : dragLawTable())
        for (double phi : {0.0, 0.05, 0.2, 0.4, 0.6, 0.7})
            for (double Re : {0.0, 1e-3, 1.0, 100.0, 2000.0}) {
                const auto r = law.evaluate(stateAt(phi, Re, 1.2));
                EXPECT_TRUE(std::isfinite(r.F) && r.F >= 0.0 && (r.F > 0.0 || (phi == 0.0 && Re == 0.0))) << law.name << " phi " << phi << " Re " << Re;
            }
}

TEST(ClosuresDrag, SauterMean) {
    const double x[] = {0.5, 0.5}, dd[] = {1.5e-3, 2.5e-3};
    EXPECT_NEAR(sauterMeanDiameter(x, dd, 2, 0.0), 1.0 / (0.5 / 1.5e-3 + 0.5 / 2.5e-3), 1e-18);
    const double none[] = {0.0, 0.0};
    EXPECT_EQ(sauterMeanDiameter(none, dd, 2, 7e-3), 7e-3);
}

TEST(ClosuresDrag, LookupByNameAndErrors) {
    EXPECT_STREQ(findDragLaw("BeetstraPolydisperse").name, "BeetstraPolydisperse");
    try {
        findDragLaw("Beetstraa");
        FAIL() << "no exception";
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("unknown drag law 'Beetstraa'"));
        EXPECT_THAT(e.what(), HasSubstr("ErgunWenYu"));
        EXPECT_THAT(e.what(), HasSubstr("KochHill"));
    }
}

TEST(ClosuresDrag, BadStateNamesArgumentAndRange) {
    auto expectError = [](const DragState& s, const char* text) {
        try {
            Beetstra::evaluate(s);
            FAIL() << "no exception for " << text;
        } catch (const ClosureError& e) {
            EXPECT_THAT(e.what(), HasSubstr(text));
        }
    };
    expectError(DragState::monodisperse(1.0, 1.0, d), "solidsFraction = 1 is outside [0, 1)");
    expectError(DragState::monodisperse(-0.1, 1.0, d), "solidsFraction = -0.1 is outside [0, 1)");
    expectError(DragState::monodisperse(0.3, 1.0, -1e-3), "diameter = -0.001 is outside (0, inf)");
    expectError(DragState::monodisperse(0.3, -1.0, d), "slipVelocity = -1 is outside [0, inf)");
    expectError(DragState::monodisperse(0.3, std::nan(""), d), "slipVelocity = nan");
    expectError(DragState::polydisperse(0.3, 0.4, 1.0, d, d), "speciesFraction = 0.4 is outside [0, solidsFraction]");
}
