#include "denseBed/analysis/dia/Render.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "denseBed/analysis/AnalysisError.h"

namespace denseBed::analysis::dia {

Rgb colourFromName(const std::string& name) {
    if (name == "green") return {0, 200, 0};
    if (name == "blue") return {0, 0, 230};
    if (name == "red") return {220, 0, 0};
    std::stringstream ss(name);
    std::string item;
    std::vector<int> v;
    while (std::getline(ss, item, ',')) {
        try {
            std::size_t used = 0;
            int x = std::stoi(item, &used);
            if (used != item.size() || x < 0 || x > 255) throw std::invalid_argument("range");
            v.push_back(x);
        } catch (const std::exception&) {
            v.clear();
            break;
        }
    }
    if (v.size() != 3) throw AnalysisError("render: colour '" + name + "': expected green, blue, red or r,g,b with 0-255");
    return {static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]), static_cast<std::uint8_t>(v[2])};
}

readers::Image renderSnapshot(const readers::ParticleSnapshot& s, const RenderOptions& o) {
    if (!s.hasRadius()) throw AnalysisError("render: the snapshot has no radius/diameter column");
    if (!(o.pixelsPerMetre > 0.0)) throw AnalysisError("render: pixels per metre must be > 0");
    const int ha = o.horizontalAxis, va = o.verticalAxis, da = 3 - ha - va;
    const double hLo = o.boundsFromBox ? s.box[ha][0] : o.hLo, hHi = o.boundsFromBox ? s.box[ha][1] : o.hHi;
    const double vLo = o.boundsFromBox ? s.box[va][0] : o.vLo, vHi = o.boundsFromBox ? s.box[va][1] : o.vHi;
    if (!(hHi > hLo) || !(vHi > vLo)) throw AnalysisError("render: empty image bounds");
    const int W = static_cast<int>(std::lround((hHi - hLo) * o.pixelsPerMetre));
    const int H = static_cast<int>(std::lround((vHi - vLo) * o.pixelsPerMetre));
    if (W < 1 || H < 1 || static_cast<double>(W) * H > 4e8) throw AnalysisError("render: image size out of range");
    std::map<int, Rgb> colours = o.colours;
    if (colours.empty()) colours = {{1, colourFromName("green")}, {2, colourFromName("blue")}, {3, colourFromName("red")}};
    readers::Image img(W, H, o.background[0], o.background[1], o.background[2]);

    const auto& hc = s.coordinate(ha);
    const auto& vc = s.coordinate(va);
    const auto& dc = s.coordinate(da);
    std::vector<std::size_t> order(s.size());
    std::iota(order.begin(), order.end(), 0);
    // Painter's order: farthest from the viewer first.
    if (o.viewerAtLowDepth) std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dc[a] > dc[b]; });
    else std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dc[a] < dc[b]; });
    const double ppm = o.pixelsPerMetre;
    for (std::size_t i : order) {
        auto it = colours.find(s.type[i]);
        if (it == colours.end()) throw AnalysisError("render: no colour for particle type " + std::to_string(s.type[i]));
        const Rgb col = it->second;
        const double cx = (hc[i] - hLo) * ppm, cy = (vHi - vc[i]) * ppm, r = s.radius[i] * ppm;
        const int x0 = std::max(0, static_cast<int>(std::floor(cx - r))), x1 = std::min(W - 1, static_cast<int>(std::ceil(cx + r)));
        const int y0 = std::max(0, static_cast<int>(std::floor(cy - r))), y1 = std::min(H - 1, static_cast<int>(std::ceil(cy + r)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double dx = x + 0.5 - cx, dy = y + 0.5 - cy, q = (dx * dx + dy * dy) / (r * r);
                if (q > 1.0) continue;
                const double f = o.shading ? 0.55 + 0.45 * std::sqrt(1.0 - q) : 1.0;
                std::uint8_t* p = img.pixel(x, y);
                for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(col[k] * f));
            }
    }
    return img;
}

}  // namespace denseBed::analysis::dia
