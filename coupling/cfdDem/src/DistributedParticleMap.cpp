#include "denseBed/cfdDem/DistributedParticleMap.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "denseBed/cfdDem/CouplingClock.h"

namespace denseBed::cfdDem {

DistributedParticleMap::DistributedParticleMap(MPI_Comm comm, const Lattice& lattice, const int* ownIjk, int nOwn,
                                               const VoidFractionKernel& kernel)
    : lattice_(lattice), kernel_(kernel), nOwn_(nOwn), exchange_(comm) {
    if (nOwn > 0) {
        for (int d = 0; d < 3; ++d) ownLo_[d] = lattice.n[d], ownHi_[d] = 0;
        for (int c = 0; c < nOwn; ++c)
            for (int d = 0; d < 3; ++d) {
                const int g = ownIjk[3 * c + d];
                if (g < 0 || g >= lattice.n[d]) {
                    std::ostringstream msg;
                    msg << "DistributedParticleMap: own cell " << c << " has ijk[" << d << "] = " << g
                        << ", outside the lattice's 0 .. " << lattice.n[d] - 1;
                    throw CouplingError(msg.str());
                }
                ownLo_[d] = std::min(ownLo_[d], g);
                ownHi_[d] = std::max(ownHi_[d], g + 1);
            }
        const int m0 = ownHi_[0] - ownLo_[0], m1 = ownHi_[1] - ownLo_[1], m2 = ownHi_[2] - ownLo_[2];
        ownOfIjk_.assign(static_cast<std::size_t>(m0) * m1 * m2, -1);
        for (int c = 0; c < nOwn; ++c) {
            const int* g = ownIjk + 3 * c;
            int& slot = ownOfIjk_[(g[0] - ownLo_[0]) + m0 * ((g[1] - ownLo_[1]) + m1 * (g[2] - ownLo_[2]))];
            if (slot >= 0) {
                std::ostringstream msg;
                msg << "DistributedParticleMap: own cells " << slot << " and " << c << " are the same lattice cell ("
                    << g[0] << ", " << g[1] << ", " << g[2] << ")";
                throw CouplingError(msg.str());
            }
            slot = c;
        }
        for (int d = 0; d < 3; ++d) {
            box_.lo[d] = lattice.lo[d] + ownLo_[d] * lattice.h[d];
            box_.hi[d] = lattice.lo[d] + ownHi_[d] * lattice.h[d];
        }
    }
    exchange_.setBox(box_);
}

int DistributedParticleMap::ownCell(const int ijk[3]) const {
    if (nOwn_ == 0) return -1;
    for (int d = 0; d < 3; ++d)
        if (ijk[d] < ownLo_[d] || ijk[d] >= ownHi_[d]) return -1;
    const int m0 = ownHi_[0] - ownLo_[0], m1 = ownHi_[1] - ownLo_[1];
    return ownOfIjk_[(ijk[0] - ownLo_[0]) + m0 * ((ijk[1] - ownLo_[1]) + m1 * (ijk[2] - ownLo_[2]))];
}

void DistributedParticleMap::ensureBlock(double rMax) {
    // A received particle lies within `reach` of the own box and its kernel within `reach` of it: the block
    // holds every cell within 2 reach of the own box, plus two cells.
    const double reach = kernel_.reach(rMax);
    if (map_ && reach <= blockReach_) return;
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
        const int halo = static_cast<int>(std::ceil(2.0 * reach / lattice_.h[d])) + 2;
        lo[d] = nOwn_ ? ownLo_[d] - halo : 0;  // no own cells: nothing is sent here; a one-cell block
        hi[d] = nOwn_ ? ownHi_[d] + halo : 1;
    }
    block_ = std::make_unique<LatticeBlock>(lattice_, lo, hi);
    const int nBlock = block_->mesh().nCells;
    blockToOwn_.resize(nBlock);
    for (int b = 0; b < nBlock; ++b) {
        int g[3];
        block_->ijk(b, g);
        blockToOwn_[b] = ownCell(g);
    }
    map_ = std::make_unique<ParticleCellMap>(block_->mesh(), *block_, kernel_);
    map_->setCellRemap(blockToOwn_.data(), nOwn_);
    blockReach_ = reach;
}

void DistributedParticleMap::update(std::size_t n, const double* rows, int width, const int* tags) {
    if (width < 4) throw CouplingError("DistributedParticleMap: rows need at least x, y, z, r (width >= 4)");
    width_ = width;
    double rMax = 0.0;
    reach_.resize(n);
    x_.resize(3 * n);  // scratch for the positions to route
    for (std::size_t a = 0; a < n; ++a) {
        const double* row = rows + a * width;
        int ijk[3];
        if (!lattice_.locate(row, ijk)) {
            std::ostringstream msg;
            msg << "coupling: particle " << (tags ? tags[a] : static_cast<int>(a)) << " at (" << row[0] << ", "
                << row[1] << ", " << row[2] << ") is outside the gas mesh: created outside it, or it went through "
                   "a wall or past the outlet. Remedy: create the particles inside the mesh, with the LIGGGHTS "
                   "walls on the mesh boundary (a closed box for the particles)";
            throw CouplingError(msg.str());
        }
        rMax = std::max(rMax, row[3]);
        reach_[a] = kernel_.reach(row[3]);
        for (int d = 0; d < 3; ++d) x_[3 * a + d] = row[d];
    }
    MPI_Allreduce(MPI_IN_PLACE, &rMax, 1, MPI_DOUBLE, MPI_MAX, exchange_.comm());
    ensureBlock(rMax);
    exchange_.route(n, x_.data(), reach_.data());
    exchange_.forward(rows, width, received_);
    const std::size_t m = exchange_.receivedCount();
    x_.resize(3 * m);
    r_.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
        for (int d = 0; d < 3; ++d) x_[3 * j + d] = received_[j * width + d];
        r_[j] = received_[j * width + 3];
    }
    map_->update({m, x_.data(), r_.data()});
}

}  // namespace denseBed::cfdDem
