// Bubble detection on synthetic void-fraction fields and the pressure-drop spectrum.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "TestFoam.h"
#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/analysis/quantities/Bubbles.h"
#include "denseBed/analysis/quantities/Spectrum.h"
#include "denseBed/closures/core/Constants.h"

using namespace denseBed::analysis;
using namespace denseBed::analysis::quantities;
using denseBed::analysis::readers::Grid2D;
using denseBed::closures::pi;

namespace {

// eps = 0.8 - k (r - R), clipped to [0.4, 1]: the 0.8 contour is the circle r = R.
std::vector<double> rampDisc(const Grid2D& g, double cx, double cy, double R, double k = 100.0) {
    std::vector<double> e(g.size());
    for (int j = 0; j < g.ny(); ++j)
        for (int i = 0; i < g.nx(); ++i) {
            const double r = std::hypot(g.xc(i) - cx, g.yc(j) - cy);
            e[static_cast<std::size_t>(i + g.nx() * j)] = std::clamp(0.8 - k * (r - R), 0.4, 1.0);
        }
    return e;
}

}  // namespace

TEST(Bubbles, CircularVoidAreaAndEquivalentDiameter) {
    const Grid2D g = Grid2D::uniform(200, 200, 0.0, 0.2, 0.0, 0.2);  // 1 mm cells
    const double R = 0.03;
    BubbleField f = detectBubbles(g, rampDisc(g, 0.1, 0.09, R), BubbleOptions{});
    ASSERT_EQ(f.bubbles.size(), 1u);
    const Bubble& b = f.bubbles[0];
    EXPECT_NEAR(b.area, pi * R * R, 0.01 * pi * R * R);             // issue: within 1 %
    EXPECT_NEAR(b.equivalentDiameter, 2 * R, 0.005 * 2 * R);         // issue: within 0.5 %
    EXPECT_NEAR(b.area, pi * R * R, 1e-3 * pi * R * R);              // in fact within 0.1 %
    EXPECT_NEAR(b.centroidX, 0.1, 1e-5);
    EXPECT_NEAR(b.centroidY, 0.09, 1e-5);
    EXPECT_NEAR(b.perimeter, 2 * pi * R, 0.01 * 2 * pi * R);
    EXPECT_NEAR(b.cellArea, pi * R * R, 0.01 * pi * R * R);
}

TEST(Bubbles, SharpDiscOnAGradedGrid) {
    // A step field (eps 1 inside, 0.4 outside by cell centre) on a grid graded in y: the contour sits
    // 1/3 of the way to the outside centre, so the area is slightly low, still within 1 %.
    Grid2D g = Grid2D::uniform(240, 10, 0.0, 0.24, 0.0, 1.0);
    g.yEdges.clear();
    for (int j = 0; j <= 260; ++j) g.yEdges.push_back(0.26 * std::pow(j / 260.0, 1.2));
    const double R = 0.06;
    std::vector<double> e(g.size());
    for (int j = 0; j < g.ny(); ++j)
        for (int i = 0; i < g.nx(); ++i) e[static_cast<std::size_t>(i + g.nx() * j)] = std::hypot(g.xc(i) - 0.12, g.yc(j) - 0.13) < R ? 1.0 : 0.4;
    BubbleField f = detectBubbles(g, e, BubbleOptions{});
    ASSERT_EQ(f.bubbles.size(), 1u);
    EXPECT_NEAR(f.bubbles[0].area, pi * R * R, 0.01 * pi * R * R);
    EXPECT_NEAR(f.bubbles[0].cellArea, pi * R * R, 0.01 * pi * R * R);
}

TEST(Bubbles, TwoBubblesAndAHalfDiscAtTheWall) {
    const Grid2D g = Grid2D::uniform(200, 300, 0.0, 0.2, 0.0, 0.3);
    auto e1 = rampDisc(g, 0.05, 0.2, 0.02);
    auto e2 = rampDisc(g, 0.14, 0.0, 0.03);  // centred on the bottom wall: a half disc
    for (std::size_t k = 0; k < e1.size(); ++k) e1[k] = std::max(e1[k], e2[k]);
    BubbleOptions o;
    o.orificeCells = orificeCells(g, 0.135, 0.145);
    BubbleField f = detectBubbles(g, e1, o);
    ASSERT_EQ(f.bubbles.size(), 2u);
    const Bubble& top = f.bubbles[0].centroidY > f.bubbles[1].centroidY ? f.bubbles[0] : f.bubbles[1];
    const Bubble& wall = &top == &f.bubbles[0] ? f.bubbles[1] : f.bubbles[0];
    EXPECT_NEAR(top.area, pi * 0.02 * 0.02, 0.01 * pi * 0.02 * 0.02);
    EXPECT_FALSE(top.touchesOrifice);
    EXPECT_NEAR(wall.area, 0.5 * pi * 0.03 * 0.03, 0.01 * 0.5 * pi * 0.03 * 0.03);
    EXPECT_NEAR(wall.centroidY, 4 * 0.03 / (3 * pi), 2e-4);  // half-disc centroid 4R/(3 pi)
    EXPECT_TRUE(wall.touchesOrifice);
}

TEST(Bubbles, MeanNormalPressureGradient) {
    const Grid2D g = Grid2D::uniform(200, 200, 0.0, 0.2, 0.0, 0.2);
    const double R = 0.03, G = 5000.0;
    auto e = rampDisc(g, 0.1, 0.1, R);
    std::vector<double> pRadial(g.size()), pHydro(g.size());
    for (int j = 0; j < g.ny(); ++j)
        for (int i = 0; i < g.nx(); ++i) {
            const std::size_t k = static_cast<std::size_t>(i + g.nx() * j);
            pRadial[k] = 1e5 - G * std::hypot(g.xc(i) - 0.1, g.yc(j) - 0.1);  // dP/dn = -G on the circle
            pHydro[k] = 1e5 - G * g.yc(j);                                      // averages to 0 over a circle
        }
    auto fr = detectBubbles(g, e, BubbleOptions{}, &pRadial);
    EXPECT_NEAR(fr.bubbles[0].meanNormalPressureGradient, -G, 0.01 * G);
    auto fh = detectBubbles(g, e, BubbleOptions{}, &pHydro);
    EXPECT_NEAR(fh.bubbles[0].meanNormalPressureGradient, 0.0, 1e-3 * G);
}

TEST(Bubbles, DetachmentWhenTheContourLeavesTheOrifice) {
    // A jet (half disc r = 8 mm) always at the orifice, and a bubble R = 30 mm rising 10 mm per 20 ms
    // from centre 20 mm: its bottom clears the jet (by 2 mm) in frame 2, t = 0.04 s.
    const Grid2D g = Grid2D::uniform(200, 300, 0.0, 0.2, 0.0, 0.3);
    BubbleOptions o;
    o.orificeCells = orificeCells(g, 0.095, 0.105);
    DetachmentTracker tracker;
    for (int k = 0; k < 8; ++k) {
        auto e = rampDisc(g, 0.1, 0.02 + 0.01 * k, 0.03, 1000.0);
        auto jet = rampDisc(g, 0.1, 0.0, 0.008, 1000.0);
        for (std::size_t c = 0; c < e.size(); ++c) e[c] = std::max(e[c], jet[c]);
        tracker.add(0.02 * k, detectBubbles(g, e, o));
    }
    ASSERT_EQ(tracker.detachments().size(), 1u);
    const Detachment& d = tracker.detachments()[0];
    EXPECT_DOUBLE_EQ(d.time, 0.04);
    EXPECT_DOUBLE_EQ(d.previousTime, 0.02);
    EXPECT_NEAR(d.bubble.equivalentDiameter, 0.06, 0.005 * 0.06);
}

TEST(Bubbles, InconsistentInput) {
    const Grid2D g = Grid2D::uniform(10, 10, 0.0, 1.0, 0.0, 1.0);
    EXPECT_THROW(detectBubbles(g, std::vector<double>(99, 0.5), BubbleOptions{}), AnalysisError);
    EXPECT_THROW(orificeCells(g, 2.0, 3.0), AnalysisError);
}

TEST(Bubbles, FromAnOpenFoamCase) {
    // Binary alpha field on a binary box mesh, mapped through the mesh grid.
    const std::string dir = test::writeBoxMesh("bubbleCase", 100, 100, 0.1, 0.1, 0.005, true);
    auto mesh = readers::readFoamMesh(dir);
    auto mg = readers::pseudo2DGrid(mesh, 0, 1, dir);
    auto e = rampDisc(mg.grid, 0.05, 0.05, 0.02);
    const std::string path = test::writeFile("bubbleCase/0.05/alpha.air", test::scalarFieldText(e, true));
    auto field = readers::readFoamScalarField(path).forCells(mesh.nCells(), path);
    auto f = detectBubbles(mg.grid, mg.toGrid(field), BubbleOptions{});
    ASSERT_EQ(f.bubbles.size(), 1u);
    EXPECT_NEAR(f.bubbles[0].area, pi * 4e-4, 0.01 * pi * 4e-4);
    EXPECT_DOUBLE_EQ(readers::foamTimeOfField(path), 0.05);
}

// ---- spectrum --------------------------------------------------------------------------------------

TEST(Spectrum, KnownSineOnABin) {
    const double dt = 1e-3, f0 = 2.5, A = 3.0;
    std::vector<double> x(4000);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double t = static_cast<double>(i) * dt;
        x[i] = 100.0 + A * std::sin(2 * pi * f0 * t) + 0.5 * std::sin(2 * pi * 7.0 * t);
    }
    Spectrum s = amplitudeSpectrum(x, dt);
    EXPECT_DOUBLE_EQ(s.dominantFrequency, 2.5);
    EXPECT_NEAR(s.dominantAmplitude, A, 1e-9);
    EXPECT_NEAR(s.amplitude[28], 0.5, 1e-9);  // 7 Hz
    EXPECT_NEAR(s.amplitude[0], 0.0, 1e-9);   // mean removed
}

TEST(Spectrum, OffBinSineAndNonPowerOfTwoLength) {
    const double dt = 0.01;
    std::vector<double> x(3001);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::cos(2 * pi * 2.6 * static_cast<double>(i) * dt + 0.3);
    Spectrum s = amplitudeSpectrum(x, dt);
    EXPECT_NEAR(s.dominantFrequency, 2.6, 1.0 / (3001 * dt));
    EXPECT_NEAR(s.refinedFrequency, 2.6, 0.01);
}

TEST(Spectrum, MatchesADirectDft) {
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<double> x(37);
    for (double& v : x) v = n(rng);
    Spectrum s = amplitudeSpectrum(x, 0.1);
    double mean = 0.0;
    for (double v : x) mean += v / 37.0;
    for (std::size_t k = 1; k <= 18; ++k) {
        std::complex<double> X = 0.0;
        for (std::size_t i = 0; i < 37; ++i) X += (x[i] - mean) * std::polar(1.0, -2 * pi * static_cast<double>(k * i) / 37.0);
        EXPECT_NEAR(s.amplitude[k], 2.0 * std::abs(X) / 37.0, 1e-12);
    }
}

// A sine of known frequency on a linear ramp (a segregating s(t)): with the mean removed only, the ramp's
// 1/k spectrum dominates and the dominant bin is the lowest one; with the line removed it is the sine's.
TEST(Spectrum, LinearDetrendFindsTheSineOnARamp) {
    const double dt = 0.01, f0 = 3.0, A = 0.05;
    std::vector<double> x(1000);   // 10 s, bins 0.1 Hz apart; 3 Hz on a bin
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double t = static_cast<double>(i) * dt;
        x[i] = 0.1 + 0.04 * t + A * std::sin(2 * pi * f0 * t);   // ramp 0.4 over the window, 8 x the sine
    }
    Spectrum mean = amplitudeSpectrum(x, dt, Detrend::Mean);
    EXPECT_NE(mean.dominantFrequency, f0);
    EXPECT_DOUBLE_EQ(mean.dominantFrequency, 0.1);   // the ramp's lowest bin
    Spectrum lin = amplitudeSpectrum(x, dt, Detrend::Linear);
    EXPECT_DOUBLE_EQ(lin.dominantFrequency, f0);
    EXPECT_NEAR(lin.dominantAmplitude, A, 0.02 * A);   // the sine's own line fit leaks little
    EXPECT_NEAR(lin.amplitude[0], 0.0, 1e-12);
    // the residuals of the fit of an exact line are zero
    std::vector<double> line(101);
    for (std::size_t i = 0; i < line.size(); ++i) line[i] = 2.0 - 0.3 * static_cast<double>(i);
    for (double r : removeLinearTrend(line)) EXPECT_NEAR(r, 0.0, 1e-12);
}

TEST(Spectrum, DetrendMeanIsTheDefaultBitwiseAndNoneKeepsTheMean) {
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<double> x(64);
    for (double& v : x) v = 3.0 + n(rng);
    Spectrum def = amplitudeSpectrum(x, 0.1), mean = amplitudeSpectrum(x, 0.1, Detrend::Mean);
    ASSERT_EQ(def.amplitude.size(), mean.amplitude.size());
    for (std::size_t k = 0; k < def.amplitude.size(); ++k) EXPECT_EQ(def.amplitude[k], mean.amplitude[k]);
    EXPECT_EQ(def.refinedFrequency, mean.refinedFrequency);
    Spectrum none = amplitudeSpectrum(x, 0.1, Detrend::None);
    double m = 0.0;
    for (double v : x) m += v / 64.0;
    EXPECT_NEAR(none.amplitude[0], m, 1e-12);       // DC bin holds the mean
    for (std::size_t k = 1; k < def.amplitude.size(); ++k) EXPECT_NEAR(none.amplitude[k], def.amplitude[k], 1e-12);
    EXPECT_EQ(parseDetrend("linear"), Detrend::Linear);
    EXPECT_EQ(parseDetrend("none"), Detrend::None);
    EXPECT_THROW(parseDetrend("quadratic"), AnalysisError);
}

TEST(Spectrum, BadInput) {
    EXPECT_THROW(amplitudeSpectrum({1, 2, 3}, 0.1), AnalysisError);
    EXPECT_THROW(uniformInterval({0.0, 0.1, 0.25, 0.3}), AnalysisError);
    EXPECT_NEAR(uniformInterval({0.0, 0.1, 0.2, 0.3}), 0.1, 1e-15);
}
