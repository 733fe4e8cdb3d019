// MFM identities that do not depend on the reference numbers (mfm-closures.md §4.3, §7, §9, §11):
// Gibbs-Duhem and the Hessian by finite differences of the virial pressure / chemical potential,
// sum rules of the partial quantities, momentum conservation of the friction, lambda_h >= 0, the
// binary closed form of h, Enskog self-diffusion, dropped species, N = 8 and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/multiFluid/MfmConstitutive.h"

using namespace denseBed::closures;
using namespace denseBed::closures::multiFluid;
using denseBed::ClosureError;
using ::testing::HasSubstr;

namespace {

// A polydisperse state; restitution e for every pair, or the symmetric spread 0.85 + 0.01 (i + j) when e < 0.
MfmInput mixture(const std::vector<double>& d, const std::vector<double>& rho, const std::vector<double>& eps,
                 double e, double thetaPrime = 0.01) {
    MfmInput in;
    in.numberOfSpecies = static_cast<int>(d.size());
    double mass = 0.0, number = 0.0;
    for (int i = 0; i < in.numberOfSpecies; ++i) {
        in.diameter[i] = d[i];
        in.density[i] = rho[i];
        in.solidsFraction[i] = eps[i];
        mass += eps[i] * rho[i];
        number += eps[i] / sphereVolume(d[i]);
    }
    if (e >= 0.0) {
        in.setRestitution(e);
    } else {
        for (int i = 0; i < in.numberOfSpecies; ++i)
            for (int j = 0; j < in.numberOfSpecies; ++j) in.restitution[i][j] = 0.85 + 0.01 * (i + j);
    }
    in.maxPacking = 0.60;
    in.granularTemperature = mass / number * thetaPrime;  // (number-mean mass) theta'
    in.options.mixtureDiffusion = true;
    return in;
}

MfmInput ternary(double e) { return mixture({1.5e-3, 2.5e-3, 3.5e-3}, {2526, 2526, 2526}, {0.15, 0.15, 0.15}, e); }
MfmInput quaternary(double e) {
    return mixture({1.0e-3, 1.5e-3, 2.0e-3, 3.0e-3}, {2500, 1200, 7800, 2526}, {0.05, 0.2, 0.1, 0.12}, e);
}

MfmResult evaluate(const MfmInput& in) {
    MfmResult r;
    multiFluidClosures(in, r);
    return r;
}

// The same input with eps_j changed by delta (n_j changes by delta/v_j, the other n_k stay).
MfmInput perturbed(MfmInput in, int j, double delta) {
    in.solidsFraction[j] += delta;
    return in;
}

}  // namespace

// Gibbs-Duhem sum_i n_i H_ij = d(p_ex/theta)/dn_j with p_ex = p_s - n theta of the elastic virial EOS
// (4.2), and H_ij = d(mu_i^ex/theta)/dn_j, both by central differences (step 1e-5 eps_j; truncation
// and rounding ~1e-10 relative): tolerance 1e-7 relative.
TEST(ClosuresMultiFluidMfmConsistency, GibbsDuhemAndHessianByFiniteDifferences) {
    for (const MfmInput& base : {ternary(1.0), quaternary(1.0)}) {
        const MfmResult r = evaluate(base);
        const int N = base.numberOfSpecies;
        const double th = base.granularTemperature;
        for (int j = 0; j < N; ++j) {
            const double h = 1e-5 * base.solidsFraction[j], dn = 2.0 * h / sphereVolume(base.diameter[j]);
            const MfmResult up = evaluate(perturbed(base, j, h)), down = evaluate(perturbed(base, j, -h));
            const double pexUp = (up.pressure - up.totalNumberDensity * th) / th;
            const double pexDown = (down.pressure - down.totalNumberDensity * th) / th;
            const double dpex = (pexUp - pexDown) / dn;
            double lhs = 0.0;
            for (int i = 0; i < N; ++i) lhs += r.numberDensity[i] * r.chemicalPotentialHessian(i, j);
            EXPECT_NEAR(lhs, dpex, 1e-7 * std::abs(dpex)) << "N " << N << " j " << j;
            for (int i = 0; i < N; ++i) {
                const double dmu = (up.excessChemicalPotential[i] - down.excessChemicalPotential[i]) / dn;
                EXPECT_NEAR(r.chemicalPotentialHessian(i, j), dmu, 1e-7 * std::abs(dmu)) << i << " " << j;
            }
        }
        // sum_i n_i mu_i^ex - F^ex = p_ex (thermodynamic = virial pressure), 1e-12
        double sumNmu = 0.0;
        for (int i = 0; i < N; ++i) sumNmu += r.numberDensity[i] * r.excessChemicalPotential[i];
        const double pex = (r.pressure - r.totalNumberDensity * th) / th;
        EXPECT_NEAR(sumNmu - r.excessFreeEnergy / th, pex, 1e-12 * pex);
    }
}

// Sum of the thermodynamic forces (4.6) = grad p_s: sum_i T_ik = dp_s/dn_k (finite differences, equal
// e_ij = 0.9 so that eta_bar is exact; 1e-7) and sum_i n_i theta K^T_i = p_s (the grad ln theta part,
// p_s ~ theta; 1e-12).
TEST(ClosuresMultiFluidMfmConsistency, ThermodynamicForcesSumToPressureGradient) {
    for (const MfmInput& base : {ternary(0.9), quaternary(0.9)}) {
        const MfmResult r = evaluate(base);
        const int N = base.numberOfSpecies;
        double sumKT = 0.0;
        for (int i = 0; i < N; ++i) sumKT += r.numberDensity[i] * base.granularTemperature * r.thermalFactor[i];
        EXPECT_NEAR(sumKT, r.pressure, 1e-12 * r.pressure);
        for (int k = 0; k < N; ++k) {
            const double h = 1e-5 * base.solidsFraction[k], dn = 2.0 * h / sphereVolume(base.diameter[k]);
            const double dp = (evaluate(perturbed(base, k, h)).pressure - evaluate(perturbed(base, k, -h)).pressure) / dn;
            double sumT = 0.0;
            for (int i = 0; i < N; ++i) sumT += r.thermodynamicForceMatrix(i, k);
            EXPECT_NEAR(sumT, dp, 1e-7 * std::abs(dp)) << "N " << N << " k " << k;
        }
    }
}

// Identical species (§4.4, §11): n_i grad mu_i = theta grad n_i + x_i p_ex'(n) grad n, so the
// segregation force F^seg_i = Pi_i^th - grad p_i = -p_ex grad x_i: it vanishes for a uniform composition
// (the identical-species validation runs) but not for a composition gradient. Checked as
// T_ik - dp_i/dn_k = -p_ex (delta_ik - x_i)/n with dp_i/dn_k by finite differences (tolerance 1e-7),
// and n_i theta K^T_i = p_i (the grad ln theta part, 1e-12).
TEST(ClosuresMultiFluidMfmConsistency, SegregationForceOfIdenticalSpecies) {
    const MfmInput base = mixture({2e-3, 2e-3, 2e-3}, {2500, 2500, 2500}, {0.1, 0.05, 0.2}, 0.95);
    const MfmResult r = evaluate(base);
    const double n = r.totalNumberDensity, pex = r.pressure - n * base.granularTemperature;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(r.numberDensity[i] * base.granularTemperature * r.thermalFactor[i], r.partialPressure[i],
                    1e-12 * r.partialPressure[i]);
        const double x = r.numberDensity[i] / n;
        double uniform = 0.0;  // sum_k (T_ik - dp_i/dn_k) n_k: the force for grad n_k ~ n_k
        for (int k = 0; k < 3; ++k) {
            const double h = 1e-5 * base.solidsFraction[k], dn = 2.0 * h / sphereVolume(base.diameter[k]);
            const double dp = (evaluate(perturbed(base, k, h)).partialPressure[i] -
                               evaluate(perturbed(base, k, -h)).partialPressure[i]) /
                              dn;
            const double seg = -pex * ((i == k ? 1.0 : 0.0) - x) / n;
            EXPECT_NEAR(r.thermodynamicForceMatrix(i, k) - dp, seg, 1e-7 * std::abs(dp)) << i << " " << k;
            uniform += (r.thermodynamicForceMatrix(i, k) - dp) * r.numberDensity[k];
        }
        EXPECT_NEAR(uniform, 0.0, 1e-6 * r.partialPressure[i]) << i;
    }
}

// Sum rules (exact identities of §4.2, §8.4, §9; tolerance 1e-12 relative): sum p_i = p_s,
// sum mu_i = mu_s, sum lambda_i = lambda_s (the lambda_i use the M_ji form of lambda_h, lambda_s the
// Q form: two different formulas), sum t_i = 0, K~ symmetric with K~ 1 = 0 (momentum conservation),
// K_ij = -K~_ij > 0 (the Schur K_ij may exceed K(0)_ij: ternary K_23, mfm-closures §12.2), lambda_h >= 0, sum n_i h_i = 0 and the h-system residual.
TEST(ClosuresMultiFluidMfmConsistency, SumRulesAndMomentumConservation) {
    for (const MfmInput& in : {ternary(0.97), quaternary(-1.0), mixture({1.5e-3, 2.5e-3}, {2526, 2526}, {0.2, 0.2}, 0.97)}) {
        for (int sonine : {1, 2}) {
            MfmInput run = in;
            run.options.sonineDiffusion = sonine;
            const MfmResult r = evaluate(run);
            const int N = in.numberOfSpecies;
            EXPECT_NEAR(r.partialPressure.sum(), r.pressure, 1e-12 * r.pressure);
            EXPECT_NEAR(r.partialShearViscosity.sum(), r.shearViscosity, 1e-12 * r.shearViscosity);
            EXPECT_NEAR(r.partialBulkViscosity.sum(), r.bulkViscosity, 1e-12 * r.bulkViscosity);
            EXPECT_GT(r.nonEquipartitionBulkViscosity, 0.0);
            const double tScale = r.thermalForce.cwiseAbs().maxCoeff() + 1e-300;
            EXPECT_NEAR(r.thermalForce.sum(), 0.0, 1e-12 * tScale);
            const double kScale = r.frictionOperator.cwiseAbs().maxCoeff();
            double nh = 0.0, nhScale = 0.0;
            for (int i = 0; i < N; ++i) {
                EXPECT_NEAR(r.frictionOperator.row(i).sum(), 0.0, 1e-12 * kScale) << "row " << i;
                nh += r.numberDensity[i] * r.temperatureCoefficient[i];
                nhScale += std::abs(r.numberDensity[i] * r.temperatureCoefficient[i]);
                double residual = -r.numberDensity[i] * r.compressionWorkExcess[i], scale = std::abs(residual);
                for (int j = 0; j < N; ++j) {
                    EXPECT_NEAR(r.frictionOperator(i, j), r.frictionOperator(j, i), 1e-12 * kScale);
                    if (j != i) {
                        EXPECT_GT(r.friction(i, j), 0.0);
                        const double q = r.energyExchange(i, j) * (r.temperatureCoefficient[j] - r.temperatureCoefficient[i]);
                        residual += q;
                        scale += std::abs(q);
                    }
                }
                EXPECT_NEAR(residual, 0.0, 1e-12 * scale) << "h-system row " << i;
            }
            EXPECT_NEAR(nh, 0.0, 1e-12 * nhScale);
            if (sonine == 1) {
                EXPECT_EQ(r.thermalForce.cwiseAbs().maxCoeff(), 0.0);
                for (int i = 0; i < N; ++i)
                    for (int j = 0; j < N; ++j) {
                        if (i != j) {
                            EXPECT_DOUBLE_EQ(r.friction(i, j), r.frictionFirstApproximation(i, j));
                        }
                    }
            }
        }
    }
}

// Binary closed form of the h-system (§7.2): h_1 = -n_1 n_2 Delta_1/(n Q_12), h_2 = -n_1 h_1/n_2;
// and lambda_h = -(4 pi/3) theta sum_ij M_ji eta_ij n_i n_j sigma_ij^3 g_ij h_i (the defining form,
// the code uses (theta/2) sum Q (h_i - h_j)^2). Tolerance 1e-12.
TEST(ClosuresMultiFluidMfmConsistency, BinaryClosedFormTemperatureCoefficients) {
    const MfmInput in = mixture({1.5e-3, 2.5e-3}, {2526, 1500}, {0.25, 0.1}, 0.9);
    const MfmResult r = evaluate(in);
    const double n1 = r.numberDensity[0], n2 = r.numberDensity[1], n = n1 + n2;
    const double h1 = -n1 * n2 * r.compressionWorkExcess[0] / (n * r.energyExchange(0, 1));
    EXPECT_NEAR(r.temperatureCoefficient[0], h1, 1e-12 * std::abs(h1));
    EXPECT_NEAR(r.temperatureCoefficient[1], -n1 * h1 / n2, 1e-12 * std::abs(n1 * h1 / n2));
    double lamH = 0.0;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            const double mi = r.particleMass[i], mj = r.particleMass[j], sij = 0.5 * (in.diameter[i] + in.diameter[j]);
            lamH += mj / (mi + mj) * 0.5 * (1.0 + in.restitution[i][j]) * r.numberDensity[i] * r.numberDensity[j] *
                    sij * sij * sij * r.contactValue(i, j) * r.temperatureCoefficient[i];
        }
    lamH *= -(4.0 * pi / 3.0) * in.granularTemperature;
    EXPECT_GT(lamH, 0.0);
    EXPECT_NEAR(r.nonEquipartitionBulkViscosity, lamH, 1e-10 * lamH);
}

// Two identical halves (§11): K(0)_12 gives the Enskog self-diffusion D = x_1 x_2 n theta/K(0)_12
// = 3 sqrt(theta'/pi)/(8 n sigma^2 g0 eta) (Chapman & Cowling); the Schur correction K_12/K(0)_12
// = 58/59 (the second-approximation self-diffusion correction, +1.72 %). Tolerance 1e-12.
TEST(ClosuresMultiFluidMfmConsistency, SelfDiffusionOfIdenticalHalves) {
    const double thetaPrime = 0.02, e = 0.9;
    const MfmInput in = mixture({1.5e-3, 1.5e-3}, {2526, 2526}, {0.2, 0.2}, e, thetaPrime);
    const MfmResult r = evaluate(in);
    const double n = r.totalNumberDensity, g0 = r.radialDistribution, sigma = 1.5e-3;
    const double enskog = 3.0 * std::sqrt(thetaPrime / pi) / (8.0 * n * sigma * sigma * g0 * 0.5 * (1.0 + e));
    const double fromK0 = 0.25 * n * in.granularTemperature / r.frictionFirstApproximation(0, 1);
    EXPECT_NEAR(fromK0, enskog, 1e-12 * enskog);
    EXPECT_NEAR(r.friction(0, 1) / r.frictionFirstApproximation(0, 1), 58.0 / 59.0, 1e-12);
}

// Species temperatures: theta_i = theta (1 + h_i div u) only where eps > 1e-4, clipped to [0.2, 5]
// with a count; a species below 1e-10 is dropped and the rest is unchanged.
TEST(ClosuresMultiFluidMfmConsistency, SpeciesTemperaturesAndDroppedSpecies) {
    MfmInput in = mixture({1.5e-3, 2.5e-3}, {2526, 2526}, {0.2, 0.2}, 0.97);
    const MfmResult base = evaluate(in);
    in.velocityDivergence = -3.0;
    MfmResult r = evaluate(in);
    for (int i = 0; i < 2; ++i)
        EXPECT_NEAR(r.speciesTemperature[i], in.granularTemperature * (1.0 - 3.0 * base.temperatureCoefficient[i]),
                    1e-15 * in.granularTemperature);
    EXPECT_NEAR(r.dissipation, base.dissipationRate + 3.0 * base.dissipationDivergenceCoefficient, 1e-12 * r.dissipation);
    in.velocityDivergence = 1e5;  // 1 + h_1 div u > 5, 1 + h_2 div u < 0.2: clipped and counted
    r = evaluate(in);
    EXPECT_EQ(r.clippedSpeciesTemperatures, 2);
    EXPECT_DOUBLE_EQ(r.speciesTemperature[0], 5.0 * in.granularTemperature);
    EXPECT_DOUBLE_EQ(r.speciesTemperature[1], 0.2 * in.granularTemperature);
    // dilute cell: no species temperatures
    MfmInput dilute = mixture({1.5e-3, 2.5e-3}, {2526, 2526}, {4e-5, 4e-5}, 0.97);
    dilute.velocityDivergence = -100.0;
    r = evaluate(dilute);
    EXPECT_EQ(r.speciesTemperature[0], dilute.granularTemperature);
    EXPECT_EQ(r.speciesTemperature[1], dilute.granularTemperature);
    EXPECT_NE(r.temperatureCoefficient[0], 0.0);

    // a third species at 1e-12 (< 1e-10) is dropped: the binary result is unchanged
    MfmInput three = mixture({1.5e-3, 2.5e-3, 3.5e-3}, {2526, 2526, 2526}, {0.2, 0.2, 1e-12}, 0.97);
    three.granularTemperature = mixture({1.5e-3, 2.5e-3}, {2526, 2526}, {0.2, 0.2}, 0.97).granularTemperature;
    r = evaluate(three);
    EXPECT_EQ(r.activeSpecies, 2);
    EXPECT_EQ(r.numberDensity[2], 0.0);
    EXPECT_NEAR(r.pressure, base.pressure, 1e-14 * base.pressure);
    EXPECT_NEAR(r.shearViscosity, base.shearViscosity, 1e-13 * base.shearViscosity);
    EXPECT_NEAR(r.conductivity, base.conductivity, 1e-13 * base.conductivity);
    EXPECT_NEAR(r.friction(0, 1), base.friction(0, 1), 1e-13 * base.friction(0, 1));
    EXPECT_EQ(r.partialPressure[2], 0.0);
    EXPECT_EQ(r.friction(0, 2), 0.0);
    EXPECT_EQ(r.temperatureCoefficient[2], 0.0);
    EXPECT_EQ(r.thermodynamicForceMatrix(2, 2), three.granularTemperature);
    EXPECT_GT(r.excessChemicalPotential[2], r.excessChemicalPotential[1]);  // test-particle mu^ex, larger sphere
    // every species dropped: empty cell
    MfmInput empty = three;
    empty.solidsFraction = {};
    r = evaluate(empty);
    EXPECT_EQ(r.activeSpecies, 0);
    EXPECT_EQ(r.pressure, 0.0);
    EXPECT_EQ(r.contactValue(0, 1), 1.0);
}

// N = 1..8 run (SPD solves succeed, sum rules hold); N = 9 is refused.
TEST(ClosuresMultiFluidMfmConsistency, EightSpeciesAndNoMore) {
    std::vector<double> d, rho, eps;
    for (int i = 0; i < maxSpecies; ++i) {
        d.push_back(1e-3 * (1.0 + 0.3 * i));
        rho.push_back(1500.0 + 300.0 * i);
        eps.push_back(0.06 - 0.005 * i);
    }
    const MfmResult r = evaluate(mixture(d, rho, eps, -1.0));
    EXPECT_EQ(r.activeSpecies, 8);
    EXPECT_NEAR(r.partialPressure.sum(), r.pressure, 1e-12 * r.pressure);
    EXPECT_NEAR(r.partialBulkViscosity.sum(), r.bulkViscosity, 1e-12 * r.bulkViscosity);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(r.frictionOperator.row(i).sum(), 0.0, 1e-11 * r.frictionOperator.cwiseAbs().maxCoeff());
    MfmInput in = mixture(d, rho, eps, 0.9);
    in.numberOfSpecies = 9;
    MfmResult out;
    try {
        multiFluidClosures(in, out);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("multiFluid::multiFluidClosures: numberOfSpecies = 9 is outside [1, 8]"));
    }
}

TEST(ClosuresMultiFluidMfmConsistency, RejectsBadInput) {
    const MfmInput good = mixture({1.5e-3, 2.5e-3}, {2526, 2526}, {0.2, 0.2}, 0.97);
    MfmResult r;
    auto expectMessage = [&r](const MfmInput& in, const char* text) {
        try {
            multiFluidClosures(in, r);
            ADD_FAILURE() << "no throw for " << text;
        } catch (const ClosureError& e) {
            EXPECT_THAT(e.what(), HasSubstr(text));
        }
    };
    MfmInput in = good;
    in.diameter[1] = -1e-3;
    expectMessage(in, "diameter[1] = -0.001 is outside (0, inf)");
    in = good;
    in.density[0] = 0.0;
    expectMessage(in, "density[0] = 0 is outside (0, inf)");
    in = good;
    in.solidsFraction[0] = 0.45;
    expectMessage(in, "solidsFraction (sum over species) = 0.65 is outside [0, maxPacking = 0.6)");
    in = good;
    in.solidsFraction[1] = -0.1;
    expectMessage(in, "solidsFraction[1] = -0.1 is outside [0, 1)");
    in = good;
    in.granularTemperature = 0.0;
    expectMessage(in, "granularTemperature = 0 is outside (0, inf)");
    in = good;
    in.restitution[0][1] = 0.9;
    expectMessage(in, "(e_ij must be symmetric)");
    in = good;
    in.restitution[1][1] = 1.2;
    expectMessage(in, "restitution[1][1] = 1.2 is outside [0, 1]");
    in = good;
    in.options.sonineDiffusion = 3;
    expectMessage(in, "options.sonineDiffusion = 3 is outside {1, 2}");
    in = good;
    in.maxPacking = 1.0;
    expectMessage(in, "maxPacking = 1 is outside (0, 1)");
    in = good;
    in.numberOfSpecies = 0;
    expectMessage(in, "numberOfSpecies = 0 is outside [1, 8]");
}
