#include "denseBed/cfdDem/Lattice.h"

#include <algorithm>
#include <sstream>

#include "denseBed/cfdDem/CouplingClock.h"

namespace denseBed::cfdDem {

bool Lattice::locate(const double p[3], int ijk[3]) const {
    for (int d = 0; d < 3; ++d) {
        const double f = (p[d] - lo[d]) / h[d];
        if (!(f >= 0.0 && f <= n[d])) return false;
        ijk[d] = std::min(static_cast<int>(f), n[d] - 1);
    }
    return true;
}

LatticeBlock::LatticeBlock(const Lattice& lattice, const int lo[3], const int hi[3]) : lattice_(lattice) {
    long total = 1;
    for (int d = 0; d < 3; ++d) {
        lo_[d] = std::max(0, lo[d]);
        hi_[d] = std::min(lattice.n[d], hi[d]);
        if (hi_[d] <= lo_[d]) {
            std::ostringstream msg;
            msg << "LatticeBlock: direction " << d << " has no cells: [" << lo[d] << ", " << hi[d]
                << ") clipped to the lattice's " << lattice.n[d] << " cells";
            throw CouplingError(msg.str());
        }
        m_[d] = hi_[d] - lo_[d];
        total *= m_[d];
    }
    const int cells = static_cast<int>(total);
    centres_.resize(3 * static_cast<std::size_t>(cells));
    volumes_.assign(cells, lattice.h[0] * lattice.h[1] * lattice.h[2]);
    offsets_.assign(cells + 1, 0);
    neighbours_.reserve(6 * static_cast<std::size_t>(cells));
    for (int b = 0; b < cells; ++b) {
        int g[3];
        ijk(b, g);
        for (int d = 0; d < 3; ++d) centres_[3 * b + d] = lattice.lo[d] + (g[d] + 0.5) * lattice.h[d];
        // The order of UniformGrid: -x, +x, -y, +y, -z, +z.
        const int l[3] = {g[0] - lo_[0], g[1] - lo_[1], g[2] - lo_[2]};
        for (int d = 0; d < 3; ++d)
            for (int s = -1; s <= 1; s += 2) {
                int m[3] = {l[0], l[1], l[2]};
                m[d] += s;
                if (m[d] < 0 || m[d] >= m_[d]) continue;
                neighbours_.push_back(m[0] + m_[0] * (m[1] + m_[1] * m[2]));
            }
        offsets_[b + 1] = static_cast<int>(neighbours_.size());
    }
    view_.nCells = cells;
    view_.cellCentres = centres_.data();
    view_.cellVolumes = volumes_.data();
    view_.neighbourOffsets = offsets_.data();
    view_.neighbours = neighbours_.data();
}

void LatticeBlock::ijk(int b, int out[3]) const {
    out[0] = lo_[0] + b % m_[0];
    out[1] = lo_[1] + (b / m_[0]) % m_[1];
    out[2] = lo_[2] + b / (m_[0] * m_[1]);
}

int LatticeBlock::findCell(const double p[3], int) const {
    int g[3];
    if (!lattice_.locate(p, g)) return -1;
    for (int d = 0; d < 3; ++d)
        if (g[d] < lo_[d] || g[d] >= hi_[d]) return -1;
    return (g[0] - lo_[0]) + m_[0] * ((g[1] - lo_[1]) + m_[1] * (g[2] - lo_[2]));
}

}  // namespace denseBed::cfdDem
