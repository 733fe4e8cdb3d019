#pragma once
// Granular temperature of a DEM snapshot per species (models.md §6.5, thesis Eqs. 2.41-2.44):
// local (per cell of a user grid; the cell's mass-weighted mean velocity comes from ALL particles in
// the cell, Eqs. 2.42, 2.43) and global (the same with the whole grid as one cell). Each in J
// (Eq. 2.44, with m_i) and in m^2/s^2 (m_i dropped, the same mean velocity).
#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include "denseBed/analysis/readers/LiggghtsDump.h"

namespace denseBed::analysis::quantities {

struct TemperatureOptions {
    std::array<int, 3> cells{1, 1, 1};  // user grid nx, ny, nz (equal cells)
    bool boundsFromBox = true;          // grid over the snapshot box, or over `bounds`
    std::array<std::array<double, 2>, 3> bounds{};
    double density = 2526.0;            // kg/m^3 for m_i = rho pi d^3/6 when the dump has no mass (glass)
};

struct SpeciesTemperature {
    std::size_t count = 0;
    double globalJ = 0.0, globalM2s2 = 0.0;  // whole bed as one cell
    double localJ = 0.0, localM2s2 = 0.0;    // bed average of the cell values, Eq. 2.41 (weights eps_j,k)
    std::size_t cellsUsed = 0;               // cells holding particles of the species
    std::vector<double> cellJ, cellM2s2;     // per cell i + nx*(j + ny*k); NaN where the species is absent
};

struct SnapshotTemperature {
    long long timestep = 0;
    std::map<int, SpeciesTemperature> species;  // by LIGGGHTS type
};

// Needs velocities and radius (or mass); throws AnalysisError otherwise.
SnapshotTemperature granularTemperature(const readers::ParticleSnapshot& snapshot, const TemperatureOptions& options);

}  // namespace denseBed::analysis::quantities
