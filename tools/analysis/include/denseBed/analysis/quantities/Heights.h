#pragma once
// Average particle heights per species and overall, and the segregation indices of one DEM snapshot
// (models.md §6.1-6.4). Every formula is the closures library's (closures/segregation); this file only
// gathers the particles of each species.
#include <cstddef>
#include <map>
#include <vector>

#include "denseBed/analysis/readers/LiggghtsDump.h"
#include "denseBed/closures/segregation/SegregationIndex.h"

namespace denseBed::analysis::quantities {

struct HeightOptions {
    int verticalAxis = 2;      // 0, 1, 2 = x, y, z (LIGGGHTS: z)
    bool bottomFromBox = true; // h = coordinate - box lo of the vertical axis ...
    double bottom = 0.0;       // ... or minus this when bottomFromBox is false
    // Heights slightly below the bottom (wall overlap) are clamped to 0 down to -tolerance [m];
    // lower ones are an error (the wrong axis or bottom).
    double belowBottomTolerance = 1e-3;
};

struct SpeciesHeight {
    std::size_t count = 0;
    double volume = 0.0;      // sum of sphereVolume(2r) [m^3]; = count when the dump has no radius
    double meanHeight = 0.0;  // <h_p> = (1/N_p) sum h_i (Eq. 2.38 per species) [m]
};

struct SnapshotHeights {
    long long timestep = 0;
    std::size_t count = 0;
    double meanHeight = 0.0;                 // <h> over all particles (Eq. 2.38) [m]
    std::map<int, SpeciesHeight> species;    // by LIGGGHTS type
    // Overall volume fraction of a set of types (0 when none present).
    double volumeFraction(const std::vector<int>& types) const;
    // Volume-weighted mean height of the lumped class of `types` (models.md §6.3).
    double lumpedHeight(const std::vector<int>& types) const;
    const SpeciesHeight& of(int type) const;  // throws AnalysisError when the type is absent
};

// Reuses internal buffers: create one per stream of snapshots.
class HeightCalculator {
public:
    explicit HeightCalculator(HeightOptions options = {}) : options_(options) {}
    SnapshotHeights compute(const readers::ParticleSnapshot& snapshot);

private:
    HeightOptions options_;
    std::map<int, std::vector<double>> buffers_;
    std::vector<double> all_;
};

// Binary index s (Goldschmidt et al. 2003, Eq. 2.40) of one snapshot; small/large are sets of
// types. xSmall <= 0: use the snapshot's volume fraction of the small types.
struct BinarySegregation {
    double meanHeightSmall = 0.0, meanHeightLarge = 0.0, xSmall = 0.0, s = 0.0;
};
BinarySegregation binarySegregation(const SnapshotHeights& h, const std::vector<int>& small,
                                    const std::vector<int>& large, double xSmall = -1.0);

// Ternary s_A, s_B (Eqs. 6.9-6.14) and height indices eta_p (Eq. 6.15) against the initial heights h0.
struct TernarySegregation {
    closures::segregation::TernaryComposition x;
    double sA = 0.0, sB = 0.0;
    double etaSmall = 0.0, etaMedium = 0.0, etaLarge = 0.0;
};
// x.small <= 0: fractions from the snapshot volumes. initial: the t = 0 snapshot (may be h itself).
TernarySegregation ternarySegregation(const SnapshotHeights& h, const SnapshotHeights& initial, int small, int medium,
                                      int large, closures::segregation::TernaryComposition x = {});

}  // namespace denseBed::analysis::quantities
