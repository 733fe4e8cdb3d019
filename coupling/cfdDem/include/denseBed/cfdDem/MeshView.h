#pragma once
// An OpenFOAM-free view of the gas mesh, as much as the particle <-> cell mapping needs: cell centres,
// volumes, face neighbours (CSR) and a point locator. The OpenFOAM side wraps an fvMesh; tests and
// block-structured pseudo-2D beds can use UniformGrid, whose locator is O(1).
#include <vector>

namespace denseBed::cfdDem {

struct MeshView {
    int nCells = 0;
    const double* cellCentres = nullptr;    // [nCells][3] [m]
    const double* cellVolumes = nullptr;    // [nCells] [m^3]
    const int* neighbourOffsets = nullptr;  // [nCells + 1]: neighbours of cell c are neighbours[off[c] .. off[c+1])
    const int* neighbours = nullptr;

    const double* centre(int c) const { return cellCentres + 3 * c; }
};

// Which cell holds a point: -1 if none. `hint` is a cell near the point (or -1).
class CellLocator {
public:
    virtual ~CellLocator() = default;
    virtual int findCell(const double point[3], int hint) const = 0;
};

// A uniform Cartesian grid on a box: nx * ny * nz cells, cell index i + nx (j + ny k).
class UniformGrid : public CellLocator {
public:
    UniformGrid(const double lo[3], const double hi[3], int nx, int ny, int nz);

    const MeshView& mesh() const { return view_; }
    int findCell(const double point[3], int hint) const override;
    int index(int i, int j, int k) const { return i + n_[0] * (j + n_[1] * k); }
    int cells(int dir) const { return n_[dir]; }

private:
    double lo_[3], hi_[3], h_[3];
    int n_[3];
    std::vector<double> centres_, volumes_;
    std::vector<int> offsets_, neighbours_;
    MeshView view_;
};

}  // namespace denseBed::cfdDem
