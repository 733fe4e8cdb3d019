#pragma once
// A uniform Cartesian gas mesh as every rank of a parallel run sees it (docs/parallel.md, denseDemFoam):
// the global lattice (origin, spacing, cell counts, the same numbers on every rank) and a block of it, an
// ijk box around one rank's own cells wide enough for the kernel of any particle that rank receives.
//
// Point location uses the global origin and spacing, with the arithmetic of the serial solver's O(1)
// search (foamMeshView): every rank puts a point (a particle centre, a satellite point of the divided
// kernel) in the same global cell, so each sub-volume of a particle is counted by exactly one rank, the
// owner of that cell, also for points on a processor face.
#include <vector>

#include "denseBed/cfdDem/MeshView.h"

namespace denseBed::cfdDem {

struct Lattice {
    double lo[3] = {0.0, 0.0, 0.0};  // the mesh's lower corner [m]
    double h[3] = {1.0, 1.0, 1.0};   // cell size [m]
    int n[3] = {1, 1, 1};            // cells per direction

    // Global ijk of the cell holding p (a point on the upper boundary goes to the last cell); false if p
    // is outside the mesh.
    bool locate(const double p[3], int ijk[3]) const;
    long index(int i, int j, int k) const { return i + static_cast<long>(n[0]) * (j + static_cast<long>(n[1]) * k); }
};

// The cells of `lattice` with ijk in [lo, hi) (clipped to the lattice), as a MeshView (block cell index
// b = (i - lo0) + m0 ((j - lo1) + m1 (k - lo2))) with its locator. Cell centres are lo + (I + 1/2) h with
// the global index I, so every rank's block gives a shared cell the same centre to the last bit.
class LatticeBlock : public CellLocator {
public:
    LatticeBlock(const Lattice& lattice, const int lo[3], const int hi[3]);

    const MeshView& mesh() const { return view_; }
    const Lattice& lattice() const { return lattice_; }
    // The block cell holding p; -1 if p is outside the lattice or outside the block.
    int findCell(const double point[3], int hint) const override;
    // Global ijk of block cell b.
    void ijk(int b, int out[3]) const;
    const int* lo() const { return lo_; }
    const int* hi() const { return hi_; }

private:
    Lattice lattice_;
    int lo_[3], hi_[3], m_[3];
    std::vector<double> centres_, volumes_;
    std::vector<int> offsets_, neighbours_;
    MeshView view_;
};

}  // namespace denseBed::cfdDem
