// Segregation algebra (models.md §6.1-6.4) on particle beds built here with a known answer:
// perfectly mixed (s = 0), two (three) fully separated layers of equal packing (s = 1, S = S_max),
// layer inversion (s < 0, value derived by hand), the height index and least-squares slopes.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <string>
#include <vector>

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/segregation/SegregationIndex.h"

using namespace denseBed::closures::segregation;
using denseBed::ClosureError;
using ::testing::HasSubstr;

namespace {

constexpr double H = 0.2;  // bed height [m]

double sphereVolume(double d) { return 3.14159265358979323846 * d * d * d / 6.0; }

// A species occupying [bottom, top] of the bed with a uniform (equal-packing) density: n particles
// at the midpoints of n equal sub-intervals. Appends heights and volumes.
struct Particles {
    std::vector<double> h, v;
    void layer(double bottom, double top, int n, double volume) {
        for (int i = 0; i < n; ++i) {
            h.push_back(bottom + (top - bottom) * (i + 0.5) / n);
            v.push_back(volume);
        }
    }
    double mean() const { return averageHeight(h); }
};

// Particle count for volume fraction x of a bed of total solids volume vTotal.
int count(double x, double vTotal, double volume) { return static_cast<int>(std::lround(x * vTotal / volume)); }

std::string messageOf(void (*f)()) {
    try {
        f();
    } catch (const ClosureError& e) {
        return e.what();
    }
    return "no throw";
}

}  // namespace

// ---- averages --------------------------------------------------------------------------------------

TEST(SegregationAverages, NumberAndWeightedMeans) {
    EXPECT_DOUBLE_EQ(averageHeight({0.01, 0.02, 0.06}), 0.03);
    // Eq. 2.39: cell solids fractions as weights, cell-centre heights.
    EXPECT_DOUBLE_EQ(weightedAverageHeight({0.005, 0.015, 0.025}, {0.6, 0.6, 0.0}), 0.01);
    EXPECT_DOUBLE_EQ(weightedAverageHeight({0.1, 0.3}, {1.0, 3.0}), 0.25);
    EXPECT_DOUBLE_EQ(lumpedAverageHeight(0.65, 0.3, 0.25, 0.5), 0.4);
    EXPECT_DOUBLE_EQ(lumpedAverageHeight(0.1, 1.0, 0.3, 1.0), 0.2);  // equal volumes: plain mean
}

// ---- binary index ------------------------------------------------------------------------------------

TEST(SegregationBinary, MaxRatioFromTwoEqualPackingLayers) {
    // S_max = (2 - x)/(1 - x) (models.md §6.2), checked against layers built explicitly.
    const double dS = 1.5e-3, dL = 2.5e-3, vTotal = 1e-4;
    for (double x : {0.1, 0.25, 0.5, 0.75}) {
        Particles small, large;
        small.layer((1.0 - x) * H, H, count(x, vTotal, sphereVolume(dS)), sphereVolume(dS));
        large.layer(0.0, (1.0 - x) * H, count(1.0 - x, vTotal, sphereVolume(dL)), sphereVolume(dL));
        EXPECT_NEAR(small.mean(), H * (1.0 - x / 2.0), 1e-12);
        EXPECT_NEAR(large.mean(), H * (1.0 - x) / 2.0, 1e-12);
        EXPECT_NEAR(small.mean() / large.mean(), binaryMaxSegregationRatio(x), 1e-10);
        EXPECT_NEAR(binarySegregationIndex(small.mean(), large.mean(), x), 1.0, 1e-10) << "x = " << x;
    }
    EXPECT_DOUBLE_EQ(binaryMaxSegregationRatio(0.5), 3.0);
}

TEST(SegregationBinary, MixedBedGivesZero) {
    Particles small, large;
    small.layer(0.0, H, 1234, sphereVolume(1.5e-3));
    large.layer(0.0, H, 321, sphereVolume(2.5e-3));
    EXPECT_NEAR(binarySegregationIndex(small.mean(), large.mean(), 0.3), 0.0, 1e-12);
}

TEST(SegregationBinary, LayerInversionIsNegative) {
    // Small at the bottom [0, xH], large on top: S = x/(1 + x), s = -(1 - x)/(1 + x) (by hand).
    const double x = 0.3;
    Particles small, large;
    small.layer(0.0, x * H, 300, 1.0);
    large.layer(x * H, H, 700, 1.0);
    const double s = binarySegregationIndex(small.mean(), large.mean(), x);
    EXPECT_LT(s, 0.0);
    EXPECT_NEAR(s, -(1.0 - x) / (1.0 + x), 1e-12);
}

// ---- ternary indices and height index ----------------------------------------------------------

namespace {
struct TernaryBed {
    Particles s, m, l;
};
// Volume fractions 0.2/0.3/0.5 of 1.5/2.5/3.5 mm spheres; separated = small on top, large below.
TernaryBed ternaryBed(bool separated) {
    const double xs = 0.2, xm = 0.3, vTotal = 2e-4;
    const double vs = sphereVolume(1.5e-3), vm = sphereVolume(2.5e-3), vl = sphereVolume(3.5e-3);
    // Particle counts chosen so the species volumes are exactly in the ratio 2:3:5.
    const int nl = count(0.5, vTotal, vl);
    const double vl_total = nl * vl;
    const int ns = count(xs / 0.5, vl_total, vs), nm = count(xm / 0.5, vl_total, vm);
    TernaryBed b;
    if (separated) {
        b.s.layer(0.8 * H, H, ns, vs);
        b.m.layer(0.5 * H, 0.8 * H, nm, vm);
        b.l.layer(0.0, 0.5 * H, nl, vl);
    } else {
        b.s.layer(0.0, H, ns, vs);
        b.m.layer(0.0, H, nm, vm);
        b.l.layer(0.0, H, nl, vl);
    }
    return b;
}
// Volume-weighted mean of two species taken together (the lumped class of models.md §6.3).
double lumped(const Particles& a, const Particles& b) {
    std::vector<double> h = a.h, v = a.v;
    h.insert(h.end(), b.h.begin(), b.h.end());
    v.insert(v.end(), b.v.begin(), b.v.end());
    return weightedAverageHeight(h, v);
}
}  // namespace

TEST(SegregationTernary, ZeroWhenMixed) {
    const TernaryBed b = ternaryBed(false);
    EXPECT_NEAR(ternarySegregationIndexA(b.s.mean(), lumped(b.m, b.l), 0.2), 0.0, 1e-12);
    EXPECT_NEAR(ternarySegregationIndexB(lumped(b.s, b.m), b.l.mean(), 0.5), 0.0, 1e-12);
}

TEST(SegregationTernary, OneWhenFullySeparated) {
    const TernaryBed b = ternaryBed(true);
    // The lumped means from the particle volumes equal the species means combined by volume.
    const double vm = b.m.v.size() * b.m.v[0], vl = b.l.v.size() * b.l.v[0], vs = b.s.v.size() * b.s.v[0];
    ASSERT_NEAR(vs / (vs + vm + vl), 0.2, 2e-3);
    ASSERT_NEAR(vl / (vs + vm + vl), 0.5, 2e-3);
    EXPECT_NEAR(lumped(b.m, b.l), lumpedAverageHeight(b.m.mean(), vm, b.l.mean(), vl), 1e-12);
    const double xs = vs / (vs + vm + vl);
    EXPECT_NEAR(b.s.mean() / lumped(b.m, b.l), ternaryMaxSegregationRatioA(xs), 1e-2);
    EXPECT_NEAR(ternarySegregationIndexA(b.s.mean(), lumped(b.m, b.l), 0.2), 1.0, 1e-2);
    EXPECT_NEAR(ternarySegregationIndexB(lumped(b.s, b.m), b.l.mean(), 0.5), 1.0, 1e-2);
    // With the exact fractions of the bed built (counts are rounded), the index is exactly 1.
    // Layer boundaries are at the nominal fractions, so use the nominal ones with nominal means.
    EXPECT_NEAR(ternarySegregationIndexA(0.9 * H, lumpedAverageHeight(0.65 * H, 0.3, 0.25 * H, 0.5), 0.2), 1.0, 1e-12);
    EXPECT_NEAR(ternarySegregationIndexB(lumpedAverageHeight(0.9 * H, 0.2, 0.65 * H, 0.3), 0.25 * H, 0.5), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(ternaryMaxSegregationRatioA(0.2), 2.25);
    EXPECT_DOUBLE_EQ(ternaryMaxSegregationRatioB(0.5), 3.0);
    // A number (not volume) average of the lumped class would be wrong for unequal sizes.
    std::vector<double> hml = b.m.h;
    hml.insert(hml.end(), b.l.h.begin(), b.l.h.end());
    EXPECT_GT(std::fabs(ternarySegregationIndexA(b.s.mean(), averageHeight(hml), 0.2) - 1.0), 0.05);
}

TEST(SegregationHeightIndex, ZeroForMixedBedAtStartAndSignsAfterSeparation) {
    const TernaryBed mixed = ternaryBed(false), sep = ternaryBed(true);
    const TernaryComposition x{0.2, 0.3, 0.5};
    const double h0s = mixed.s.mean(), h0m = mixed.m.mean(), h0l = mixed.l.mean();
    for (double hp : {h0s, h0m, h0l}) EXPECT_NEAR(heightIndex(hp, x, h0s, h0m, h0l), 0.0, 1e-12);
    // Separated: eta_s = 0.9H/(H/2) - 1 = 0.8, eta_m = 0.3, eta_l = -0.5 (Fig 6.19 spans -0.4..0.8).
    EXPECT_NEAR(heightIndex(sep.s.mean(), x, h0s, h0m, h0l), 0.8, 1e-12);
    EXPECT_NEAR(heightIndex(sep.m.mean(), x, h0s, h0m, h0l), 0.3, 1e-12);
    EXPECT_NEAR(heightIndex(sep.l.mean(), x, h0s, h0m, h0l), -0.5, 1e-12);
    EXPECT_NEAR(initialMeanHeight(x, 0.1, 0.2, 0.3), 0.02 + 0.06 + 0.15, 1e-15);
    EXPECT_NEAR(heightIndex(0.46, 0.23), 1.0, 1e-15);
}

// ---- segregation rate --------------------------------------------------------------------------------

TEST(SegregationRate, RecoversAKnownSlope) {
    std::vector<double> t, s;
    for (int i = 0; i <= 120; ++i) {  // 0..60 s every 0.5 s, rising until 30 s, then a plateau
        t.push_back(0.5 * i);
        s.push_back(t.back() <= 30.0 ? 0.02 + 0.0035 * t.back() : 0.02 + 0.0035 * 30.0);
    }
    EXPECT_NEAR(segregationRate(t, s, 0.0, 30.0), 0.0035, 1e-14);
    EXPECT_NEAR(segregationRate(t, s, 35.0, 60.0), 0.0, 1e-14);
    EXPECT_NEAR(segregationRate(t.data(), s.data(), t.size(), 10.0, 20.0), 0.0035, 1e-14);
    // By hand: (0,0), (1,1), (2,3) -> slope 1.5.
    EXPECT_NEAR(segregationRate({0.0, 1.0, 2.0}, {0.0, 1.0, 3.0}), 1.5, 1e-14);
    // Far from the origin (centred sums keep it exact).
    EXPECT_NEAR(segregationRate({1e6, 1e6 + 1, 1e6 + 2}, {5.0, 7.0, 9.0}), 2.0, 1e-9);
}

// ---- errors --------------------------------------------------------------------------------------------

TEST(SegregationErrors, MessagesNameArgumentAndRange) {
    EXPECT_THAT(messageOf([] { binarySegregationIndex(0.1, 0.1, 1.2); }),
                HasSubstr("segregation::binarySegregationIndex: xSmall = 1.2 is outside (0, 1)"));
    EXPECT_THAT(messageOf([] { binarySegregationIndex(0.1, 0.1, 0.0); }), HasSubstr("xSmall = 0 is outside (0, 1)"));
    EXPECT_THAT(messageOf([] { binaryMaxSegregationRatio(1.0); }), HasSubstr("xSmall = 1 is outside (0, 1)"));
    EXPECT_THAT(messageOf([] { binarySegregationIndex(0.1, 0.0, 0.5); }),
                HasSubstr("meanHeightLarge = 0 is outside (0, inf)"));
    EXPECT_THAT(messageOf([] { binarySegregationIndex(-0.1, 0.1, 0.5); }),
                HasSubstr("meanHeightSmall = -0.1 is outside (0, inf)"));
    EXPECT_THAT(messageOf([] { ternarySegregationIndexB(0.1, 0.1, 1.0); }), HasSubstr("xLarge = 1 is outside (0, 1)"));
    EXPECT_THAT(messageOf([] { ternarySegregationIndexA(0.1, 0.0, 0.3); }),
                HasSubstr("meanHeightMediumLarge = 0 is outside (0, inf)"));
    EXPECT_THAT(messageOf([] { averageHeight({0.1, 0.2, -0.1}); }), HasSubstr("heights[2] = -0.1 is outside [0, inf)"));
    EXPECT_THAT(messageOf([] { averageHeight(std::vector<double>{}); }), HasSubstr("heights has 0 entries"));
    EXPECT_THAT(messageOf([] { weightedAverageHeight({0.1, 0.2}, {1.0}); }),
                HasSubstr("heights has 2 entries but weights has 1"));
    EXPECT_THAT(messageOf([] { weightedAverageHeight({0.1, 0.2}, {1.0, -1.0}); }),
                HasSubstr("weights[1] = -1 is outside [0, inf)"));
    EXPECT_THAT(messageOf([] { weightedAverageHeight({0.1, 0.2}, {0.0, 0.0}); }),
                HasSubstr("sum of weights = 0 is outside (0, inf)"));
    EXPECT_THAT(messageOf([] { segregationRate({0.0, 1.0}, {0.0}); }), HasSubstr("times has 2 entries but indices has 1"));
    EXPECT_THAT(messageOf([] { segregationRate({0.0, 1.0, 2.0}, {0.0, 1.0, 2.0}, 0.5, 1.5); }),
                HasSubstr("1 sample(s) in the window"));
    EXPECT_THAT(messageOf([] { segregationRate({1.0, 1.0}, {0.0, 1.0}); }), HasSubstr("same time"));
    EXPECT_THAT(messageOf([] { segregationRate({0.0, 1.0}, {0.0, 1.0}, 2.0, 1.0); }),
                HasSubstr("windowEnd = 1 is outside [windowBegin = 2, inf)"));
    EXPECT_THAT(messageOf([] { heightIndex(0.1, TernaryComposition{0.2, 0.3, 0.4}, 0.1, 0.1, 0.1); }),
                HasSubstr("x.small + x.medium + x.large = 0.9 is outside"));
    EXPECT_THAT(messageOf([] { heightIndex(0.1, 0.0); }), HasSubstr("initialMeanHeightAll = 0 is outside (0, inf)"));
}
