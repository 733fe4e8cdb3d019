// Digital image analysis: HSV, Table 3.2 classes, cell fractions of synthetic images, calibration,
// the renderer, and DIA vs particle-based segregation of a rendered DEM snapshot.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include "TestFiles.h"
#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/analysis/dia/Dia.h"
#include "denseBed/analysis/dia/Render.h"
#include "denseBed/analysis/quantities/Heights.h"
#include "denseBed/analysis/readers/Image.h"

using namespace denseBed::analysis;
using namespace denseBed::analysis::dia;
using readers::Image;
using ::testing::HasSubstr;

TEST(Hsv, PrimaryAndSecondaryColours) {
    EXPECT_NEAR(rgbToHsv(1, 0, 0).h, 0.0, 1e-15);
    EXPECT_NEAR(rgbToHsv(1, 0.5, 0).h, 1.0 / 12.0, 1e-15);
    EXPECT_NEAR(rgbToHsv(1, 1, 0).h, 1.0 / 6.0, 1e-15);
    EXPECT_NEAR(rgbToHsv(0, 1, 0).h, 2.0 / 6.0, 1e-15);
    EXPECT_NEAR(rgbToHsv(0, 1, 1).h, 3.0 / 6.0, 1e-15);
    EXPECT_NEAR(rgbToHsv(0, 0, 1).h, 4.0 / 6.0, 1e-15);
    EXPECT_NEAR(rgbToHsv(1, 0, 1).h, 5.0 / 6.0, 1e-15);
    const Hsv grey = rgbToHsv(0.4, 0.4, 0.4);
    EXPECT_EQ(grey.s, 0.0);
    EXPECT_DOUBLE_EQ(grey.v, 0.4);
    EXPECT_DOUBLE_EQ(rgbToHsv(0.2, 0.8, 0.4).s, 0.75);
}

TEST(Hsv, AgreesWithTheHexconeFormula) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 10000; ++n) {
        const double r = u(rng), g = u(rng), b = u(rng);
        const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
        double h = mx == r ? std::fmod((g - b) / d + 6.0, 6.0) : mx == g ? (b - r) / d + 2.0 : (r - g) / d + 4.0;
        h /= 6.0;
        const Hsv p = rgbToHsv(r, g, b);
        EXPECT_NEAR(std::fmod(p.h - h + 1.5, 1.0) - 0.5, 0.0, 1e-12);
        EXPECT_NEAR(p.s, d / mx, 1e-15);
    }
}

TEST(Table32, ClassesAndBackground) {
    const auto c = table32Classes();
    auto cls = [&](int r, int g, int b) { return classifyPixel(rgbToHsv(r / 255.0, g / 255.0, b / 255.0), c); };
    EXPECT_EQ(c[static_cast<std::size_t>(cls(220, 0, 0))].name, "red");
    EXPECT_EQ(c[static_cast<std::size_t>(cls(200, 20, 80))].name, "red");  // H ~ 0.94
    EXPECT_EQ(c[static_cast<std::size_t>(cls(30, 200, 20))].name, "green");
    EXPECT_EQ(c[static_cast<std::size_t>(cls(20, 30, 200))].name, "blue");
    EXPECT_EQ(cls(60, 60, 60), -1);     // S = 0: background
    EXPECT_EQ(cls(200, 170, 170), -1);  // red hue, S = 0.15 < 0.5
    auto custom = parseColourClass("white:0-1:0-0.1:0.9-1");
    EXPECT_TRUE(custom.matches(rgbToHsv(1, 1, 1)));
    EXPECT_FALSE(custom.matches(rgbToHsv(0.5, 0.5, 0.5)));
    EXPECT_THROW(parseColourClass("bad:0.5-0.2:0-1"), AnalysisError);
}

namespace {

// 300 x 240 image, 60 x 60 cells (5 x 4). Cell (i, j) from the bottom: green fraction (i+1)/10,
// blue fraction (j+1)/8, background the rest; pixels shuffled in the cell, colours jittered.
Image knownFractionImage(bool blocks) {
    Image img(300, 240);
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> jit(-15, 15);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i) {
            const int nG = 360 * (i + 1), nB = 450 * (j + 1);
            std::vector<int> kind(3600, 0);
            std::fill(kind.begin(), kind.begin() + nG, 1);
            std::fill(kind.begin() + nG, kind.begin() + nG + nB, 2);
            if (!blocks) std::shuffle(kind.begin(), kind.end(), rng);
            for (int q = 0; q < 3600; ++q) {
                const int x = 60 * i + q % 60, y = 240 - 60 * (j + 1) + q / 60;
                std::uint8_t* p = img.pixel(x, y);
                const int jt = blocks ? 0 : jit(rng);
                if (kind[static_cast<std::size_t>(q)] == 1) {
                    p[0] = static_cast<std::uint8_t>(20 + jt);
                    p[1] = static_cast<std::uint8_t>(200 + jt);
                    p[2] = 20;
                } else if (kind[static_cast<std::size_t>(q)] == 2) {
                    p[0] = 20;
                    p[1] = static_cast<std::uint8_t>(30 + jt);
                    p[2] = static_cast<std::uint8_t>(210 + jt);
                } else {
                    p[0] = p[1] = p[2] = static_cast<std::uint8_t>(60 + jt / 2);
                }
            }
        }
    return img;
}

}  // namespace

TEST(DiaCells, SyntheticImageKnownFractions) {
    const Image img = knownFractionImage(false);
    const std::string path = test::tempPath("dia/known.png");
    writePng(path, img);
    const Image back = readers::readImage(path);
    ASSERT_EQ(back.rgb, img.rgb);
    DiaGridOptions o;
    o.cellWidth = o.cellHeight = 60;
    const auto classes = table32Classes();
    DiaGrid g = analyseImage(back, classes, o);
    ASSERT_EQ(g.columns, 5);
    ASSERT_EQ(g.rows, 4);
    const std::size_t green = static_cast<std::size_t>(classIndex(classes, "green")), blue = static_cast<std::size_t>(classIndex(classes, "blue"));
    for (const DiaCell& c : g.cells) {
        const double fG = (c.i + 1) / 10.0, fB = (c.j + 1) / 8.0;
        EXPECT_NEAR(static_cast<double>(c.particlePixels) / 3600.0, fG + fB, 0.01);           // Eq. 3.20
        EXPECT_NEAR(c.apparentFraction(green), fG / (fG + fB), 0.01);                       // Eq. 3.21
        EXPECT_NEAR(c.apparentFraction(blue), fB / (fG + fB), 0.01);
        EXPECT_DOUBLE_EQ(c.height, 60.0 * c.j + 30.0);                                      // pixels
    }
}

TEST(DiaCells, JpegRoundTripKeepsTheFractions) {
    const Image img = knownFractionImage(true);
    const std::string path = test::tempPath("dia/known.jpg");
    writeJpeg(path, img, 95);
    DiaGridOptions o;
    o.cellWidth = o.cellHeight = 60;
    DiaGrid g = analyseImage(readers::readImage(path), table32Classes(), o);
    const double total = 300.0 * 240.0;
    double expG = 0.0, expB = 0.0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i) {
            expG += 360.0 * (i + 1);
            expB += 450.0 * (j + 1);
        }
    EXPECT_NEAR(g.classPixelsTotal[2] / total, expG / total, 0.01);
    EXPECT_NEAR(g.classPixelsTotal[1] / total, expB / total, 0.01);
}

TEST(DiaCalibration, Equation315BothForms) {
    BinaryCalibration text;  // (1 - a) x + a (1 - exp(b x^c)), a = 0.45, b = -5.97, c = 0.8
    EXPECT_NEAR(text.actual(0.5), 0.7104, 5e-4);
    // Tangent at x_app = 1 meets the axis at ~0.443 ~ a (models.md §6.8).
    const double h = 1e-6, slope = (text.actual(1.0) - text.actual(1.0 - h)) / h;
    EXPECT_NEAR(text.actual(1.0) - slope, 0.443, 1e-3);
    BinaryCalibration alt;
    alt.form = BinaryCalibration::Form::Alternative;
    EXPECT_NEAR(alt.actual(0.5), 0.757, 1e-3);  // cases.md: "an apparent 50% means ~76% actual"
    EXPECT_DOUBLE_EQ(text.actual(0.0), 0.0);
}

TEST(DiaSegregation, SegregatedImageGivesOne) {
    // Left to right doesn't matter; bottom half blue (large), top half green (small): s = 1.
    Image img(120, 240, 20, 20, 20);
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 120; ++x) {
            std::uint8_t* p = img.pixel(x, y);
            if (y < 120) p[1] = 200;
            else p[2] = 220;
        }
    DiaGridOptions o;
    o.cellWidth = o.cellHeight = 30;
    o.metresPerPixel = 0.00025;
    DiaGrid g = analyseImage(img, table32Classes(), o);
    auto r = diaBinarySegregation(g, 2, 1, std::nullopt, 0.5);
    EXPECT_NEAR(r.s, 1.0, 1e-12);
    EXPECT_NEAR(r.meanHeightSmall, 0.045, 1e-12);
    EXPECT_THROW(diaTernarySegregation(g, 2, 0, 1), AnalysisError);  // no red pixel at all
}

TEST(Render, PainterOrderAndShading) {
    readers::ParticleSnapshot s;
    s.box = {{{0.0, 0.01}, {0.0, 0.01}, {0.0, 0.01}}};
    // Two overlapping discs; type 2 (blue) is nearer the viewer (smaller y).
    s.type = {1, 2};
    s.x = {0.004, 0.006};
    s.y = {0.008, 0.002};
    s.z = {0.005, 0.005};
    s.radius = {0.002, 0.002};
    RenderOptions o;
    o.pixelsPerMetre = 1000.0;
    Image img = renderSnapshot(s, o);
    ASSERT_EQ(img.width, 10);
    const std::uint8_t* mid = img.pixel(5, 4);  // in both discs: blue wins
    EXPECT_EQ(mid[0], 0);
    EXPECT_GT(mid[2], 100);
    const std::uint8_t* corner = img.pixel(0, 0);
    EXPECT_EQ(corner[0], 20);
    // Shading keeps the class.
    const auto classes = table32Classes();
    const std::uint8_t* edge = img.pixel(2, 5);  // shaded to 83 %
    EXPECT_EQ(classifyPixel(rgbToHsv(edge[0] / 255.0, edge[1] / 255.0, edge[2] / 255.0), classes), classIndex(classes, "green"));
    s.type[0] = 9;
    EXPECT_THROW(renderSnapshot(s, o), AnalysisError);
}

TEST(DiaVersusParticles, RenderedSnapshotGivesTheParticleIndex) {
    // A one-particle-deep bed 0.15 m wide, 0.15 m high: 1.5 mm (green) and 2.5 mm (blue) on a 2.6 mm
    // lattice, the small fraction rising with height (partly segregated). Rendered at 4000 px/m
    // (Table 3.1: 6 px across 1.5 mm), cells 30 x 30 mm (the thesis's grid for DEM renders).
    readers::ParticleSnapshot s;
    s.box = {{{0.0, 0.15}, {0.0, 0.003}, {0.0, 0.2}}};
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double pitch = 2.6e-3;
    for (int row = 0; (row + 0.5) * pitch < 0.15; ++row)
        for (int col = 0; (col + 1) * pitch <= 0.15; ++col) {
            const double z = (row + 0.5) * pitch;
            const bool small = u(rng) < 0.15 + 0.7 * z / 0.15;
            s.type.push_back(small ? 1 : 2);
            s.x.push_back((col + 0.5) * pitch);
            s.y.push_back(0.0015);
            s.z.push_back(z);
            s.radius.push_back(small ? 0.75e-3 : 1.25e-3);
        }
    quantities::HeightCalculator calc;
    const auto particle = quantities::binarySegregation(calc.compute(s), {1}, {2});
    ASSERT_GT(particle.s, 0.2);  // really partly segregated

    RenderOptions ro;
    ro.pixelsPerMetre = 4000.0;
    const std::string path = test::tempPath("dia/render.png");
    writePng(path, renderSnapshot(s, ro));
    const auto classes = table32Classes();
    const Image img = readers::readImage(path);
    auto diaIndex = [&](int cellPixels) {
        DiaGridOptions o;
        o.cellWidth = o.cellHeight = cellPixels;
        o.metresPerPixel = 1.0 / 4000.0;
        DiaGrid g = analyseImage(img, classes, o);
        return diaBinarySegregation(g, classIndex(classes, "green"), classIndex(classes, "blue"), std::nullopt, particle.xSmall).s;
    };
    // 15 mm cells (6 large diameters): within 0.02 (measured: particle 0.520, DIA 0.513).
    EXPECT_NEAR(diaIndex(60), particle.s, 0.02) << "particle s = " << particle.s;
    // The thesis's 30 mm cells put every height at the cell centre (Eq. 3.19); with a composition
    // gradient inside the cells that biases s low: measured 0.494 here, a 0.026 shortfall.
    const double coarse = diaIndex(120);
    EXPECT_LT(coarse, particle.s);
    EXPECT_NEAR(coarse, particle.s, 0.04);
}

// ---- corrupt images ------------------------------------------------------------------------------

namespace {

void expectImageError(const std::string& path, const std::string& part) {
    try {
        readers::readImage(path);
        FAIL() << path;
    } catch (const AnalysisError& e) {
        EXPECT_THAT(e.what(), HasSubstr(path));
        EXPECT_THAT(e.what(), HasSubstr(part));
    }
}

std::string truncatedCopy(const std::string& from, const std::string& to, double keep) {
    std::ifstream in(from, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.resize(static_cast<std::size_t>(keep * static_cast<double>(bytes.size())));
    return test::writeFile(to, bytes);
}

}  // namespace

TEST(ImageCorrupt, TruncatedPngJpegAndUnknown) {
    const Image img = knownFractionImage(false);
    const std::string png = test::tempPath("dia/full.png"), jpg = test::tempPath("dia/full.jpg");
    writePng(png, img);
    writeJpeg(jpg, img, 90);
    expectImageError(truncatedCopy(png, "dia/cut.png", 0.5), "corrupt or truncated PNG");
    expectImageError(truncatedCopy(jpg, "dia/cut.jpg", 0.5), "corrupt or truncated JPEG");
    expectImageError(truncatedCopy(png, "dia/head.png", 0.001), "PNG");
    expectImageError(test::writeFile("dia/text.png", "hello, not an image"), "not a PNG or JPEG");
    expectImageError(test::tempPath("dia/missing.png"), "cannot open");
}

namespace {

// A 400 x 400 bed of 4 x 4 px green/blue blocks at random, 8% of its pixels grey background
// (interstices); optionally a bubble: a disc of radius 50 px at (200, 200) showing the background, with
// 3 x 3 px blue "raining" particles on a 12 px lattice inside radius 45. Returns the rain pixels.
std::vector<std::array<int, 2>> bedWithBubble(Image& img, bool bubble) {
    img = Image(400, 400);
    std::mt19937 rng(11);
    std::bernoulli_distribution coin(0.5), gap(0.08);
    for (int by = 0; by < 100; ++by)
        for (int bx = 0; bx < 100; ++bx) {
            const bool green = coin(rng);
            for (int y = 4 * by; y < 4 * by + 4; ++y)
                for (int x = 4 * bx; x < 4 * bx + 4; ++x) {
                    std::uint8_t* p = img.pixel(x, y);
                    p[0] = 20;
                    p[1] = green ? 200 : 30;
                    p[2] = green ? 20 : 210;
                }
        }
    for (int y = 0; y < 400; ++y)
        for (int x = 0; x < 400; ++x)
            if (gap(rng)) std::fill_n(img.pixel(x, y), 3, std::uint8_t{60});
    std::vector<std::array<int, 2>> rain;
    if (!bubble) return rain;
    for (int y = 150; y < 250; ++y)
        for (int x = 150; x < 250; ++x)
            if ((x - 200) * (x - 200) + (y - 200) * (y - 200) < 50 * 50) std::fill_n(img.pixel(x, y), 3, std::uint8_t{60});
    for (int cy = 158; cy <= 242; cy += 12)
        for (int cx = 158; cx <= 242; cx += 12) {
            if ((cx - 200) * (cx - 200) + (cy - 200) * (cy - 200) > 45 * 45) continue;
            for (int y = cy - 1; y <= cy + 1; ++y)
                for (int x = cx - 1; x <= cx + 1; ++x) {
                    std::uint8_t* p = img.pixel(x, y);
                    p[0] = 20;
                    p[1] = 30;
                    p[2] = 210;
                    rain.push_back({x, y});
                }
        }
    return rain;
}

}  // namespace

TEST(DiaBubbles, LargeVoidFoundAndBlankedInterstitialVoidsKept) {
    Image img;
    const auto rain = bedWithBubble(img, true);
    const auto classes = table32Classes();
    DiaGridOptions o;
    o.cellWidth = o.cellHeight = 40;
    BubbleRemovalOptions bo;  // defaults: window 30 px, seed 0.9, edge 0.5
    const BubbleMask m = detectImageBubbles(img, classes, o, bo);
    ASSERT_EQ(m.areas.size(), 1u);
    const double area = M_PI * 50.0 * 50.0;
    EXPECT_NEAR(static_cast<double>(m.pixels) / area, 1.0, 0.05);
    std::cout << "  bubble mask area / (pi R^2) = " << static_cast<double>(m.pixels) / area << '\n';
    double cx = 0.0, cy = 0.0;
    for (int y = 0; y < 400; ++y)
        for (int x = 0; x < 400; ++x)
            if (m.at(x, y)) {
                cx += x + 0.5;
                cy += y + 0.5;
            }
    EXPECT_NEAR(cx / m.pixels, 200.0, 1.0);
    EXPECT_NEAR(cy / m.pixels, 200.0, 1.0);
    for (const auto& r : rain) EXPECT_TRUE(m.at(r[0], r[1])) << r[0] << "," << r[1];  // particles in bubbles are neglected

    // With 20 px cells, cell (10, 9) = [200, 220) x [200, 220) lies inside radius 45: blanked with the
    // mask, its rain counted without.
    o.cellWidth = o.cellHeight = 20;
    const DiaGrid with = analyseImage(img, classes, o, &m), without = analyseImage(img, classes, o);
    const auto centre = [](const DiaGrid& g) { return g.cells[static_cast<std::size_t>(9 * g.columns + 10)]; };
    EXPECT_EQ(centre(with).particlePixels, 0u);
    EXPECT_EQ(centre(with).bubblePixels, 400u);
    EXPECT_GE(centre(without).particlePixels, 9u);
    EXPECT_EQ(with.bubblePixelsTotal, m.pixels);
    std::size_t sum = 0;
    for (const auto& c : with.cells) sum += c.bubblePixels;
    EXPECT_EQ(sum, m.pixels);

    // The same bed without the bubble: its 8% interstices make no bubble.
    Image dense;
    bedWithBubble(dense, false);
    EXPECT_EQ(detectImageBubbles(dense, classes, o, bo).areas.size(), 0u);
    // A mask of another crop is refused; thresholds out of order are refused.
    DiaGridOptions cropped = o;
    cropped.cropLeft = 10;
    EXPECT_THROW(analyseImage(img, classes, cropped, &m), AnalysisError);
    bo.edgeFraction = 0.95;
    EXPECT_THROW(detectImageBubbles(img, classes, o, bo), AnalysisError);
}

TEST(DiaCalibration, TernaryWithoutMediumIsTheBinaryEquation315) {
    const TernaryCalibration t;  // both fits 0.45, -5.97, 0.8; small through its complement
    const BinaryCalibration b;
    for (double xl = 0.0; xl <= 1.0; xl += 0.05) {
        const auto x = t.actual(1.0 - xl, 0.0, xl);
        EXPECT_NEAR(x[2], b.actual(xl), 1e-15) << xl;
        EXPECT_NEAR(x[0], 1.0 - b.actual(xl), 1e-15) << xl;
        EXPECT_NEAR(x[1], 0.0, 1e-15);
    }
}

TEST(DiaCalibration, TernaryLimitsClosureAndAuxiliaryFactor) {
    TernaryCalibration t;
    t.small = parseSpeciesFit("0.50,-14.5,0.8,0.57", true);
    t.large = parseSpeciesFit("0.37,-9.16,0.8,0.055", false);
    EXPECT_TRUE(t.small.complement);
    EXPECT_FALSE(t.large.complement);
    // Pure medium: F(0) = 0 for the large fit; the small one, through its complement, keeps
    // (1 - c3)(1 - F(1)) = (1 - c3) a e^b of the binary limit.
    auto m = t.actual(0.0, 1.0, 0.0);
    EXPECT_NEAR(m[0], 0.50 * std::exp(-14.5) * (1.0 - 0.57), 1e-16);
    EXPECT_EQ(m[2], 0.0);
    EXPECT_NEAR(m[0] + m[1] + m[2], 1.0, 1e-15);
    // Pure large: 1 - 0.37 e^{-9.16}; pure small: 1 - F(0) = 1 exactly.
    EXPECT_NEAR(t.actual(0.0, 0.0, 1.0)[2], 1.0 - 0.37 * std::exp(-9.16), 1e-15);
    EXPECT_EQ(t.actual(1.0, 0.0, 0.0)[0], 1.0);
    EXPECT_EQ(t.actual(0.0, 0.0, 0.0), (std::array<double, 3>{0.0, 0.0, 0.0}));  // an empty cell
    // Every composition sums to 1 with each fraction in [0, 1].
    for (double s = 0.0; s <= 1.0; s += 0.1)
        for (double l = 0.0; l <= 1.0 - s + 1e-12; l += 0.1) {
            bool clipped = false;
            const auto x = t.actual(s, std::max(0.0, 1.0 - s - l), l, &clipped);
            EXPECT_NEAR(x[0] + x[1] + x[2], 1.0, 1e-14);
            for (double v : x) EXPECT_TRUE(v >= 0.0 && v <= 1.0);
        }
    EXPECT_THROW(parseSpeciesFit("0.5,-14.5", true), AnalysisError);
    EXPECT_THROW(parseSpeciesFit("0.5,x,0.8", true), AnalysisError);
    EXPECT_TRUE(parseSpeciesFit("0.5,-1,0.8,direct", true).complement == false);
}
