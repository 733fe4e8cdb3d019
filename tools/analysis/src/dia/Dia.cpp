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

DiaGrid analyseImage(const readers::Image& img, const std::vector<ColourClass>& classes, const DiaGridOptions& o) {
    const int right = o.cropRight < 0 ? img.width : o.cropRight, bottom = o.cropBottom < 0 ? img.height : o.cropBottom;
    if (o.cropLeft < 0 || o.cropTop < 0 || right > img.width || bottom > img.height || right <= o.cropLeft || bottom <= o.cropTop)
        throw AnalysisError("dia: crop [" + std::to_string(o.cropLeft) + ", " + std::to_string(right) + ") x [" +
                            std::to_string(o.cropTop) + ", " + std::to_string(bottom) + ") does not fit the " +
                            std::to_string(img.width) + " x " + std::to_string(img.height) + " image");
    if (o.cellWidth < 1 || o.cellHeight < 1) throw AnalysisError("dia: cell size must be >= 1 pixel");
    if (classes.empty()) throw AnalysisError("dia: no colour classes");
    DiaGrid g;
    for (const auto& c : classes) g.classNames.push_back(c.name);
    g.classPixelsTotal.assign(classes.size(), 0);
    const int w = right - o.cropLeft, h = bottom - o.cropTop;
    g.columns = (w + o.cellWidth - 1) / o.cellWidth;
    g.rows = (h + o.cellHeight - 1) / o.cellHeight;
    // Classify each pixel once.
    std::vector<int> cls(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = img.pixel(o.cropLeft + x, o.cropTop + y);
            cls[static_cast<std::size_t>(y) * w + x] = classifyPixel(rgbToHsv(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0), classes);
        }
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
                    if (k < 0) continue;
                    ++c.particlePixels;  // (3.20)
                    ++c.classPixels[static_cast<std::size_t>(k)];
                }
            for (std::size_t k = 0; k < classes.size(); ++k) g.classPixelsTotal[k] += c.classPixels[k];
            g.particlePixelsTotal += c.particlePixels;
            g.cells.push_back(std::move(c));
        }
    return g;
}

// Eq. 3.15 (models.md §6.8), both assignments of a.
double BinaryCalibration::actual(double x) const {
    const double tail = 1.0 - std::exp(b * std::pow(x, c));
    return form == Form::Text ? (1.0 - a) * x + a * tail : a * x + (1.0 - a) * tail;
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

DiaTernaryResult diaTernarySegregation(const DiaGrid& g, int small, int medium, int large, double xS, double xM, double xL) {
    requireClass(g, small, "small");
    requireClass(g, medium, "medium");
    requireClass(g, large, "large");
    std::vector<double> fs(g.cells.size()), fm(g.cells.size()), fl(g.cells.size());
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
        const DiaCell& c = g.cells[k];
        // Fractions among the three species only (any other class is ignored).
        const double n = static_cast<double>(c.classPixels[static_cast<std::size_t>(small)] + c.classPixels[static_cast<std::size_t>(medium)] +
                                             c.classPixels[static_cast<std::size_t>(large)]);
        fs[k] = n > 0 ? c.classPixels[static_cast<std::size_t>(small)] / n : 0.0;
        fm[k] = n > 0 ? c.classPixels[static_cast<std::size_t>(medium)] / n : 0.0;
        fl[k] = n > 0 ? c.classPixels[static_cast<std::size_t>(large)] / n : 0.0;
    }
    DiaTernaryResult r;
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
