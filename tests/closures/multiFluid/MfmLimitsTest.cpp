// MFM in its monodisperse limits (mfm-closures.md §11): N = 1 and N identical species (any split) must
// equal the Nieuwland/Kuipers TFM of kineticTheory/ to round-off, with theta [J] = m theta'. The TFM
// functions are an independent implementation (closed forms, no linear solves).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/kineticTheory/TwoFluidClosures.h"
#include "denseBed/closures/multiFluid/MfmConstitutive.h"

using namespace denseBed::closures;
using namespace denseBed::closures::multiFluid;

namespace {

struct MonoState {
    double d, rho, eps, thetaTfm, e, epsMax;
    kineticTheory::RadialDistributionModel rdf;
};

std::vector<MonoState> states() {
    return {
        {1.5e-3, 2526.0, 0.40, 0.01, 0.97, 0.60, kineticTheory::defaultRadialDistributionModel()},
        {2.5e-3, 2526.0, 0.40, 0.01, 0.97, 0.64356, kineticTheory::defaultRadialDistributionModel()},
        {0.5e-3, 1500.0, 0.05, 0.3, 0.80, 0.60, kineticTheory::findRadialDistribution("CarnahanStarling")},
        {1.0e-3, 2500.0, 0.55, 1e-4, 0.90, 0.63, kineticTheory::findRadialDistribution("LunSavage")},
        {3.0e-3, 7800.0, 0.30, 0.05, 1.00, 0.60, kineticTheory::findRadialDistribution("SinclairJackson")},
    };
}

// The same physical state split into the given volume fractions of identical species.
MfmInput splitInput(const MonoState& s, const std::vector<double>& split, double cMu, double cKappa) {
    MfmInput in;
    in.numberOfSpecies = static_cast<int>(split.size());
    for (int i = 0; i < in.numberOfSpecies; ++i) {
        in.diameter[i] = s.d;
        in.density[i] = s.rho;
        in.solidsFraction[i] = split[i] * s.eps;
    }
    in.setRestitution(s.e);
    in.maxPacking = s.epsMax;
    in.radialDistribution = s.rdf;
    in.granularTemperature = s.rho * sphereVolume(s.d) * s.thetaTfm;  // theta = m theta'
    in.options.viscositySonineFactor = cMu;
    in.options.conductivitySonineFactor = cKappa;
    return in;
}

void expectRel(double got, double want, double tol, const char* what, int state, int split) {
    EXPECT_NEAR(got, want, tol * std::abs(want)) << what << " state " << state << " split " << split;
}

}  // namespace

// Relative tolerance 1e-12 (the reference reaches 12 digits, mfm-closures.md §0), for both the strict
// first Sonine (c = 1) and the Kuipers factors c_mu = 1.016, c_kappa = 1.02513.
TEST(ClosuresMultiFluidMfmLimits, OneSpeciesAndIdenticalSpeciesEqualTfm) {
    const std::vector<std::vector<double>> splits = {{1.0}, {0.5, 0.5}, {0.25, 0.75}, {0.1, 0.3, 0.6},
                                                     {0.2, 0.2, 0.2, 0.1, 0.1, 0.1, 0.05, 0.05}};
    const double factors[2][2] = {{1.0, 1.0}, {kineticTheory::chapmanCowlingViscosityFactor,
                                               kineticTheory::chapmanCowlingConductivityFactor}};
    const auto all = states();
    for (int k = 0; k < static_cast<int>(all.size()); ++k) {
        const auto& s = all[k];
        const auto tfm = kineticTheory::granularState(s.eps, s.d, s.rho, s.thetaTfm, s.e, s.epsMax, s.rdf);
        for (int sp = 0; sp < static_cast<int>(splits.size()); ++sp) {
            for (const auto& f : factors) {
                MfmResult r;
                const MfmInput in = splitInput(s, splits[sp], f[0], f[1]);
                multiFluidClosures(in, r);
                const double m = s.rho * sphereVolume(s.d);
                for (int i = 0; i < in.numberOfSpecies; ++i)
                    for (int j = 0; j < in.numberOfSpecies; ++j)
                        expectRel(r.contactValue(i, j), tfm.radialDistribution, 1e-13, "g_ij", k, sp);
                expectRel(r.pressure, kineticTheory::solidsPressure(tfm), 1e-12, "p_s", k, sp);
                expectRel(r.shearViscosity, kineticTheory::solidsShearViscosity(tfm, f[0]), 1e-12, "mu_s", k, sp);
                expectRel(r.bulkViscosity, kineticTheory::solidsBulkViscosity(tfm), 1e-12, "lambda_s", k, sp);
                expectRel(m * r.conductivity, kineticTheory::granularConductivity(tfm, f[1]), 1e-12, "m kappa_s", k,
                          sp);
                if (s.e < 1.0) {
                    expectRel(r.dissipationRate, kineticTheory::collisionalDissipationRate(tfm), 1e-12, "gamma0", k,
                              sp);
                    expectRel(r.dissipationDivergenceCoefficient,
                              kineticTheory::collisionalDissipationDivergenceCoefficient(tfm), 1e-12, "gamma1", k, sp);
                } else {
                    EXPECT_EQ(r.dissipationRate, 0.0);
                }
                // no non-equipartition, no segregation forces for identical species
                EXPECT_LE(r.nonEquipartitionBulkViscosity, 1e-12 * r.bulkViscosity);
                for (int i = 0; i < in.numberOfSpecies; ++i) {
                    EXPECT_NEAR(r.thermalForce[i], 0.0, 1e-12 * r.pressure) << k << " " << sp;
                    EXPECT_NEAR(r.speciesTemperature[i], in.granularTemperature, 1e-12 * in.granularTemperature);
                }
            }
        }
    }
}

// Analytic N = 1 limits of §11: K^mu = K^D = 1 + (4/5)(1+e) eps g0, K^kappa = 1 + (6/5)(1+e) eps g0,
// K^T = p_s/(n theta) = 1 + 2(1+e) eps g0; mu^ex/theta = A_s + 4 eps g0;
// H = d(mu^ex/theta)/dn = (pi sigma^3/6)(8 g0 + 4 eps g0').  Relative tolerance 1e-12 (H: 1e-10, it is
// a difference of O(xi^2/xi_3^2) terms that cancel for one species).
TEST(ClosuresMultiFluidMfmLimits, OneSpeciesAnalyticFactorsAndChemicalPotential) {
    const auto all = states();
    for (int k = 0; k < static_cast<int>(all.size()); ++k) {
        const auto& s = all[k];
        MfmResult r;
        const MfmInput in = splitInput(s, {1.0}, 1.0, 1.0);
        multiFluidClosures(in, r);
        const double g0 = s.rdf.g0(s.eps, s.epsMax), dg0 = s.rdf.dg0(s.eps, s.epsMax);
        const double As = s.rdf.reducedExcessFreeEnergy(s.eps, s.epsMax), eg = (1.0 + s.e) * s.eps * g0;
        expectRel(r.shearFactor[0], 1.0 + 0.8 * eg, 1e-13, "K^mu", k, 0);
        expectRel(r.dufourFactor[0], 1.0 + 0.8 * eg, 1e-13, "K^D", k, 0);
        expectRel(r.conductionFactor[0], 1.0 + 1.2 * eg, 1e-13, "K^kappa", k, 0);
        expectRel(r.thermalFactor[0], 1.0 + 2.0 * eg, 1e-13, "K^T", k, 0);
        expectRel(r.excessChemicalPotential[0], As + 4.0 * s.eps * g0, 1e-12, "mu^ex/theta", k, 0);
        expectRel(r.chemicalPotentialHessian(0, 0), sphereVolume(s.d) * (8.0 * g0 + 4.0 * s.eps * dg0), 1e-10, "H",
                  k, 0);
        // F^ex = n theta A_s for N = 1 (A = 0, B = n, mfm-closures.md §4.3)
        expectRel(r.excessFreeEnergy, r.totalNumberDensity * in.granularTemperature * As, 1e-12, "F^ex", k, 0);
    }
}
