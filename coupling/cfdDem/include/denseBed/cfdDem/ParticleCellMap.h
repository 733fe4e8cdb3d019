#pragma once
// Particles -> cells (solid volume, drag coefficients, Sauter-mean sums) and cells -> particles (gas
// velocity, void fraction, pressure gradient), with one set of kernel weights per particle per flow step.
// Conservation: sum over cells of the mapped solid volume = sum of particle volumes to round-off.
// Storage grows only when the particle count grows; nothing is allocated per step otherwise.
#include <cstddef>
#include <vector>

#include "denseBed/cfdDem/VoidFractionKernel.h"

namespace denseBed::cfdDem {

struct ParticleArrays {
    std::size_t count = 0;
    const double* position = nullptr;  // [count][3]
    const double* radius = nullptr;    // [count]
};

struct LimiterReport {
    int overfullCells = 0;          // cells above the maximum solids fraction before redistribution
    double movedVolume = 0.0;       // solid volume moved to neighbours [m^3]
    int sweeps = 0;
};

class ParticleCellMap {
public:
    ParticleCellMap(const MeshView& mesh, const CellLocator& locator, const VoidFractionKernel& kernel);

    // Parallel runs: the kernel works on `mesh` (a block of the global lattice around this rank's cells)
    // and only the shares of this rank's own cells are kept, renumbered: remap[b] = own cell of block cell
    // b, or -1 (another rank's cell; that rank keeps the share). Target arrays of scatter/solidVolume and
    // the cell fields of gather then have nTargetCells entries. nullptr: no renumbering (serial).
    void setCellRemap(const int* remap, int nTargetCells);

    // Locates every particle (hint: its cell last time) and computes its weights. A particle whose centre
    // is in no cell is an error (CouplingError naming the particle index and position).
    void update(const ParticleArrays& particles);

    // Adds w_ak * value_a to cellSum[k] (size nCells), for a per-particle scalar (e.g. volume, K, K v_x).
    void scatter(const double* perParticle, std::size_t stride, double* cellSum) const;
    // Solid volume per cell [m^3] (cleared first).
    void solidVolume(const ParticleArrays& particles, double* cellVolume) const;
    // value_a = sum_k w_ak cellField[k * stride + component].
    void gather(const double* cellField, std::size_t stride, std::size_t component, double* perParticle,
                std::size_t outStride) const;

    std::size_t count() const { return count_; }
    // Weights of particle a: cells()[offset(a) .. offset(a+1)), weights() alike.
    std::size_t offset(std::size_t particle) const { return offset_[particle]; }
    const int* cells() const { return cells_.data(); }
    const double* weights() const { return weights_.data(); }

private:
    const MeshView& mesh_;
    const CellLocator& locator_;
    const VoidFractionKernel& kernel_;
    const int* remap_ = nullptr;
    int nTarget_;
    std::size_t count_ = 0;
    std::vector<int> centreCell_;
    std::vector<std::size_t> offset_;  // CSR over particles
    std::vector<int> cells_;
    std::vector<double> weights_;
    KernelWeights scratch_;
};

// Moves solid volume out of cells whose solids fraction exceeds maxSolidsFraction into face neighbours,
// proportionally to their free room, until none exceeds it (total conserved to round-off). Throws
// CouplingError if the mesh cannot hold the solids. Returns what it did, for the log.
LimiterReport limitSolidsFraction(const MeshView& mesh, double maxSolidsFraction, double* cellSolidVolume,
                                  int maxSweeps = 1000);

}  // namespace denseBed::cfdDem
