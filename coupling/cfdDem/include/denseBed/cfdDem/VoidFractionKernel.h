#pragma once
// Particle -> cell weights: which cells receive which share of a particle's volume (and of its momentum
// exchange; the gas is interpolated back to the particle with the same weights, so the exchange is
// consistent). The thesis does not say how (models.md §2.7, §9 item 8); three kernels, by name:
//   centre   : all to the cell holding the centre (noisy at Delta x / d ~ 1.3, models.md §2.7)
//   divided  : 26 equal-volume sub-volumes of the sphere (3 equal-volume shells, 6 + 8 + 12 directions),
//              each to the cell holding its satellite point (CFDEMcoupling's "divided" idea)
//   diffused : Gaussian weights exp(-r^2 / (2 sigma^2)) V_cell over the cells within 3 sigma,
//              sigma = bandwidth * d (default 1): smooth for cells of about d_p
// Weights always sum to 1 over cells inside the mesh: a share whose satellite point lies outside
// (a particle straddling a wall or patch) goes to the centre cell, so no solid volume is dropped.
#include <memory>
#include <string>

#include "denseBed/cfdDem/MeshView.h"

namespace denseBed::cfdDem {

struct KernelWeights {
    static constexpr int capacity = 96;
    int count = 0;
    int cell[capacity];
    double weight[capacity];

    void clear() { count = 0; }
    void add(int c, double w);  // merges a repeated cell
};

class VoidFractionKernel {
public:
    virtual ~VoidFractionKernel() = default;
    virtual const char* name() const = 0;
    // Weights of a particle of radius r at x whose centre is in `centreCell` (>= 0).
    virtual void weights(const double x[3], double r, int centreCell, const MeshView& mesh,
                         const CellLocator& locator, KernelWeights& out) const = 0;
    // How far from the centre of a particle of radius r the cells it puts weight in can lie: the cells
    // with weight are within this distance of the centre, except the centre cell (parallel routing).
    virtual double reach(double r) const = 0;
};

// Kernel by name ("centre", "divided", "diffused"); `bandwidth` is sigma/d for "diffused".
// CouplingError listing the valid names for anything else.
std::unique_ptr<VoidFractionKernel> makeVoidFractionKernel(const std::string& name, double bandwidth = 1.0);
const char* voidFractionKernelNames();

}  // namespace denseBed::cfdDem
