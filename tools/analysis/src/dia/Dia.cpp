#include "denseBed/analysis/dia/Dia.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/closures/segregation/SegregationIndex.h"

namespace denseBed::analysis::dia {

namespace seg = closures::segregation;

// Eqs. 3.4-3.14 (Ford & Roberts 1998), hue divided by 6.
Hsv rgbToHsv(double r, double g, double b) {
    const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
    Hsv out;
    out.v = mx;                                       // (3.5)
    out.s = mx > 0.0 ? (mx - mn) / mx : 0.0;          // (3.4)
    if (out.s == 0.0) return out;                     // H undefined
    const double d = mx - mn;
    const double rp = (mx - r) / d, gp = (mx - g) / d, bp = (mx - b) / d;  // (3.6-3.8)
    double h;
    if (r == mx) h = (g == mn) ? 5.0 + bp : 1.0 - gp;       // (3.9, 3.10)
    else if (g == mx) h = (b == mn) ? 1.0 + rp : 3.0 - bp;  // (3.11, 3.12)
    else h = (r == mn) ? 3.0 + gp : 5.0 - rp;               // (3.13, 3.14)
    h /= 6.0;
    if (h >= 1.0) h -= 1.0;
    out.h = h;
    return out;
}

bool ColourClass::matches(const Hsv& p) const {
    if (p.s < sMin || p.s > sMax || p.v < vMin || p.v > vMax) return false;
    for (const auto& r : hue)
        if (p.h >= r[0] && (p.h < r[1] || (r[1] >= 1.0 && p.h <= 1.0))) return true;
    return false;
}

std::vector<ColourClass> table32Classes() {
    return {
        {"red", {{0.0, 0.2}, {0.85, 1.0}}, 0.5, 1.0, 0.0, 1.0},
        {"blue", {{0.5, 0.85}}, 0.3, 1.0, 0.0, 1.0},
        {"green", {{0.2, 0.5}}, 0.4, 1.0, 0.0, 1.0},
    };
}

int classIndex(const std::vector<ColourClass>& classes, const std::string& name) {
    std::string names;
    for (std::size_t k = 0; k < classes.size(); ++k) {
        if (classes[k].name == name) return static_cast<int>(k);
        names += (k ? ", " : "") + classes[k].name;
    }
    throw AnalysisError("dia: unknown colour class '" + name + "' (defined: " + names + ")");
}

namespace {

std::array<double, 2> parseRange(const std::string& spec, const std::string& text) {
    auto dash = text.find('-', 1);
    double lo = 0.0, hi = 0.0;
    bool ok = dash != std::string::npos;
    if (ok) {
        auto r1 = std::from_chars(text.data(), text.data() + dash, lo);
        auto r2 = std::from_chars(text.data() + dash + 1, text.data() + text.size(), hi);
        ok = r1.ec == std::errc() && r1.ptr == text.data() + dash && r2.ec == std::errc() && r2.ptr == text.data() + text.size();
    }
    if (!ok || !(lo >= 0.0 && hi <= 1.0 && lo <= hi))
        throw AnalysisError("dia: colour class '" + spec + "': range '" + text + "': expected lo-hi with 0 <= lo <= hi <= 1");
    return {lo, hi};
}

}  // namespace

ColourClass parseColourClass(const std::string& spec) {
    std::vector<std::string> parts;
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ':')) parts.push_back(item);
    if (parts.size() < 3 || parts.size() > 4 || parts[0].empty())
        throw AnalysisError("dia: colour class '" + spec + "': expected name:hlo-hhi[+hlo-hhi]:smin-smax[:vmin-vmax]");
    ColourClass c;
    c.name = parts[0];
    std::stringstream hs(parts[1]);
    while (std::getline(hs, item, '+')) c.hue.push_back(parseRange(spec, item));
    auto s = parseRange(spec, parts[2]);
    c.sMin = s[0];
    c.sMax = s[1];
    if (parts.size() == 4) {
        auto v = parseRange(spec, parts[3]);
        c.vMin = v[0];
        c.vMax = v[1];
    }
    return c;
}

int classifyPixel(const Hsv& p, const std::vector<ColourClass>& classes) {
    for (std::size_t k = 0; k < classes.size(); ++k)
        if (classes[k].matches(p)) return static_cast<int>(k);
    return -1;
}

double DiaCell::apparentFraction(std::size_t c) const {
    return particlePixels ? static_cast<double>(classPixels.at(c)) / static_cast<double>(particlePixels) : 0.0;  // (3.21)
}

namespace {

struct CropRect {
    int left, top, right, bottom;
    int width() const { return right - left; }
    int height() const { return bottom - top; }
};

CropRect cropOf(const readers::Image& img, const DiaGridOptions& o) {
    const int right = o.cropRight < 0 ? img.width : o.cropRight, bottom = o.cropBottom < 0 ? img.height : o.cropBottom;
    if (o.cropLeft < 0 || o.cropTop < 0 || right > img.width || bottom > img.height || right <= o.cropLeft || bottom <= o.cropTop)
        throw AnalysisError("dia: crop [" + std::to_string(o.cropLeft) + ", " + std::to_string(right) + ") x [" +
                            std::to_string(o.cropTop) + ", " + std::to_string(bottom) + ") does not fit the " +
                            std::to_string(img.width) + " x " + std::to_string(img.height) + " image");
    return {o.cropLeft, o.cropTop, right, bottom};
}

Hsv hsvAt(const readers::Image& img, int x, int y) {
    const std::uint8_t* p = img.pixel(x, y);
    return rgbToHsv(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0);
}

}  // namespace

BubbleMask detectImageBubbles(const readers::Image& img, const std::vector<ColourClass>& classes, const DiaGridOptions& crop,
                              const BubbleRemovalOptions& o) {
    const CropRect r = cropOf(img, crop);
    if (o.window < 1) throw AnalysisError("dia: bubble window must be >= 1 pixel, got " + std::to_string(o.window));
    if (!(o.edgeFraction > 0.0 && o.edgeFraction <= o.seedFraction && o.seedFraction <= 1.0))
        throw AnalysisError("dia: bubble thresholds must satisfy 0 < edge <= seed <= 1, got edge " + std::to_string(o.edgeFraction) +
                            ", seed " + std::to_string(o.seedFraction));
    if (!(o.voidValue >= 0.0 && o.voidValue <= 1.0)) throw AnalysisError("dia: bubble void value must lie in [0, 1]");
    if (classes.empty()) throw AnalysisError("dia: no colour classes");
    const int w = r.width(), h = r.height();
    const auto at = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x); };
    // Steps b-d: void = no particle class, or a particle colour too dark (shadow between particles).
    std::vector<double> sum(static_cast<std::size_t>(w + 1) * (h + 1), 0.0);  // summed-area table of the void indicator
    const auto S = [&](int x, int y) -> double& { return sum[static_cast<std::size_t>(y) * (w + 1) + x]; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Hsv p = hsvAt(img, r.left + x, r.top + y);
            const double v = (classifyPixel(p, classes) < 0 || p.v < o.voidValue) ? 1.0 : 0.0;
            S(x + 1, y + 1) = v + S(x, y + 1) + S(x + 1, y) - S(x, y);
        }
    // Step f: box smoothing (truncated at the crop edges), then the hysteresis thresholds.
    std::vector<float> f(static_cast<std::size_t>(w) * h);
    const int lo = o.window / 2, hi = o.window - lo;  // box [x - lo, x + hi)
    for (int y = 0; y < h; ++y) {
        const int y0 = std::max(0, y - lo), y1 = std::min(h, y + hi);
        for (int x = 0; x < w; ++x) {
            const int x0 = std::max(0, x - lo), x1 = std::min(w, x + hi);
            const double n = static_cast<double>(x1 - x0) * (y1 - y0);
            f[at(x, y)] = static_cast<float>((S(x1, y1) - S(x0, y1) - S(x1, y0) + S(x0, y0)) / n);
        }
    }
    BubbleMask m;
    m.left = r.left;
    m.top = r.top;
    m.width = w;
    m.height = h;
    m.inside.assign(f.size(), 0);
    std::vector<char> seen(f.size(), 0);
    std::vector<std::size_t> stack, region;
    const float edge = static_cast<float>(o.edgeFraction), seed = static_cast<float>(o.seedFraction);
    for (std::size_t start = 0; start < f.size(); ++start) {
        if (seen[start] || f[start] < edge) continue;
        // 8-connected region of f >= edge (step f: "smear void edges" then carve out large voids).
        region.clear();
        stack.assign(1, start);
        seen[start] = 1;
        bool seeded = false;
        while (!stack.empty()) {
            const std::size_t k = stack.back();
            stack.pop_back();
            region.push_back(k);
            seeded = seeded || f[k] >= seed;
            const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int xn = x + dx, yn = y + dy;
                    if ((dx == 0 && dy == 0) || xn < 0 || yn < 0 || xn >= w || yn >= h) continue;
                    const std::size_t kn = at(xn, yn);
                    if (seen[kn] || f[kn] < edge) continue;
                    seen[kn] = 1;
                    stack.push_back(kn);
                }
        }
        if (!seeded || region.size() < std::max<std::size_t>(o.minPixels, 1)) continue;
        for (std::size_t k : region) m.inside[k] = 1;  // step g
        m.areas.push_back(region.size());
        m.pixels += region.size();
    }
    return m;
}

DiaGrid analyseImage(const readers::Image& img, const std::vector<ColourClass>& classes, const DiaGridOptions& o,
                     const BubbleMask* bubbles) {
    const CropRect r = cropOf(img, o);
    const int right = r.right, bottom = r.bottom;
    if (o.cellWidth < 1 || o.cellHeight < 1) throw AnalysisError("dia: cell size must be >= 1 pixel");
    if (classes.empty()) throw AnalysisError("dia: no colour classes");
    if (bubbles && (bubbles->left != r.left || bubbles->top != r.top || bubbles->width != r.width() || bubbles->height != r.height()))
        throw AnalysisError("dia: the bubble mask was made for another crop");
    DiaGrid g;
    for (const auto& c : classes) g.classNames.push_back(c.name);
    g.classPixelsTotal.assign(classes.size(), 0);
    const int w = r.width(), h = r.height();
    g.columns = (w + o.cellWidth - 1) / o.cellWidth;
    g.rows = (h + o.cellHeight - 1) / o.cellHeight;
    // Classify each pixel once (step h: on the original cropped image); -2 marks a blanked bubble pixel.
    std::vector<int> cls(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            cls[static_cast<std::size_t>(y) * w + x] =
                (bubbles && bubbles->at(o.cropLeft + x, o.cropTop + y)) ? -2 : classifyPixel(hsvAt(img, o.cropLeft + x, o.cropTop + y), classes);
    for (int j = 0; j < g.rows; ++j)
        for (int i = 0; i < g.columns; ++i) {
            DiaCell c;
            c.i = i;
            c.j = j;
            c.left = o.cropLeft + i * o.cellWidth;
            c.right = std::min(c.left + o.cellWidth, right);
            c.bottom = bottom - j * o.cellHeight;
            c.top = std::max(c.bottom - o.cellHeight, o.cropTop);
            c.height = (bottom - 0.5 * (c.top + c.bottom)) * o.metresPerPixel;
            c.classPixels.assign(classes.size(), 0);
            for (int y = c.top; y < c.bottom; ++y)
                for (int x = c.left; x < c.right; ++x) {
                    int k = cls[static_cast<std::size_t>(y - o.cropTop) * w + (x - o.cropLeft)];
                    if (k == -2) ++c.bubblePixels;
                    if (k < 0) continue;
                    ++c.particlePixels;  // (3.20)
                    ++c.classPixels[static_cast<std::size_t>(k)];
                }
            for (std::size_t k = 0; k < classes.size(); ++k) g.classPixelsTotal[k] += c.classPixels[k];
            g.particlePixelsTotal += c.particlePixels;
            g.bubblePixelsTotal += c.bubblePixels;
            g.cells.push_back(std::move(c));
        }
    return g;
}

// Eq. 3.15 (models.md §6.8), both assignments of a.
namespace {
// Eq. 3.15 with the text assignment of a: (1 - a) x + a (1 - e^{b x^c}). The alternative assignment is a -> 1 - a.
double eq315(double x, double a, double b, double c) { return (1.0 - a) * x + a * (1.0 - std::exp(b * std::pow(x, c))); }
}  // namespace

double BinaryCalibration::actual(double x) const { return eq315(x, form == Form::Text ? a : 1.0 - a, b, c); }

// The Eq. 3.15 text form per species, its correction F(x) - x scaled by the auxiliary factor
// (1 - c3 x_m,app) of Eq. 6.7; the complement form for an over-represented species.
double SpeciesFit::actual(double x, double xm) const {
    const double aux = 1.0 - c3 * xm;
    const auto F = [&](double u) { return u + aux * (eq315(u, a, b, c) - u); };
    return complement ? 1.0 - F(1.0 - x) : F(x);
}

std::array<double, 3> TernaryCalibration::actual(double xs, double xm, double xl, bool* clipped) const {
    if (xs + xm + xl <= 0.0) return {0.0, 0.0, 0.0};
    double s = std::clamp(small.actual(xs, xm), 0.0, 1.0), l = std::clamp(large.actual(xl, xm), 0.0, 1.0);
    const bool clip = s + l > 1.0;
    if (clip) {
        const double n = s + l;
        s /= n;
        l /= n;
    }
    if (clipped) *clipped = clip;
    return {s, std::max(0.0, 1.0 - s - l), l};
}

SpeciesFit parseSpeciesFit(const std::string& spec, bool complementByDefault) {
    SpeciesFit f;
    f.complement = complementByDefault;
    std::stringstream ss(spec);
    std::string tok;
    std::vector<double> v;
    while (std::getline(ss, tok, ',')) {
        if (tok == "complement" || tok == "direct") {
            f.complement = tok == "complement";
            continue;
        }
        try {
            std::size_t used = 0;
            v.push_back(std::stod(tok, &used));
            if (used != tok.size()) throw std::invalid_argument(tok);
        } catch (const std::exception&) {
            throw AnalysisError("dia: ternary fit '" + spec + "': expected a,b,c[,c3][,complement|direct], '" + tok + "' is not a number");
        }
    }
    if (v.size() != 3 && v.size() != 4)
        throw AnalysisError("dia: ternary fit '" + spec + "': expected a,b,c[,c3][,complement|direct] (3 or 4 numbers), got " +
                            std::to_string(v.size()));
    f.a = v[0];
    f.b = v[1];
    f.c = v[2];
    f.c3 = v.size() == 4 ? v[3] : 0.0;
    if (!(f.c > 0.0)) throw AnalysisError("dia: ternary fit '" + spec + "': exponent c must be > 0");
    return f;
}

// Eq. 3.19 with the closures' weighted average (weights x_p,act V_IJ).
double diaMeanHeight(const DiaGrid& g, const std::vector<double>& x) {
    if (x.size() != g.cells.size()) throw AnalysisError("dia: fractions and cells differ in number");
    std::vector<double> h(g.cells.size()), w(g.cells.size());
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
        h[k] = g.cells[k].height;
        w[k] = x[k] * static_cast<double>(g.cells[k].particlePixels);
    }
    return seg::weightedAverageHeight(h, w);
}

namespace {

void requireClass(const DiaGrid& g, int c, const char* role) {
    if (c < 0 || static_cast<std::size_t>(c) >= g.classNames.size())
        throw AnalysisError(std::string("dia: no colour class for the ") + role + " species");
    if (g.classPixelsTotal[static_cast<std::size_t>(c)] == 0)
        throw AnalysisError(std::string("dia: no pixel of class '") + g.classNames[static_cast<std::size_t>(c)] + "' (" + role +
                            " species) in the image: check the colours and thresholds");
}

double sumWeights(const DiaGrid& g, const std::vector<double>& x) {
    double s = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) s += x[k] * static_cast<double>(g.cells[k].particlePixels);
    return s;
}

}  // namespace

DiaBinaryResult diaBinarySegregation(const DiaGrid& g, int small, int large, const std::optional<BinaryCalibration>& cal,
                                     double xSmall) {
    requireClass(g, small, "small");
    requireClass(g, large, "large");
    std::vector<double> xl(g.cells.size()), xs(g.cells.size());
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
        const DiaCell& c = g.cells[k];
        const double app = c.apparentFraction(static_cast<std::size_t>(large));
        xl[k] = cal ? std::clamp(cal->actual(app), 0.0, 1.0) : app;
        xs[k] = c.particlePixels ? 1.0 - xl[k] : 0.0;
    }
    DiaBinaryResult r;
    r.meanHeightSmall = diaMeanHeight(g, xs);
    r.meanHeightLarge = diaMeanHeight(g, xl);
    const double wl = sumWeights(g, xl), ws = sumWeights(g, xs);
    r.overallLargeFraction = wl / (wl + ws);
    r.xSmall = xSmall > 0.0 ? xSmall : 1.0 - r.overallLargeFraction;
    r.s = seg::binarySegregationIndex(r.meanHeightSmall, r.meanHeightLarge, r.xSmall);  // Eqs. 3.16-3.18
    return r;
}

DiaTernaryResult diaTernarySegregation(const DiaGrid& g, int small, int medium, int large, double xS, double xM, double xL,
                                       const std::optional<TernaryCalibration>& cal) {
    requireClass(g, small, "small");
    requireClass(g, medium, "medium");
    requireClass(g, large, "large");
    std::vector<double> fs(g.cells.size()), fm(g.cells.size()), fl(g.cells.size());
    std::size_t clippedCells = 0;
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
        const DiaCell& c = g.cells[k];
        // Fractions among the three species only (any other class is ignored).
        const double n = static_cast<double>(c.classPixels[static_cast<std::size_t>(small)] + c.classPixels[static_cast<std::size_t>(medium)] +
                                             c.classPixels[static_cast<std::size_t>(large)]);
        fs[k] = n > 0 ? c.classPixels[static_cast<std::size_t>(small)] / n : 0.0;
        fm[k] = n > 0 ? c.classPixels[static_cast<std::size_t>(medium)] / n : 0.0;
        fl[k] = n > 0 ? c.classPixels[static_cast<std::size_t>(large)] / n : 0.0;
        if (cal && n > 0) {
            bool clipped = false;
            const auto x = cal->actual(fs[k], fm[k], fl[k], &clipped);
            fs[k] = x[0];
            fm[k] = x[1];
            fl[k] = x[2];
            clippedCells += clipped ? 1 : 0;
        }
    }
    DiaTernaryResult r;
    r.clippedCells = clippedCells;
    r.meanHeightSmall = diaMeanHeight(g, fs);
    r.meanHeightMedium = diaMeanHeight(g, fm);
    r.meanHeightLarge = diaMeanHeight(g, fl);
    const double ws = sumWeights(g, fs), wm = sumWeights(g, fm), wl = sumWeights(g, fl), w = ws + wm + wl;
    r.xSmall = xS > 0.0 ? xS : ws / w;
    r.xMedium = xM > 0.0 ? xM : wm / w;
    r.xLarge = xL > 0.0 ? xL : wl / w;
    const double hML = seg::lumpedAverageHeight(r.meanHeightMedium, wm, r.meanHeightLarge, wl);
    const double hSM = seg::lumpedAverageHeight(r.meanHeightSmall, ws, r.meanHeightMedium, wm);
    r.sA = seg::ternarySegregationIndexA(r.meanHeightSmall, hML, r.xSmall);  // Eqs. 6.9-6.11
    r.sB = seg::ternarySegregationIndexB(hSM, r.meanHeightLarge, r.xLarge);  // Eqs. 6.12-6.14
    return r;
}

}  // namespace denseBed::analysis::dia
