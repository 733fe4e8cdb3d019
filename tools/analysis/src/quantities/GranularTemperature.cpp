#include "denseBed/analysis/quantities/GranularTemperature.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/closures/core/Constants.h"

namespace denseBed::analysis::quantities {

namespace {

struct Accumulator {
    // Per cell: M_k = sum m_i, P_k = sum m_i c_i (Eq. 2.42) over all species.
    std::vector<double> mass, px, py, pz;
};

// Local (grid) or global (one cell) temperatures into sp.cell*/local* or sp.global*.
void temperatures(const readers::ParticleSnapshot& s, const std::vector<double>& m, const std::vector<std::size_t>& cell,
                  std::size_t nCells, std::map<int, SpeciesTemperature>& out, bool global) {
    Accumulator a{std::vector<double>(nCells, 0.0), std::vector<double>(nCells, 0.0), std::vector<double>(nCells, 0.0),
                  std::vector<double>(nCells, 0.0)};
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = global ? 0 : cell[i];
        a.mass[k] += m[i];
        a.px[k] += m[i] * s.vx[i];
        a.py[k] += m[i] * s.vy[i];
        a.pz[k] += m[i] * s.vz[i];
    }
    // v_k = P_k / M_k (Eq. 2.43); per species sums of m_i |c_i - v_k|^2 and |c_i - v_k|^2 (Eq. 2.44).
    struct Sums {
        std::vector<double> j, u, vol;
        std::vector<std::size_t> count;
    };
    std::map<int, Sums> sums;
    for (auto& kv : out) sums[kv.first] = Sums{std::vector<double>(nCells, 0.0), std::vector<double>(nCells, 0.0),
                                               std::vector<double>(nCells, 0.0), std::vector<std::size_t>(nCells, 0)};
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = global ? 0 : cell[i];
        const double ux = s.vx[i] - a.px[k] / a.mass[k], uy = s.vy[i] - a.py[k] / a.mass[k], uz = s.vz[i] - a.pz[k] / a.mass[k];
        const double c2 = ux * ux + uy * uy + uz * uz;
        Sums& t = sums[s.type[i]];
        t.j[k] += m[i] * c2;
        t.u[k] += c2;
        t.vol[k] += s.hasRadius() ? closures::sphereVolume(2.0 * s.radius[i]) : m[i];
        ++t.count[k];
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (auto& kv : out) {
        SpeciesTemperature& sp = kv.second;
        const Sums& t = sums[kv.first];
        if (global) {
            sp.globalJ = t.j[0] / (3.0 * static_cast<double>(t.count[0]));
            sp.globalM2s2 = t.u[0] / (3.0 * static_cast<double>(t.count[0]));
            continue;
        }
        sp.cellJ.assign(nCells, nan);
        sp.cellM2s2.assign(nCells, nan);
        double wj = 0.0, wu = 0.0, w = 0.0;
        sp.cellsUsed = 0;
        for (std::size_t k = 0; k < nCells; ++k) {
            if (t.count[k] == 0) continue;
            ++sp.cellsUsed;
            sp.cellJ[k] = t.j[k] / (3.0 * static_cast<double>(t.count[k]));
            sp.cellM2s2[k] = t.u[k] / (3.0 * static_cast<double>(t.count[k]));
            // <theta_j> = sum_k eps_j,k theta_k,j / sum_k eps_j,k (Eq. 2.41); equal cells: eps ~ volume.
            wj += t.vol[k] * sp.cellJ[k];
            wu += t.vol[k] * sp.cellM2s2[k];
            w += t.vol[k];
        }
        sp.localJ = wj / w;
        sp.localM2s2 = wu / w;
    }
}

}  // namespace

SnapshotTemperature granularTemperature(const readers::ParticleSnapshot& s, const TemperatureOptions& o) {
    const std::string at = "temperature: snapshot at timestep " + std::to_string(s.timestep);
    if (s.size() == 0) throw AnalysisError(at + " has no particles");
    if (!s.hasVelocity()) throw AnalysisError(at + " has no velocity columns (expected vx vy vz in the ATOMS header)");
    if (!s.hasMass() && !s.hasRadius())
        throw AnalysisError(at + " has neither mass nor radius/diameter columns (expected one of them for m_i)");
    for (int a = 0; a < 3; ++a)
        if (o.cells[a] < 1) throw AnalysisError("temperature: grid cells must be >= 1 in each direction");
    auto bounds = o.boundsFromBox ? s.box : o.bounds;
    for (int a = 0; a < 3; ++a)
        if (!(bounds[a][1] > bounds[a][0])) throw AnalysisError(at + ": grid bounds must have hi > lo on every axis");
    const std::size_t n = s.size();
    std::vector<double> m(n);
    for (std::size_t i = 0; i < n; ++i) m[i] = s.hasMass() ? s.mass[i] : o.density * closures::sphereVolume(2.0 * s.radius[i]);
    const std::size_t nCells = static_cast<std::size_t>(o.cells[0]) * o.cells[1] * o.cells[2];
    std::vector<std::size_t> cell(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t idx[3];
        for (int a = 0; a < 3; ++a) {
            const double f = (s.coordinate(a)[i] - bounds[a][0]) / (bounds[a][1] - bounds[a][0]);
            // Particles on or just outside the bounds go to the edge cells.
            idx[a] = static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(f * o.cells[a])), 0, o.cells[a] - 1));
        }
        cell[i] = idx[0] + static_cast<std::size_t>(o.cells[0]) * (idx[1] + static_cast<std::size_t>(o.cells[1]) * idx[2]);
    }
    SnapshotTemperature out;
    out.timestep = s.timestep;
    for (std::size_t i = 0; i < n; ++i) ++out.species[s.type[i]].count;
    temperatures(s, m, cell, nCells, out.species, false);
    temperatures(s, m, cell, 1, out.species, true);
    return out;
}

}  // namespace denseBed::analysis::quantities
