#include "denseBed/cfdDem/VoidFractionKernel.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "denseBed/cfdDem/CouplingClock.h"

namespace denseBed::cfdDem {

void KernelWeights::add(int c, double w) {
    for (int i = 0; i < count; ++i)
        if (cell[i] == c) {
            weight[i] += w;
            return;
        }
    if (count == capacity) throw CouplingError("void-fraction kernel: more than 96 cells for one particle");
    cell[count] = c;
    weight[count] = w;
    ++count;
}

namespace {

class CentreKernel : public VoidFractionKernel {
public:
    const char* name() const override { return "centre"; }
    void weights(const double*, double, int centreCell, const MeshView&, const CellLocator&,
                 KernelWeights& out) const override {
        out.clear();
        out.add(centreCell, 1.0);
    }
    double reach(double) const override { return 0.0; }
};

// 26 satellite points: three equal-volume shells (outer radii R (k/3)^(1/3)), each represented at its
// volume-median radius R ((k - 1/2)/3)^(1/3) by 6 axis, 8 cube-diagonal and 12 edge directions. The set is
// centrally symmetric and turned by a fixed rotation so that no point lies in a coordinate plane: a
// particle centred on a face of a Cartesian cell then splits exactly in half.
class DividedKernel : public VoidFractionKernel {
public:
    DividedKernel() {
        // R = Rz(0.3) Ry(0.7) Rx(1.1)
        const double a = 0.3, b = 0.7, c = 1.1;
        const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
                     sc = std::sin(c);
        const double R[3][3] = {{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc},
                                {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc},
                                {-sb, cb * sc, cb * cc}};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) rotation_[i][j] = R[i][j];
        int n = 0;
        auto addDirection = [&](double x, double y, double z, double radius, double weight) {
            const double len = std::sqrt(x * x + y * y + z * z);
            const double u[3] = {radius * x / len, radius * y / len, radius * z / len};
            for (int i = 0; i < 3; ++i) point_[n][i] = rotation_[i][0] * u[0] + rotation_[i][1] * u[1] + rotation_[i][2] * u[2];
            weight_[n] = weight;
            ++n;
        };
        const double r1 = std::cbrt(0.5 / 3.0), r2 = std::cbrt(1.5 / 3.0), r3 = std::cbrt(2.5 / 3.0);
        for (int d = 0; d < 3; ++d)
            for (int s = -1; s <= 1; s += 2) {
                double v[3] = {0, 0, 0};
                v[d] = s;
                addDirection(v[0], v[1], v[2], r1, 1.0 / 18.0);
            }
        for (int sx = -1; sx <= 1; sx += 2)
            for (int sy = -1; sy <= 1; sy += 2)
                for (int sz = -1; sz <= 1; sz += 2) addDirection(sx, sy, sz, r2, 1.0 / 24.0);
        for (int d = 0; d < 3; ++d)  // edges: two nonzero components
            for (int s1 = -1; s1 <= 1; s1 += 2)
                for (int s2 = -1; s2 <= 1; s2 += 2) {
                    double v[3] = {0, 0, 0};
                    v[(d + 1) % 3] = s1;
                    v[(d + 2) % 3] = s2;
                    addDirection(v[0], v[1], v[2], r3, 1.0 / 36.0);
                }
    }
    const char* name() const override { return "divided"; }
    double reach(double r) const override { return r; }  // satellite points at <= 0.94 r
    void weights(const double x[3], double r, int centreCell, const MeshView&, const CellLocator& locator,
                 KernelWeights& out) const override {
        out.clear();
        for (int s = 0; s < 26; ++s) {
            const double p[3] = {x[0] + r * point_[s][0], x[1] + r * point_[s][1], x[2] + r * point_[s][2]};
            const int c = locator.findCell(p, centreCell);
            out.add(c >= 0 ? c : centreCell, weight_[s]);  // outside the mesh: keep it in the centre cell
        }
    }

private:
    double rotation_[3][3];
    double point_[26][3];
    double weight_[26];
};

// Gaussian weights over the cells within 3 sigma of the particle, found by a breadth-first walk over
// face neighbours from the centre cell; normalised over the cells found (so walls conserve volume).
class DiffusedKernel : public VoidFractionKernel {
public:
    explicit DiffusedKernel(double bandwidth) : bandwidth_(bandwidth) {}
    const char* name() const override { return "diffused"; }
    double reach(double r) const override { return 3.0 * bandwidth_ * 2.0 * r; }  // cell centres within 3 sigma
    void weights(const double x[3], double r, int centreCell, const MeshView& mesh, const CellLocator&,
                 KernelWeights& out) const override {
        const double sigma = bandwidth_ * 2.0 * r;
        const double cutoff2 = 9.0 * sigma * sigma;
        out.clear();
        out.add(centreCell, 0.0);
        for (int head = 0; head < out.count; ++head) {  // out.cell doubles as the BFS queue
            const int c = out.cell[head];
            for (int k = mesh.neighbourOffsets[c]; k < mesh.neighbourOffsets[c + 1]; ++k) {
                const int nb = mesh.neighbours[k];
                bool seen = false;
                for (int i = 0; i < out.count && !seen; ++i) seen = out.cell[i] == nb;
                if (seen) continue;
                const double* cc = mesh.centre(nb);
                const double d2 = (cc[0] - x[0]) * (cc[0] - x[0]) + (cc[1] - x[1]) * (cc[1] - x[1]) +
                                  (cc[2] - x[2]) * (cc[2] - x[2]);
                if (d2 <= cutoff2 && out.count < KernelWeights::capacity) out.add(nb, 0.0);
            }
        }
        double sum = 0.0;
        for (int i = 0; i < out.count; ++i) {
            const double* cc = mesh.centre(out.cell[i]);
            const double d2 = (cc[0] - x[0]) * (cc[0] - x[0]) + (cc[1] - x[1]) * (cc[1] - x[1]) +
                              (cc[2] - x[2]) * (cc[2] - x[2]);
            out.weight[i] = mesh.cellVolumes[out.cell[i]] * std::exp(-0.5 * d2 / (sigma * sigma));
            sum += out.weight[i];
        }
        for (int i = 0; i < out.count; ++i) out.weight[i] /= sum;
    }

private:
    double bandwidth_;
};

}  // namespace

const char* voidFractionKernelNames() { return "centre, divided, diffused"; }

std::unique_ptr<VoidFractionKernel> makeVoidFractionKernel(const std::string& name, double bandwidth) {
    if (name == "centre") return std::make_unique<CentreKernel>();
    if (name == "divided") return std::make_unique<DividedKernel>();
    if (name == "diffused") {
        if (!(bandwidth > 0.0 && bandwidth <= 5.0)) {
            std::ostringstream msg;
            msg << "void-fraction kernel diffused: bandwidth = " << bandwidth << " is outside (0, 5] (sigma / d)";
            throw CouplingError(msg.str());
        }
        return std::make_unique<DiffusedKernel>(bandwidth);
    }
    throw CouplingError("void-fraction kernel: unknown kernel '" + name + "' (valid: " + voidFractionKernelNames() + ")");
}

}  // namespace denseBed::cfdDem
