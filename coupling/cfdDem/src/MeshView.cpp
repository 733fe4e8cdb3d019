#include "denseBed/cfdDem/MeshView.h"

#include <cmath>
#include <sstream>

#include "denseBed/cfdDem/CouplingClock.h"

namespace denseBed::cfdDem {

UniformGrid::UniformGrid(const double lo[3], const double hi[3], int nx, int ny, int nz) {
    const int n[3] = {nx, ny, nz};
    for (int d = 0; d < 3; ++d) {
        if (n[d] < 1 || !(hi[d] > lo[d])) {
            std::ostringstream msg;
            msg << "UniformGrid: direction " << d << " needs hi > lo and at least one cell, got [" << lo[d] << ", "
                << hi[d] << "] with " << n[d] << " cells";
            throw CouplingError(msg.str());
        }
        lo_[d] = lo[d], hi_[d] = hi[d], n_[d] = n[d], h_[d] = (hi[d] - lo[d]) / n[d];
    }
    const int cellsTotal = nx * ny * nz;
    centres_.resize(3 * cellsTotal);
    volumes_.assign(cellsTotal, h_[0] * h_[1] * h_[2]);
    offsets_.assign(cellsTotal + 1, 0);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const int c = index(i, j, k);
                centres_[3 * c] = lo[0] + (i + 0.5) * h_[0];
                centres_[3 * c + 1] = lo[1] + (j + 0.5) * h_[1];
                centres_[3 * c + 2] = lo[2] + (k + 0.5) * h_[2];
                const int ijk[3] = {i, j, k};
                for (int d = 0; d < 3; ++d)
                    for (int s = -1; s <= 1; s += 2) {
                        int m[3] = {i, j, k};
                        m[d] = ijk[d] + s;
                        if (m[d] < 0 || m[d] >= n_[d]) continue;
                        neighbours_.push_back(index(m[0], m[1], m[2]));
                    }
                offsets_[c + 1] = static_cast<int>(neighbours_.size());
            }
    view_.nCells = cellsTotal;
    view_.cellCentres = centres_.data();
    view_.cellVolumes = volumes_.data();
    view_.neighbourOffsets = offsets_.data();
    view_.neighbours = neighbours_.data();
}

int UniformGrid::findCell(const double p[3], int) const {
    int ijk[3];
    for (int d = 0; d < 3; ++d) {
        if (!(p[d] >= lo_[d] && p[d] <= hi_[d])) return -1;
        ijk[d] = std::min(static_cast<int>((p[d] - lo_[d]) / h_[d]), n_[d] - 1);
    }
    return index(ijk[0], ijk[1], ijk[2]);
}

}  // namespace denseBed::cfdDem
