// MFM constitutive functions against the golden numbers of the independent Python reference
// (shared/reference/mfm/mfm_reference.py + mfm_extra.py -> golden_values.json), copied into
// tests/closures/data/mfm_golden.csv by tests/closures/data/make_mfm_golden.py.
// States (mfm-closures.md §12): glass rho = 2526 kg/m^3, e = 0.97, Ma-Ahmadi g0 with eps_max = 0.60,
//   binary 1.5/2.5 mm at 0.2/0.2, ternary 1.5/2.5/3.5 mm at 0.15 each, mono 1.5 mm at 0.4;
//   theta [J] is the golden "theta" row.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "denseBed/closures/multiFluid/MfmConstitutive.h"

using namespace denseBed::closures::multiFluid;

namespace {

struct GoldenEntry {
    int i, j;
    double value;
};
using Golden = std::map<std::string, std::vector<GoldenEntry>>;  // quantity -> entries

std::map<std::string, Golden> readGolden() {
    std::ifstream in(std::string(DENSEBED_TEST_DATA) + "/mfm_golden.csv");
    EXPECT_TRUE(in.good());
    std::map<std::string, Golden> out;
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
        out[kase][quantity].push_back({std::stoi(i), std::stoi(j), std::stod(value)});
    }
    return out;
}

const std::map<std::string, Golden>& golden() {
    static const auto g = readGolden();
    return g;
}

MfmInput goldenInput(const std::string& kase) {
    MfmInput in;
    const auto& g = golden().at(kase);
    in.granularTemperature = g.at("theta").at(0).value;
    const std::vector<double> d = kase == "binary"    ? std::vector<double>{1.5e-3, 2.5e-3}
                                  : kase == "ternary" ? std::vector<double>{1.5e-3, 2.5e-3, 3.5e-3}
                                                      : std::vector<double>{1.5e-3};
    const double eps = kase == "binary" ? 0.2 : kase == "ternary" ? 0.15 : 0.4;
    in.numberOfSpecies = static_cast<int>(d.size());
    for (int i = 0; i < in.numberOfSpecies; ++i) {
        in.diameter[i] = d[i];
        in.density[i] = 2526.0;
        in.solidsFraction[i] = eps;
    }
    in.setRestitution(0.97);
    in.maxPacking = 0.60;
    in.options.viscositySonineFactor = 1.0;  // golden "mu", "kap" are first Sonine
    in.options.conductivitySonineFactor = 1.0;
    in.options.mixtureDiffusion = true;
    return in;
}

using Getter = std::function<double(const MfmResult&, int, int)>;

struct Check {
    const char* quantity;
    Getter get;
    double relTol;  // relative to |golden value|
    bool offDiagonalOnly = false;
};

// Relative tolerance 1e-9 for direct quantities (sums and closed forms), 1e-9 for the small linear
// solves (b, h, Schur K, t, kappa_kin); D, D^T come from a bordered inverse where the reference's own
// K~ is symmetric only to 6e-11 (golden D_11 + D_12 = 1.1e-15): 1e-8 there. Absolute floor: 1e-12 of
// the largest |golden| entry of the same quantity (for entries that are exactly 0 in the mono case).
std::vector<Check> checks() {
    return {
        {"g", [](const MfmResult& r, int i, int j) { return r.contactValue(i, j); }, 1e-12},
        {"p", [](const MfmResult& r, int, int) { return r.pressure; }, 1e-12},
        {"p_i", [](const MfmResult& r, int i, int) { return r.partialPressure[i]; }, 1e-12},
        {"Kmu", [](const MfmResult& r, int i, int) { return r.shearFactor[i]; }, 1e-12},
        {"Kkap", [](const MfmResult& r, int i, int) { return r.conductionFactor[i]; }, 1e-12},
        {"KT", [](const MfmResult& r, int i, int) { return r.thermalFactor[i]; }, 1e-12},
        {"KD", [](const MfmResult& r, int i, int) { return r.dufourFactor[i]; }, 1e-12},
        {"b", [](const MfmResult& r, int i, int) { return r.shearCoefficient[i]; }, 1e-9},
        {"etak", [](const MfmResult& r, int i, int) { return r.kineticViscosity[i]; }, 1e-9},
        {"mu", [](const MfmResult& r, int, int) { return r.shearViscosity; }, 1e-9},
        {"mu_i", [](const MfmResult& r, int i, int) { return r.partialShearViscosity[i]; }, 1e-9},
        {"Delta", [](const MfmResult& r, int i, int) { return r.compressionWorkExcess[i]; }, 1e-9},
        {"h", [](const MfmResult& r, int i, int) { return r.temperatureCoefficient[i]; }, 1e-9},
        {"lam", [](const MfmResult& r, int, int) { return r.bulkViscosity; }, 1e-9},
        {"lam_i", [](const MfmResult& r, int i, int) { return r.partialBulkViscosity[i]; }, 1e-9},
        {"kap", [](const MfmResult& r, int, int) { return r.conductivity; }, 1e-9},
        {"ell", [](const MfmResult& r, int i, int) { return r.dufourCoefficient[i]; }, 1e-9},
        {"K0", [](const MfmResult& r, int i, int j) { return r.frictionFirstApproximation(i, j); }, 1e-12, true},
        {"Keff", [](const MfmResult& r, int i, int j) { return r.friction(i, j); }, 1e-9, true},
        {"t", [](const MfmResult& r, int i, int) { return r.thermalForce[i]; }, 1e-9},
        {"D", [](const MfmResult& r, int i, int j) { return r.diffusion(i, j); }, 1e-8},
        {"DT_force", [](const MfmResult& r, int i, int) { return r.thermalDiffusion[i]; }, 1e-8},
        {"DT_full", [](const MfmResult& r, int i, int) { return r.thermalDiffusionFull[i]; }, 1e-8},
        {"gamma0", [](const MfmResult& r, int, int) { return r.dissipationRate; }, 1e-12},
        {"gamma1", [](const MfmResult& r, int, int) { return r.dissipationDivergenceCoefficient; }, 1e-12},
        {"mu_ex_over_theta", [](const MfmResult& r, int i, int) { return r.excessChemicalPotential[i]; }, 1e-12},
        {"H", [](const MfmResult& r, int i, int j) { return r.chemicalPotentialHessian(i, j); }, 1e-10},
    };
}

struct Worst {
    double error = 0.0, errorWithoutMixture = 0.0;  // the latter without D, D^T (mixture formulation)
    std::string quantity, quantityWithoutMixture;
    void update(double e, const std::string& q) {
        if (e > error) {
            error = e;
            quantity = q;
        }
        if (q[0] != 'D' && e > errorWithoutMixture) {
            errorWithoutMixture = e;
            quantityWithoutMixture = q;
        }
    }
};

// Compares every listed quantity of one case; returns the largest relative error seen.
Worst compareCase(const std::string& kase) {
    MfmResult r;
    multiFluidClosures(goldenInput(kase), r);
    const auto& g = golden().at(kase);
    Worst worst;
    for (const auto& c : checks()) {
        const auto& entries = g.at(c.quantity);
        double scale = 0.0;
        for (const auto& e : entries) scale = std::max(scale, std::abs(e.value));
        for (const auto& e : entries) {
            if (c.offDiagonalOnly && e.i == e.j) continue;
            const double got = c.get(r, e.i < 0 ? 0 : e.i, e.j < 0 ? 0 : e.j);
            const double tol = c.relTol * std::abs(e.value) + 1e-12 * scale + 1e-300;
            EXPECT_NEAR(got, e.value, tol) << kase << " " << c.quantity << "[" << e.i << "][" << e.j << "]";
            if (e.value != 0.0) worst.update(std::abs(got - e.value) / std::abs(e.value), c.quantity);
        }
    }
    // the Kuipers Sonine factors (golden mu_1016, kap_102513), 1e-9
    MfmInput in = goldenInput(kase);
    in.options.viscositySonineFactor = 1.016;
    in.options.conductivitySonineFactor = 1.02513;
    multiFluidClosures(in, r);
    const double mu = g.at("mu_1016").at(0).value, kap = g.at("kap_102513").at(0).value;
    EXPECT_NEAR(r.shearViscosity, mu, 1e-9 * mu) << kase;
    EXPECT_NEAR(r.conductivity, kap, 1e-9 * kap) << kase;
    worst.update(std::abs(r.shearViscosity - mu) / mu, "mu_1016");
    worst.update(std::abs(r.conductivity - kap) / kap, "kap_102513");
    return worst;
}

}  // namespace

TEST(ClosuresMultiFluidMfmGolden, Binary) {
    const Worst worst = compareCase("binary");
    RecordProperty("maxRelativeError", std::to_string(worst.error));
    std::printf("[ binary  ] max relative error vs golden: %.3e (%s); without D, D^T: %.3e (%s)\n", worst.error,
                worst.quantity.c_str(), worst.errorWithoutMixture, worst.quantityWithoutMixture.c_str());
}

TEST(ClosuresMultiFluidMfmGolden, Ternary) {
    const Worst worst = compareCase("ternary");
    RecordProperty("maxRelativeError", std::to_string(worst.error));
    std::printf("[ ternary ] max relative error vs golden: %.3e (%s); without D, D^T: %.3e (%s)\n", worst.error,
                worst.quantity.c_str(), worst.errorWithoutMixture, worst.quantityWithoutMixture.c_str());
}

TEST(ClosuresMultiFluidMfmGolden, Mono) {
    const Worst worst = compareCase("mono");
    RecordProperty("maxRelativeError", std::to_string(worst.error));
    std::printf("[ mono    ] max relative error vs golden: %.3e (%s); without D, D^T: %.3e (%s)\n", worst.error,
                worst.quantity.c_str(), worst.errorWithoutMixture, worst.quantityWithoutMixture.c_str());
}

// mfm-closures.md §12.1 quantities not in the JSON: theta_i/theta at div u = -1/s (0.999812, 1.000870),
// lambda_h = 1.424563e-3 Pa s, K(0)_12 = 1.451399e5 and T_ik (7 digits printed: tolerance 1e-6).
TEST(ClosuresMultiFluidMfmGolden, BinaryPrintedValues) {
    MfmInput in = goldenInput("binary");
    in.velocityDivergence = -1.0;
    MfmResult r;
    multiFluidClosures(in, r);
    EXPECT_NEAR(r.speciesTemperature[0] / in.granularTemperature, 0.999812, 1e-6);
    EXPECT_NEAR(r.speciesTemperature[1] / in.granularTemperature, 1.000870, 1e-6);
    EXPECT_EQ(r.clippedSpeciesTemperatures, 0);
    EXPECT_NEAR(r.nonEquipartitionBulkViscosity, 1.424563e-3, 1e-6 * 1.4e-3);
    EXPECT_NEAR(r.collisionalBulkViscosity, 0.3932854, 1e-6 * 0.39);
    EXPECT_NEAR(r.collisionalShearViscosity, 0.2359712, 1e-6 * 0.24);
    EXPECT_NEAR(r.kineticConductivity, 7.744926e4, 1e-6 * 7.7e4);
    EXPECT_NEAR(r.collisionalConductivity, 6.342516e4, 1e-6 * 6.3e4);
    EXPECT_NEAR(r.energyExchange(0, 1), 1.732697e10, 1e-6 * 1.7e10);
    EXPECT_NEAR(r.excessFreeEnergy, 28.65806, 1e-6 * 28.7);
    const double T[2][2] = {{7.322184e-7, 2.124425e-6}, {4.588758e-7, 1.521346e-6}};
    for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k)
            EXPECT_NEAR(r.thermodynamicForceMatrix(i, k), T[i][k], 1e-6 * T[i][k]) << i << k;
    // first approximation D (sonineDiffusion 1): 1.74039e-5 m^2/s (6 digits)
    in.options.sonineDiffusion = 1;
    multiFluidClosures(in, r);
    EXPECT_NEAR(r.diffusion(0, 0), 1.74039e-5, 1e-5 * 1.74e-5);
    EXPECT_NEAR(r.friction(0, 1), 1.451399e5, 1e-6 * 1.45e5);
    EXPECT_EQ(r.thermalForce[0], 0.0);
}

// §12.1 with eps_max = 0.64356 (mfm_reference_output.txt, 7 digits: tolerance 1e-6 relative).
TEST(ClosuresMultiFluidMfmGolden, BinaryOriginalMaxPacking) {
    MfmInput in = goldenInput("binary");
    in.maxPacking = 0.64356;
    MfmResult r;
    multiFluidClosures(in, r);
    EXPECT_NEAR(r.contactValue(0, 0), 3.247048, 1e-6 * 3.2);
    EXPECT_NEAR(r.contactValue(0, 1), 3.642143, 1e-6 * 3.6);
    EXPECT_NEAR(r.contactValue(1, 1), 4.300636, 1e-6 * 4.3);
    EXPECT_NEAR(r.pressure, 61.866772, 1e-6 * 61.9);
    EXPECT_NEAR(r.shearViscosity, 0.3390879, 1e-6 * 0.34);
    EXPECT_NEAR(r.bulkViscosity, 0.3744284, 1e-6 * 0.37);
    EXPECT_NEAR(r.conductivity, 1.362874e5, 1e-6 * 1.36e5);
    EXPECT_NEAR(r.frictionFirstApproximation(0, 1), 1.377742e5, 1e-6 * 1.38e5);
    EXPECT_NEAR(r.friction(0, 1), 1.342506e5, 1e-6 * 1.34e5);
    EXPECT_NEAR(r.dissipationRate, 323.3225, 1e-6 * 323.0);
    EXPECT_NEAR(r.excessChemicalPotential[0], 6.066914, 1e-6 * 6.07);
    EXPECT_NEAR(r.excessChemicalPotential[1], 16.908034, 1e-6 * 16.9);
}
