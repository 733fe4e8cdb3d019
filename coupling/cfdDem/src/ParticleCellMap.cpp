#include "denseBed/cfdDem/ParticleCellMap.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "denseBed/cfdDem/CouplingClock.h"
#include "denseBed/closures/core/Constants.h"

namespace denseBed::cfdDem {

ParticleCellMap::ParticleCellMap(const MeshView& mesh, const CellLocator& locator, const VoidFractionKernel& kernel)
    : mesh_(mesh), locator_(locator), kernel_(kernel), nTarget_(mesh.nCells) {}

void ParticleCellMap::setCellRemap(const int* remap, int nTargetCells) {
    remap_ = remap;
    nTarget_ = remap ? nTargetCells : mesh_.nCells;
    count_ = 0;  // the next update() locates afresh
}

void ParticleCellMap::update(const ParticleArrays& p) {
    if (p.count > centreCell_.size()) centreCell_.resize(p.count, -1);
    if (p.count + 1 > offset_.size()) offset_.resize(p.count + 1);
    const bool sameParticles = p.count == count_;
    count_ = p.count;
    std::size_t used = 0;
    offset_[0] = 0;
    for (std::size_t a = 0; a < p.count; ++a) {
        const double* x = p.position + 3 * a;
        const int c = locator_.findCell(x, sameParticles ? centreCell_[a] : -1);
        if (c < 0) {
            std::ostringstream msg;
            msg << "coupling: particle " << a << " at (" << x[0] << ", " << x[1] << ", " << x[2]
                << ") is outside the gas mesh: created outside it, or it went through a wall or past the "
                   "outlet. Remedy: create the particles inside the mesh, with the LIGGGHTS walls on the mesh "
                   "boundary (a closed box for the particles); a particle through a wall was pushed into it "
                   "by more than its radius (particles created overlapping, or too fast for the wall "
                   "stiffness kn and the DEM timestep)";
            throw CouplingError(msg.str());
        }
        centreCell_[a] = c;
        kernel_.weights(x, p.radius[a], c, mesh_, locator_, scratch_);
        if (used + scratch_.count > cells_.size()) {
            const std::size_t grow = std::max<std::size_t>(2 * cells_.size(), used + scratch_.count + 1024);
            cells_.resize(grow);
            weights_.resize(grow);
        }
        if (remap_) {
            for (int i = 0; i < scratch_.count; ++i) {
                const int own = remap_[scratch_.cell[i]];
                if (own < 0) continue;
                cells_[used] = own;
                weights_[used] = scratch_.weight[i];
                ++used;
            }
        } else {
            for (int i = 0; i < scratch_.count; ++i) {
                cells_[used + i] = scratch_.cell[i];
                weights_[used + i] = scratch_.weight[i];
            }
            used += scratch_.count;
        }
        offset_[a + 1] = used;
    }
}

void ParticleCellMap::scatter(const double* value, std::size_t stride, double* cellSum) const {
    for (std::size_t a = 0; a < count_; ++a) {
        const double v = value[a * stride];
        for (std::size_t i = offset_[a]; i < offset_[a + 1]; ++i) cellSum[cells_[i]] += weights_[i] * v;
    }
}

void ParticleCellMap::solidVolume(const ParticleArrays& p, double* cellVolume) const {
    std::fill(cellVolume, cellVolume + nTarget_, 0.0);
    for (std::size_t a = 0; a < count_; ++a) {
        const double v = closures::sphereVolume(2.0 * p.radius[a]);
        for (std::size_t i = offset_[a]; i < offset_[a + 1]; ++i) cellVolume[cells_[i]] += weights_[i] * v;
    }
}

void ParticleCellMap::gather(const double* cellField, std::size_t stride, std::size_t component, double* out,
                             std::size_t outStride) const {
    for (std::size_t a = 0; a < count_; ++a) {
        double sum = 0.0;
        for (std::size_t i = offset_[a]; i < offset_[a + 1]; ++i)
            sum += weights_[i] * cellField[cells_[i] * stride + component];
        out[a * outStride] = sum;
    }
}

LimiterReport limitSolidsFraction(const MeshView& mesh, double maxSolids, double* solid, int maxSweeps) {
    LimiterReport report;
    double total = 0.0, room = 0.0;
    for (int c = 0; c < mesh.nCells; ++c) {
        total += solid[c];
        room += maxSolids * mesh.cellVolumes[c];
        if (solid[c] > maxSolids * mesh.cellVolumes[c]) ++report.overfullCells;
    }
    if (total > room) {
        std::ostringstream msg;
        msg << "coupling: the solids (" << total << " m^3) do not fit in the mesh at the maximum solids fraction "
            << maxSolids << " (" << room << " m^3, 1 - minVoidFraction of the mesh volume). Remedy: fewer or "
            << "smaller particles, a larger mesh, or a lower minVoidFraction in constant/couplingProperties";
        throw CouplingError(msg.str());
    }
    // An excess below round-off of the cell's room is none: without this tolerance the last ulps of a
    // filled cell were passed back and forth between full neighbours until maxSweeps (a "did not
    // converge" stop of a bed that fits).
    auto excessOf = [&](int c) {
        const double cap = maxSolids * mesh.cellVolumes[c];
        const double e = solid[c] - cap;
        return e > 1e-12 * cap ? e : 0.0;
    };
    for (report.sweeps = 0; report.sweeps < maxSweeps; ++report.sweeps) {
        bool moved = false;
        for (int c = 0; c < mesh.nCells; ++c) {
            const double excess = excessOf(c);
            if (excess <= 0.0) continue;
            double free = 0.0;
            for (int k = mesh.neighbourOffsets[c]; k < mesh.neighbourOffsets[c + 1]; ++k) {
                const int nb = mesh.neighbours[k];
                free += std::max(0.0, maxSolids * mesh.cellVolumes[nb] - solid[nb]);
            }
            // Into the neighbours' free room; what does not fit moves on with them next sweep.
            const double share = free > 0.0 ? std::min(excess, free) : excess;
            const int nNb = mesh.neighbourOffsets[c + 1] - mesh.neighbourOffsets[c];
            if (nNb == 0) continue;
            for (int k = mesh.neighbourOffsets[c]; k < mesh.neighbourOffsets[c + 1]; ++k) {
                const int nb = mesh.neighbours[k];
                const double f = free > 0.0 ? std::max(0.0, maxSolids * mesh.cellVolumes[nb] - solid[nb]) / free
                                            : 1.0 / nNb;
                solid[nb] += f * share;
            }
            solid[c] -= share;
            report.movedVolume += share;
            moved = true;
        }
        if (!moved) return report;
    }
    // Not settled by the sweeps (a deep overfull bed: the excess diffuses slowly through full cells).
    // Each remaining excess goes to the nearest cells with room, found breadth-first over face
    // neighbours; the total fits (checked above), so only a mesh in disconnected parts can fail.
    std::vector<int> seen(mesh.nCells, -1), queue;
    for (int c = 0; c < mesh.nCells; ++c) {
        double excess = excessOf(c);
        if (excess <= 0.0) continue;
        solid[c] -= excess;
        report.movedVolume += excess;
        queue.assign(1, c);
        seen[c] = c;
        for (std::size_t q = 0; q < queue.size() && excess > 0.0; ++q) {
            const int cell = queue[q];
            const double freeRoom = maxSolids * mesh.cellVolumes[cell] - solid[cell];
            if (freeRoom > 0.0) {
                const double put = std::min(freeRoom, excess);
                solid[cell] += put;
                excess -= put;
            }
            for (int k = mesh.neighbourOffsets[cell]; k < mesh.neighbourOffsets[cell + 1]; ++k) {
                const int nb = mesh.neighbours[k];
                if (seen[nb] != c) {
                    seen[nb] = c;
                    queue.push_back(nb);
                }
            }
        }
        if (excess > 1e-12 * maxSolids * mesh.cellVolumes[c]) {
            std::ostringstream msg;
            msg << "coupling: the solids-fraction limiter cannot place " << excess << " m^3 of solids of cell " << c
                << ": the cells connected to it are full (a mesh in disconnected parts?). Remedy: fewer particles "
                << "in that part of the mesh, or a lower minVoidFraction in constant/couplingProperties";
            throw CouplingError(msg.str());
        }
        solid[c] += excess;  // the round-off left
    }
    return report;
}

}  // namespace denseBed::cfdDem
