// Heights, segregation indices and granular temperature of synthetic DEM snapshots with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/analysis/quantities/GranularTemperature.h"
#include "denseBed/analysis/quantities/Heights.h"
#include "denseBed/closures/core/Constants.h"

using namespace denseBed::analysis;
using namespace denseBed::analysis::quantities;
using denseBed::analysis::readers::ParticleSnapshot;

namespace {

// Adds n particles of `type` with heights evenly spread over [lo, hi) (exact mean (lo + hi)/2).
void addLayer(ParticleSnapshot& s, int type, std::size_t n, double lo, double hi, double radius = -1.0) {
    for (std::size_t k = 0; k < n; ++k) {
        s.type.push_back(type);
        s.x.push_back(0.01 * static_cast<double>(k % 10));
        s.y.push_back(0.0);
        s.z.push_back(lo + (hi - lo) * (static_cast<double>(k) + 0.5) / static_cast<double>(n));
        if (radius > 0) s.radius.push_back(radius);
    }
}

ParticleSnapshot emptyBed() {
    ParticleSnapshot s;
    s.box = {{{0.0, 0.15}, {0.0, 0.015}, {0.0, 1.0}}};
    return s;
}

}  // namespace

TEST(Heights, PerSpeciesAndOverall) {
    ParticleSnapshot s = emptyBed();
    addLayer(s, 1, 100, 0.0, 0.2);
    addLayer(s, 2, 300, 0.2, 0.4);
    HeightCalculator calc;
    SnapshotHeights h = calc.compute(s);
    EXPECT_NEAR(h.of(1).meanHeight, 0.1, 1e-12);
    EXPECT_NEAR(h.of(2).meanHeight, 0.3, 1e-12);
    EXPECT_NEAR(h.meanHeight, 0.25, 1e-12);
    EXPECT_EQ(h.of(2).count, 300u);
    EXPECT_THROW(h.of(3), AnalysisError);
}

TEST(Heights, BottomAndBelowBottom) {
    ParticleSnapshot s = emptyBed();
    s.box[2] = {0.1, 1.0};
    addLayer(s, 1, 10, 0.1, 0.3);
    HeightCalculator calc;
    EXPECT_NEAR(calc.compute(s).meanHeight, 0.1, 1e-12);  // from the box bottom
    HeightOptions o;
    o.bottomFromBox = false;
    o.bottom = 0.0;
    EXPECT_NEAR(HeightCalculator(o).compute(s).meanHeight, 0.2, 1e-12);
    s.z[0] = 0.05;  // 5 cm below the box bottom
    EXPECT_THROW(calc.compute(s), AnalysisError);
}

TEST(BinarySegregation, PerfectlySegregatedBedGivesOne) {
    // 1.5/2.5 mm, 25 % small by volume: N_s/N_l = (1/3)(2.5/1.5)^3 = 125/81; small layer on top,
    // layer thicknesses proportional to the volume fractions (equal packing, models.md §6.2).
    ParticleSnapshot s = emptyBed();
    const double H = 0.15;
    addLayer(s, 2, 8100, 0.0, 0.75 * H, 1.25e-3);
    addLayer(s, 1, 12500, 0.75 * H, H, 0.75e-3);
    HeightCalculator calc;
    auto h = calc.compute(s);
    auto b = binarySegregation(h, {1}, {2});
    EXPECT_NEAR(b.xSmall, 0.25, 1e-12);
    EXPECT_NEAR(b.s, 1.0, 1e-9);
    // Inverted layers: s < 0.
    ParticleSnapshot inv = emptyBed();
    addLayer(inv, 1, 12500, 0.0, 0.25 * H, 0.75e-3);
    addLayer(inv, 2, 8100, 0.25 * H, H, 1.25e-3);
    EXPECT_LT(binarySegregation(calc.compute(inv), {1}, {2}).s, -0.5);
}

TEST(BinarySegregation, RandomMixtureBelowTwoPercent) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 0.15);
    std::bernoulli_distribution small(0.5);
    ParticleSnapshot s = emptyBed();
    for (int i = 0; i < 100000; ++i) {
        const bool isSmall = small(rng);
        s.type.push_back(isSmall ? 1 : 2);
        s.x.push_back(0.0);
        s.y.push_back(0.0);
        s.z.push_back(u(rng));
        s.radius.push_back(isSmall ? 0.75e-3 : 1.25e-3);
    }
    HeightCalculator calc;
    auto b = binarySegregation(calc.compute(s), {1}, {2}, 0.5);
    EXPECT_LT(std::abs(b.s), 0.02);
}

TEST(TernarySegregation, LayeredBedsGiveKnownIndices) {
    // Equal thirds by volume (no radius: volume = count). Large [0, 0.1], medium [0.1, 0.2], small
    // [0.2, 0.3]: S_A = 0.25/0.1 = 2.5 = S_max,A, S_B = 0.2/0.05 = 4 = S_max,B -> s_A = s_B = 1.
    ParticleSnapshot mixed = emptyBed();
    for (int t : {1, 2, 3}) addLayer(mixed, t, 3000, 0.0, 0.3);
    ParticleSnapshot layered = emptyBed();
    addLayer(layered, 3, 3000, 0.0, 0.1);
    addLayer(layered, 2, 3000, 0.1, 0.2);
    addLayer(layered, 1, 3000, 0.2, 0.3);
    HeightCalculator calc;
    auto h0 = calc.compute(mixed);
    auto t = ternarySegregation(calc.compute(layered), h0, 1, 2, 3);
    EXPECT_NEAR(t.x.small, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(t.sA, 1.0, 1e-9);
    EXPECT_NEAR(t.sB, 1.0, 1e-9);
    // eta = <h_p>/0.15 - 1 (Eq. 6.15).
    EXPECT_NEAR(t.etaSmall, 0.25 / 0.15 - 1.0, 1e-9);
    EXPECT_NEAR(t.etaMedium, 0.0, 1e-9);
    EXPECT_NEAR(t.etaLarge, 0.05 / 0.15 - 1.0, 1e-9);

    // Small and medium mixed on top [0.1, 0.3], large below: S_A = 0.2/0.125 = 1.6 -> s_A = 0.4;
    // S_B = 0.2/0.05 = 4 -> s_B = 1; eta_s = eta_m = 1/3, eta_l = -2/3.
    ParticleSnapshot two = emptyBed();
    addLayer(two, 3, 3000, 0.0, 0.1);
    addLayer(two, 1, 3000, 0.1, 0.3);
    addLayer(two, 2, 3000, 0.1, 0.3);
    auto t2 = ternarySegregation(calc.compute(two), h0, 1, 2, 3);
    EXPECT_NEAR(t2.sA, 0.4, 1e-9);
    EXPECT_NEAR(t2.sB, 1.0, 1e-9);
    EXPECT_NEAR(t2.etaSmall, 1.0 / 3.0, 1e-9);
    EXPECT_NEAR(t2.etaMedium, 1.0 / 3.0, 1e-9);
    EXPECT_NEAR(t2.etaLarge, -2.0 / 3.0, 1e-9);
    // The mixed bed itself: all zero.
    auto t0 = ternarySegregation(h0, h0, 1, 2, 3);
    EXPECT_NEAR(t0.sA, 0.0, 1e-9);
    EXPECT_NEAR(t0.sB, 0.0, 1e-9);
    EXPECT_NEAR(t0.etaLarge, 0.0, 1e-9);
}

TEST(SegregationRate, SlopeThroughTheClosures) {
    std::vector<double> t{0, 1, 2, 3, 4}, s{0.0, 0.005, 0.010, 0.015, 0.020};
    EXPECT_NEAR(denseBed::closures::segregation::segregationRate(t, s, 0.0, 4.0), 0.005, 1e-12);
}

// ---- granular temperature ------------------------------------------------------------------------

namespace {

void addMoving(ParticleSnapshot& s, int type, double x, double vx, double vy = 0.0, double vz = 0.0) {
    s.type.push_back(type);
    s.x.push_back(x);
    s.y.push_back(0.0075);
    s.z.push_back(0.5);
    s.vx.push_back(vx);
    s.vy.push_back(vy);
    s.vz.push_back(vz);
    s.radius.push_back(1e-3);
}

}  // namespace

TEST(GranularTemperature, LocalAndGlobalKnownValues) {
    // Two cells along x. Cell 0: mean velocity V0 = 1, species 1 at V0 +- u, species 2 at V0.
    // Cell 1: V1 = 3 likewise. Local: theta_1 = u^2/3, theta_2 = 0. Global: the bed mean 2, so the
    // bulk part ((V1 - V0)/2)^2/3 adds to both.
    ParticleSnapshot s = emptyBed();
    const double u = 0.3;
    for (double V : {1.0, 3.0}) {
        const double x = V < 2 ? 0.03 : 0.12;
        addMoving(s, 1, x, V + u);
        addMoving(s, 1, x, V - u);
        addMoving(s, 2, x, V);
        addMoving(s, 2, x, V);
    }
    TemperatureOptions o;
    o.cells = {2, 1, 1};
    o.density = 2500.0;
    auto T = granularTemperature(s, o);
    const double m = 2500.0 * denseBed::closures::sphereVolume(2e-3);
    EXPECT_NEAR(T.species[1].localM2s2, u * u / 3.0, 1e-12);
    EXPECT_NEAR(T.species[1].localJ, m * u * u / 3.0, 1e-18);
    EXPECT_NEAR(T.species[2].localM2s2, 0.0, 1e-12);
    EXPECT_NEAR(T.species[1].globalM2s2, (u * u + 1.0) / 3.0, 1e-12);
    EXPECT_NEAR(T.species[2].globalM2s2, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(T.species[2].globalJ, m / 3.0, 1e-15);
    EXPECT_EQ(T.species[1].cellsUsed, 2u);
}

TEST(GranularTemperature, CellMeanVelocityUsesAllParticles) {
    // One particle of each species in one cell, equal masses: v_k = u/2 (Eq. 2.43 over all types),
    // so each has theta = (u/2)^2/3 although each species alone would have none.
    ParticleSnapshot s = emptyBed();
    addMoving(s, 1, 0.05, 0.0, 0.0, 0.8);
    addMoving(s, 2, 0.05, 0.0, 0.0, 0.0);
    auto T = granularTemperature(s, TemperatureOptions{});
    EXPECT_NEAR(T.species[1].localM2s2, 0.16 / 3.0, 1e-12);
    EXPECT_NEAR(T.species[2].localM2s2, 0.16 / 3.0, 1e-12);
}

TEST(GranularTemperature, NeedsVelocities) {
    ParticleSnapshot s = emptyBed();
    addLayer(s, 1, 3, 0.0, 0.1, 1e-3);
    EXPECT_THROW(granularTemperature(s, TemperatureOptions{}), AnalysisError);
}
