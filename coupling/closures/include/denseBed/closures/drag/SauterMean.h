#pragma once
#include <cstddef>

#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::drag {

// Sauter mean diameter <d> = (sum_i x_i / d_i)^-1 = sum N d^3 / sum N d^2, with x_i the volume fractions
// of the species (any normalisation) (thesis Eq. 5.4; models.md §2.8.3). A cell with no solids has no
// mean: the caller's single-species diameter is returned as fallback.
inline double sauterMeanDiameter(const double* volumeFractions, const double* diameters, std::size_t n,
                                 double fallback) {
    double volume = 0.0, surface = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        requireNonNegative("drag::sauterMeanDiameter", "volumeFraction", volumeFractions[i]);
        requirePositive("drag::sauterMeanDiameter", "diameter", diameters[i]);
        volume += volumeFractions[i];
        surface += volumeFractions[i] / diameters[i];
    }
    return surface > 0.0 ? volume / surface : fallback;
}

}  // namespace denseBed::closures::drag
