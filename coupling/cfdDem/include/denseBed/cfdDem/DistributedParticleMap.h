#pragma once
// The particle <-> cell map of a parallel run (docs/parallel.md, denseDemFoam): a ParticleCellMap over
// the particles this rank received, in which each rank keeps only the kernel shares of its own cells.
//
//   * the gas mesh is a uniform lattice (Lattice); this rank owns some of its cells (any set: the
//     decomposition need not be boxes);
//   * update(): every DEM rank sends its particles (rows: x, y, z, r and any further columns, e.g. K and v)
//     to the ranks whose box of own cells lies within the kernel's reach (ParticleExchange); each rank
//     runs the kernel on a block of the lattice around its cells (LatticeBlock: the same cells and the
//     same arithmetic on every rank) and keeps the shares of its own cells, renumbered to its local order;
//   * each sub-volume of a particle lies in exactly one cell of the lattice and so is counted on exactly
//     one rank: the solid volume summed over the ranks is the particles' volume to round-off, for
//     particles straddling processor boundaries and walls alike;
//   * cells -> particles: map().gather() over the received particles gives this rank's partial sums;
//     exchange().reverseSum() adds them up on each particle's DEM rank.
#include <mpi.h>

#include <cstddef>
#include <memory>
#include <vector>

#include "denseBed/cfdDem/Lattice.h"
#include "denseBed/cfdDem/ParticleCellMap.h"
#include "denseBed/cfdDem/ParticleExchange.h"

namespace denseBed::cfdDem {

class DistributedParticleMap {
public:
    // Collective. ownIjk: the global ijk of each of this rank's nOwn cells, in its local cell order (the
    // order of the cell arrays given to scatter/gather); nOwn may be 0.
    DistributedParticleMap(MPI_Comm comm, const Lattice& lattice, const int* ownIjk, int nOwn,
                           const VoidFractionKernel& kernel);

    // Collective. n local DEM particles, `width` >= 4 doubles each (x, y, z, r, then anything that should
    // travel with them); tags name a particle outside the mesh in the CouplingError that reports it (the
    // rank that holds it throws; the caller stops the run).
    void update(std::size_t n, const double* rows, int width, const int* tags);

    // The received particles of the last update(): rows as sent, grouped by source rank.
    std::size_t receivedCount() const { return exchange_.receivedCount(); }
    const double* receivedRows() const { return received_.data(); }
    int width() const { return width_; }
    ParticleArrays receivedParticles() const { return {receivedCount(), x_.data(), r_.data()}; }

    // Weights over the received particles, cells = this rank's own cells (local order).
    const ParticleCellMap& map() const { return *map_; }
    ParticleExchange& exchange() { return exchange_; }
    const Box& ownBox() const { return box_; }
    // Own cell of a global ijk, or -1.
    int ownCell(const int ijk[3]) const;

private:
    void ensureBlock(double rMax);

    const Lattice lattice_;
    const VoidFractionKernel& kernel_;
    int nOwn_;
    int ownLo_[3] = {0, 0, 0}, ownHi_[3] = {0, 0, 0};
    std::vector<int> ownOfIjk_;  // over [ownLo, ownHi)
    Box box_;
    ParticleExchange exchange_;
    std::unique_ptr<LatticeBlock> block_;
    std::vector<int> blockToOwn_;
    double blockReach_ = -1.0;
    std::unique_ptr<ParticleCellMap> map_;
    int width_ = 0;
    std::vector<double> reach_, received_, x_, r_;
};

}  // namespace denseBed::cfdDem
