#include "denseBed/analysis/quantities/Heights.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/closures/core/Constants.h"

namespace denseBed::analysis::quantities {

namespace seg = closures::segregation;

SnapshotHeights HeightCalculator::compute(const readers::ParticleSnapshot& s) {
    const auto& c = s.coordinate(options_.verticalAxis);
    const double bottom = options_.bottomFromBox ? s.box[options_.verticalAxis][0] : options_.bottom;
    SnapshotHeights out;
    out.timestep = s.timestep;
    out.count = s.size();
    if (s.size() == 0) throw AnalysisError("heights: snapshot at timestep " + std::to_string(s.timestep) + " has no particles");
    for (auto& kv : buffers_) kv.second.clear();
    all_.resize(s.size());
    const bool hasR = s.hasRadius();
    for (std::size_t i = 0; i < s.size(); ++i) {
        double h = c[i] - bottom;
        if (h < 0.0) {
            if (h < -options_.belowBottomTolerance)
                throw AnalysisError("heights: particle " + std::to_string(s.id.empty() ? static_cast<long long>(i + 1) : s.id[i]) +
                                    " at timestep " + std::to_string(s.timestep) + " is " + std::to_string(-h) +
                                    " m below the bottom (expected heights >= 0: check --axis and --bottom)");
            h = 0.0;
        }
        all_[i] = h;
        buffers_[s.type[i]].push_back(h);
        SpeciesHeight& sp = out.species[s.type[i]];
        sp.volume += hasR ? closures::sphereVolume(2.0 * s.radius[i]) : 1.0;
    }
    out.meanHeight = seg::averageHeight(all_);
    for (auto& kv : out.species) {
        const auto& b = buffers_[kv.first];
        kv.second.count = b.size();
        kv.second.meanHeight = seg::averageHeight(b);
    }
    return out;
}

const SpeciesHeight& SnapshotHeights::of(int type) const {
    auto it = species.find(type);
    if (it == species.end() || it->second.count == 0)
        throw AnalysisError("snapshot at timestep " + std::to_string(timestep) + " has no particles of type " + std::to_string(type));
    return it->second;
}

double SnapshotHeights::volumeFraction(const std::vector<int>& types) const {
    double total = 0.0, part = 0.0;
    for (const auto& kv : species) total += kv.second.volume;
    for (int t : types) {
        auto it = species.find(t);
        if (it != species.end()) part += it->second.volume;
    }
    return total > 0.0 ? part / total : 0.0;
}

// Volume weights for lumped classes (models.md §6.3), folded pairwise with the closures function.
double SnapshotHeights::lumpedHeight(const std::vector<int>& types) const {
    if (types.empty()) throw AnalysisError("lumpedHeight: no types given");
    double mean = of(types[0]).meanHeight, volume = of(types[0]).volume;
    for (std::size_t k = 1; k < types.size(); ++k) {
        const auto& sp = of(types[k]);
        mean = seg::lumpedAverageHeight(mean, volume, sp.meanHeight, sp.volume);
        volume += sp.volume;
    }
    return mean;
}

BinarySegregation binarySegregation(const SnapshotHeights& h, const std::vector<int>& small, const std::vector<int>& large,
                                    double xSmall) {
    BinarySegregation b;
    b.meanHeightSmall = h.lumpedHeight(small);
    b.meanHeightLarge = h.lumpedHeight(large);
    if (xSmall > 0.0) {
        b.xSmall = xSmall;
    } else {
        double vs = 0.0, vl = 0.0;
        for (int t : small) vs += h.of(t).volume;
        for (int t : large) vl += h.of(t).volume;
        b.xSmall = vs / (vs + vl);
    }
    b.s = seg::binarySegregationIndex(b.meanHeightSmall, b.meanHeightLarge, b.xSmall);  // Eq. 2.40
    return b;
}

TernarySegregation ternarySegregation(const SnapshotHeights& h, const SnapshotHeights& h0, int small, int medium, int large,
                                      seg::TernaryComposition x) {
    TernarySegregation t;
    if (!(x.small > 0.0)) {
        const double vs = h.of(small).volume, vm = h.of(medium).volume, vl = h.of(large).volume;
        const double v = vs + vm + vl;
        x = {vs / v, vm / v, vl / v};
    }
    t.x = x;
    const double hS = h.of(small).meanHeight, hM = h.of(medium).meanHeight, hL = h.of(large).meanHeight;
    const double hML = seg::lumpedAverageHeight(hM, h.of(medium).volume, hL, h.of(large).volume);
    const double hSM = seg::lumpedAverageHeight(hS, h.of(small).volume, hM, h.of(medium).volume);
    t.sA = seg::ternarySegregationIndexA(hS, hML, x.small);  // Eqs. 6.9-6.11
    t.sB = seg::ternarySegregationIndexB(hSM, hL, x.large);  // Eqs. 6.12-6.14
    const double h0all = seg::initialMeanHeight(x, h0.of(small).meanHeight, h0.of(medium).meanHeight, h0.of(large).meanHeight);
    t.etaSmall = seg::heightIndex(hS, h0all);  // Eq. 6.15
    t.etaMedium = seg::heightIndex(hM, h0all);
    t.etaLarge = seg::heightIndex(hL, h0all);
    return t;
}

}  // namespace denseBed::analysis::quantities
