#include "denseBed/analysis/quantities/Bubbles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/closures/core/Constants.h"

namespace denseBed::analysis::quantities {

using readers::Grid2D;

double equivalentDiameter(double area) { return std::sqrt(4.0 * area / closures::pi); }  // L7195-7197

std::vector<std::size_t> orificeCells(const Grid2D& g, double x0, double x1) {
    std::vector<std::size_t> out;
    for (int i = 0; i < g.nx(); ++i)
        if (g.xc(i) >= x0 && g.xc(i) <= x1) out.push_back(static_cast<std::size_t>(i));
    if (out.empty())
        throw AnalysisError("bubbles: no bottom-row cell centre lies in the orifice range [" + std::to_string(x0) + ", " +
                            std::to_string(x1) + "]");
    return out;
}

namespace {

// Per-bubble sums along the contour.
struct ContourSums {
    double twiceArea = 0.0, cx6A = 0.0, cy6A = 0.0, length = 0.0, dpdnLength = 0.0;
};

}  // namespace

BubbleField detectBubbles(const Grid2D& g, const std::vector<double>& eps, const BubbleOptions& o,
                          const std::vector<double>* pressure) {
    const int nx = g.nx(), ny = g.ny();
    if (nx < 1 || ny < 1) throw AnalysisError("bubbles: empty grid");
    if (eps.size() != g.size())
        throw AnalysisError("bubbles: void-fraction field has " + std::to_string(eps.size()) + " values, the grid has " +
                            std::to_string(g.size()) + " cells");
    if (pressure && pressure->size() != g.size())
        throw AnalysisError("bubbles: pressure field has " + std::to_string(pressure->size()) + " values, the grid has " +
                            std::to_string(g.size()) + " cells");
    const double c = o.contour;
    auto at = [nx](int i, int j) { return static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * static_cast<std::size_t>(j); };

    // Connected components, 4-neighbour flood fill.
    BubbleField out;
    out.label.assign(g.size(), -1);
    std::vector<std::size_t> stack;
    for (std::size_t s = 0; s < g.size(); ++s) {
        if (!(eps[s] > c) || out.label[s] >= 0) continue;
        const int id = static_cast<int>(out.bubbles.size());
        out.bubbles.emplace_back();
        Bubble& b = out.bubbles.back();
        stack.assign(1, s);
        out.label[s] = id;
        while (!stack.empty()) {
            std::size_t k = stack.back();
            stack.pop_back();
            int i = static_cast<int>(k % nx), j = static_cast<int>(k / nx);
            ++b.cells;
            b.cellArea += g.dx(i) * g.dy(j);
            const int ni[4] = {i - 1, i + 1, i, i}, nj[4] = {j, j, j - 1, j + 1};
            for (int q = 0; q < 4; ++q) {
                if (ni[q] < 0 || nj[q] < 0 || ni[q] >= nx || nj[q] >= ny) continue;
                std::size_t m = at(ni[q], nj[q]);
                if (eps[m] > c && out.label[m] < 0) {
                    out.label[m] = id;
                    stack.push_back(m);
                }
            }
        }
    }
    for (std::size_t k : o.orificeCells) {
        if (k >= g.size()) throw AnalysisError("bubbles: orifice cell " + std::to_string(k) + " is outside the grid");
        if (out.label[k] >= 0) out.bubbles[static_cast<std::size_t>(out.label[k])].touchesOrifice = true;
    }

    // Pressure gradient per cell: central differences on the cell centres, one-sided at the walls.
    std::vector<double> gx, gy;
    if (pressure) {
        const auto& p = *pressure;
        gx.resize(g.size());
        gy.resize(g.size());
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                int il = std::max(i - 1, 0), ir = std::min(i + 1, nx - 1), jb = std::max(j - 1, 0), jt = std::min(j + 1, ny - 1);
                gx[at(i, j)] = ir > il ? (p[at(ir, j)] - p[at(il, j)]) / (g.xc(ir) - g.xc(il)) : 0.0;
                gy[at(i, j)] = jt > jb ? (p[at(i, jt)] - p[at(i, jb)]) / (g.yc(jt) - g.yc(jb)) : 0.0;
            }
    }

    // Marching squares on the lattice of cell centres extended by one ghost ring. A ghost next to an
    // inside cell e gets 2c - e, so the contour crosses exactly at the wall face.
    auto X = [&](int i) { return i < 0 ? 2.0 * g.xEdges[0] - g.xc(0) : i >= nx ? 2.0 * g.xEdges[nx] - g.xc(nx - 1) : g.xc(i); };
    auto Y = [&](int j) { return j < 0 ? 2.0 * g.yEdges[0] - g.yc(0) : j >= ny ? 2.0 * g.yEdges[ny] - g.yc(ny - 1) : g.yc(j); };
    auto realCell = [&](int i, int j) { return at(std::clamp(i, 0, nx - 1), std::clamp(j, 0, ny - 1)); };
    auto value = [&](int i, int j) {
        double e = eps[realCell(i, j)];
        if (i >= 0 && j >= 0 && i < nx && j < ny) return e;
        return e > c ? 2.0 * c - e : e;
    };
    std::vector<ContourSums> sums(out.bubbles.size());
    struct Corner {
        int i, j;
    };
    for (int J = -1; J < ny; ++J)
        for (int I = -1; I < nx; ++I) {
            // Corners counter-clockwise: a (I,J), b (I+1,J), c (I+1,J+1), d (I,J+1); edge k: corner k -> k+1.
            const Corner cr[4] = {{I, J}, {I + 1, J}, {I + 1, J + 1}, {I, J + 1}};
            double v[4];
            bool in[4];
            int nIn = 0;
            for (int k = 0; k < 4; ++k) {
                v[k] = value(cr[k].i, cr[k].j);
                in[k] = v[k] > c;
                nIn += in[k];
            }
            if (nIn == 0 || nIn == 4) continue;
            struct Crossing {
                int edge;
                bool exit;  // inside -> outside along the counter-clockwise edge
                double x, y, gx, gy;
            };
            Crossing cx[4];
            int nc = 0;
            for (int k = 0; k < 4; ++k) {
                const int k2 = (k + 1) % 4;
                if (in[k] == in[k2]) continue;
                const double t = (c - v[k]) / (v[k2] - v[k]);
                Crossing& q = cx[nc++];
                q.edge = k;
                q.exit = in[k];
                q.x = X(cr[k].i) + t * (X(cr[k2].i) - X(cr[k].i));
                q.y = Y(cr[k].j) + t * (Y(cr[k2].j) - Y(cr[k].j));
                q.gx = q.gy = 0.0;
                if (pressure) {
                    const std::size_t m1 = realCell(cr[k].i, cr[k].j), m2 = realCell(cr[k2].i, cr[k2].j);
                    q.gx = gx[m1] + t * (gx[m2] - gx[m1]);
                    q.gy = gy[m1] + t * (gy[m2] - gy[m1]);
                }
            }
            // Each exit pairs with the entry before it (clockwise): inside on the left of exit -> entry,
            // saddles separated. The segment belongs to the bubble of the exit edge's inside corner.
            for (int e = 0; e < nc; ++e) {
                if (!cx[e].exit) continue;
                int p = (e + nc - 1) % nc;
                while (cx[p].exit) p = (p + nc - 1) % nc;
                const Crossing &A = cx[e], &B = cx[p];
                const Corner& owner = cr[A.edge];
                const int id = out.label[realCell(owner.i, owner.j)];
                if (id < 0) continue;  // cannot happen: ghosts are never inside
                ContourSums& s = sums[static_cast<std::size_t>(id)];
                const double cross = A.x * B.y - B.x * A.y;
                s.twiceArea += cross;
                s.cx6A += (A.x + B.x) * cross;
                s.cy6A += (A.y + B.y) * cross;
                const double dx = B.x - A.x, dy = B.y - A.y, L = std::hypot(dx, dy);
                s.length += L;
                if (L > 0.0 && pressure) {
                    // Outward normal: right of the direction of travel (inside on the left).
                    const double nxv = dy / L, nyv = -dx / L;
                    const double gpx = 0.5 * (A.gx + B.gx), gpy = 0.5 * (A.gy + B.gy);
                    s.dpdnLength += (gpx * nxv + gpy * nyv) * L;
                }
            }
        }
    for (std::size_t b = 0; b < out.bubbles.size(); ++b) {
        Bubble& bb = out.bubbles[b];
        const ContourSums& s = sums[b];
        bb.area = 0.5 * s.twiceArea;
        bb.equivalentDiameter = equivalentDiameter(std::max(bb.area, 0.0));
        bb.centroidX = bb.area > 0.0 ? s.cx6A / (6.0 * bb.area) : 0.0;
        bb.centroidY = bb.area > 0.0 ? s.cy6A / (6.0 * bb.area) : 0.0;
        bb.perimeter = s.length;
        bb.meanNormalPressureGradient = pressure && s.length > 0.0 ? s.dpdnLength / s.length : std::numeric_limits<double>::quiet_NaN();
    }
    return out;
}

std::optional<Detachment> DetachmentTracker::add(double time, const BubbleField& frame) {
    if (haveAttached_ && frame.label.size() != attached_.size())
        throw AnalysisError("bubbles: frames of different grid sizes in one detachment series");
    std::optional<Detachment> event;
    int successor = -1;
    if (haveAttached_) {
        std::map<int, std::size_t> overlap;
        for (std::size_t k = 0; k < attached_.size(); ++k)
            if (attached_[k] && frame.label[k] >= 0) ++overlap[frame.label[k]];
        std::size_t best = 0;
        for (const auto& kv : overlap)
            if (kv.second > best) {
                best = kv.second;
                successor = kv.first;
            }
        if (successor >= 0 && !frame.bubbles[static_cast<std::size_t>(successor)].touchesOrifice) {
            event = Detachment{time, lastTime_, frame.bubbles[static_cast<std::size_t>(successor)]};
            events_.push_back(*event);
        }
    }
    // The bubble at the orifice now: the successor if still attached, else the largest attached one.
    int attached = -1;
    if (successor >= 0 && frame.bubbles[static_cast<std::size_t>(successor)].touchesOrifice) {
        attached = successor;
    } else {
        double area = -1.0;
        for (std::size_t b = 0; b < frame.bubbles.size(); ++b)
            if (frame.bubbles[b].touchesOrifice && frame.bubbles[b].cellArea > area) {
                area = frame.bubbles[b].cellArea;
                attached = static_cast<int>(b);
            }
    }
    haveAttached_ = attached >= 0;
    attached_.assign(frame.label.size(), 0);
    if (haveAttached_)
        for (std::size_t k = 0; k < frame.label.size(); ++k) attached_[k] = frame.label[k] == attached;
    lastTime_ = time;
    return event;
}

}  // namespace denseBed::analysis::quantities
