#pragma once
// Digital image analysis of pseudo-2D bed photographs or DEM renders (models.md §6.8, cases.md §4.2,
// thesis Ch3): HSV of Ford & Roberts (Eqs. 3.4-3.14), the Table 3.2 colour thresholds (configurable),
// cell compositions (Eqs. 3.20, 3.21), the binary calibration (Eq. 3.15), species mean heights
// (Eq. 3.19) and the segregation indices through the closures library.
// Also the bubble removal of §3.3.3 (the thesis gives no thresholds: denseBed's are documented in
// docs/analysis.md) and a ternary calibration built on the Eq. 3.15 form (Eqs. 6.6-6.8 are unrecoverable,
// docs/models.md).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "denseBed/analysis/readers/Image.h"

namespace denseBed::analysis::dia {

struct Hsv {
    double h = 0.0;  // [0, 1) (Table 3.2 scale); 0 when undefined (s = 0)
    double s = 0.0;  // [0, 1]
    double v = 0.0;  // [0, 1]
};

// r, g, b normalised to [0, 1] (Eqs. 3.4-3.14, Ford & Roberts 1998; H/6).
Hsv rgbToHsv(double r, double g, double b);

// A colour class: hue in any of the ranges [lo, hi) (hi = 1 is inclusive), S in [sMin, sMax],
// V in [vMin, vMax].
struct ColourClass {
    std::string name;
    std::vector<std::array<double, 2>> hue;
    double sMin = 0.0, sMax = 1.0;
    double vMin = 0.0, vMax = 1.0;
    bool matches(const Hsv& p) const;
};

// Table 3.2: red H 0-0.2 or 0.85-1, S 0.5-1; blue H 0.5-0.85, S 0.3-1; green H 0.2-0.5, S 0.4-1.
// Pixels matching none (S < 0.3 is the bed background) are not particles.
std::vector<ColourClass> table32Classes();
// Index of the class named `name` in `classes`; throws AnalysisError listing the names.
int classIndex(const std::vector<ColourClass>& classes, const std::string& name);
// Parses "name:hlo-hhi[+hlo-hhi]:smin-smax[:vmin-vmax]", e.g. "red:0-0.2+0.85-1:0.5-1".
ColourClass parseColourClass(const std::string& spec);

// First matching class, or -1.
int classifyPixel(const Hsv& p, const std::vector<ColourClass>& classes);

struct DiaGridOptions {
    int cropLeft = 0, cropTop = 0, cropRight = -1, cropBottom = -1;  // pixels; right/bottom exclusive, -1 = image edge
    int cellWidth = 30, cellHeight = 30;                             // GP_H x GP_V pixels
    double metresPerPixel = 1.0;                                     // heights in m (1: in pixels)
};

// Bubble removal (§3.3.3 steps b-g, models.md §6.8). A pixel is void when it matches no particle class
// (steps b, c) or its V is below voidValue (steps c, d). The void indicator is smoothed with a box of
// window x window pixels (step f); bubbles are the 8-connected regions where the smoothed void fraction
// is >= edgeFraction that hold a pixel >= seedFraction: the seed keeps only large voids, the edge level
// 0.5 puts the boundary of a straight void edge exactly on that edge. This replaces the Sobel emphasis of
// step e, which only served to sharpen that boundary (docs/analysis.md).
struct BubbleRemovalOptions {
    double voidValue = 0.2;      // V below which a particle-coloured pixel counts as void (shadow)
    int window = 30;             // smoothing box [px]: about 3 largest-particle diameters (10 px at 4000 px/m)
    double seedFraction = 0.9;   // smoothed void fraction that marks the inside of a bubble
    double edgeFraction = 0.5;   // smoothed void fraction at the bubble boundary
    std::size_t minPixels = 0;   // bubbles of fewer pixels are kept as bed
};

// Bubble pixels of the crop of an image (step g blanks them in analyseImage).
struct BubbleMask {
    int left = 0, top = 0, width = 0, height = 0;  // the crop, in image pixels
    std::vector<char> inside;                       // width x height, row 0 at the crop top
    std::vector<std::size_t> areas;                 // pixels of each bubble
    std::size_t pixels = 0;                         // all bubble pixels
    bool at(int x, int y) const { return inside[static_cast<std::size_t>(y - top) * width + (x - left)] != 0; }
};
BubbleMask detectImageBubbles(const readers::Image& image, const std::vector<ColourClass>& classes, const DiaGridOptions& crop,
                              const BubbleRemovalOptions& options);

struct DiaCell {
    int i = 0, j = 0;                        // column from the left, row from the bottom
    int left = 0, top = 0, right = 0, bottom = 0;
    double height = 0.0;                     // h_IJ: cell-centre height above the crop bottom
    std::size_t particlePixels = 0;          // V_IJ (Eq. 3.20)
    std::size_t bubblePixels = 0;            // pixels blanked as bubble (not counted in V_IJ)
    std::vector<std::size_t> classPixels;    // per class
    double apparentFraction(std::size_t c) const;  // x_p,app (Eq. 3.21); 0 in an empty cell
};

struct DiaGrid {
    int columns = 0, rows = 0;
    std::vector<DiaCell> cells;              // row-major from the bottom-left
    std::vector<std::string> classNames;
    std::vector<std::size_t> classPixelsTotal;
    std::size_t particlePixelsTotal = 0;
    std::size_t bubblePixelsTotal = 0;
};

// Cells of GP_H x GP_V pixels from the bottom-left of the crop (partial cells at the top/right kept).
// With a bubble mask (of the same crop) the bubble pixels are blanked: the particles inside bubbles are
// neglected, as in the thesis.
DiaGrid analyseImage(const readers::Image& image, const std::vector<ColourClass>& classes, const DiaGridOptions& options,
                     const BubbleMask* bubbles = nullptr);

// Eq. 3.15 for the larger species of a binary; a = 0.45, b = -5.97, c = 0.8 (1.5/2.5 mm).
// Text form (models.md): x_act = (1 - a) x_app + a (1 - exp(b x_app^c)); Alternative (cases.md):
// x_act = a x_app + (1 - a)(1 - exp(b x_app^c)).
struct BinaryCalibration {
    enum class Form { Text, Alternative };
    double a = 0.45, b = -5.97, c = 0.8;
    Form form = Form::Text;
    double actual(double apparent) const;
};

// Species mean height from per-cell actual fractions (Eq. 3.19):
// <h_p> = sum x_p,act h_IJ V_IJ / sum x_p,act V_IJ.
double diaMeanHeight(const DiaGrid& grid, const std::vector<double>& actualFraction);

struct DiaBinaryResult {
    double meanHeightSmall = 0.0, meanHeightLarge = 0.0;
    double xSmall = 0.0;             // used in S_max
    double overallLargeFraction = 0.0;  // V-weighted mean of the actual large fraction (mass balance, Fig 3.12)
    double s = 0.0;                  // Goldschmidt index (Eqs. 3.16-3.18) via the closures
};
// Large fraction per cell from x_large,app = pixels_large / V (Eq. 3.21), calibrated when given, the
// small one its complement. xSmall <= 0: the overall small fraction of the image (1 - overallLarge).
DiaBinaryResult diaBinarySegregation(const DiaGrid& grid, int smallClass, int largeClass,
                                     const std::optional<BinaryCalibration>& calibration, double xSmall);

struct DiaTernaryResult {
    double meanHeightSmall = 0.0, meanHeightMedium = 0.0, meanHeightLarge = 0.0;
    double xSmall = 0.0, xMedium = 0.0, xLarge = 0.0;
    double sA = 0.0, sB = 0.0;
    std::size_t clippedCells = 0;  // cells whose calibrated x_s + x_l exceeded 1
};
// Ternary calibration (models.md §6.8, Eqs. 6.6-6.8 [T-R lo]; the thesis's composition coupling is
// unrecoverable, docs/models.md records this choice). The Eq. 3.15 form F(x) = (1-a) x + a(1 - e^{b x^c})
// corrects an under-represented species (the large one of Eq. 3.15); an over-represented one (the small
// one in a binary) is corrected through its complement, 1 - F(1 - x), so that a ternary image without
// the medium species gives exactly the binary calibration. The medium fraction follows from closure,
// x_m = 1 - x_s - x_l; when x_s + x_l > 1 both are scaled to sum to 1 (counted in `clipped`).
// The auxiliary factor of Eq. 6.7, (1 - c3 x_m,app), scales each fit's correction F(x) - x, which keeps
// the pure-species limits of Eq. 3.15.
struct SpeciesFit {
    double a = 0.45, b = -5.97, c = 0.8, c3 = 0.0;
    bool complement = false;  // over-represented in images: x_act = 1 - F(1 - x_app)
    double actual(double apparent, double mediumApparent) const;
};
struct TernaryCalibration {
    SpeciesFit small{0.45, -5.97, 0.8, 0.0, true};   // defaults: the 1.5/2.5 mm binary fit of Eq. 3.15
    SpeciesFit large{0.45, -5.97, 0.8, 0.0, false};
    // Actual (small, medium, large) fractions from the apparent ones of a cell (which sum to 1 or are all 0).
    std::array<double, 3> actual(double small, double medium, double large, bool* clipped = nullptr) const;
};
// Parses "a,b,c[,c3][,complement]" as in --ternary-small/--ternary-large.
SpeciesFit parseSpeciesFit(const std::string& spec, bool complementByDefault);

// x <= 0: the image's overall fractions (actual ones when calibrated). Without a calibration the
// apparent fractions are used.
DiaTernaryResult diaTernarySegregation(const DiaGrid& grid, int smallClass, int mediumClass, int largeClass,
                                       double xSmall = -1.0, double xMedium = -1.0, double xLarge = -1.0,
                                       const std::optional<TernaryCalibration>& calibration = std::nullopt);

}  // namespace denseBed::analysis::dia
