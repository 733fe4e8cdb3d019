#include "denseBed/closures/kineticTheory/MixtureRadialDistribution.h"

#include <cstdio>

namespace denseBed::closures::kineticTheory {

// xi_3/xi_2 with n_k = 6 eps_k/(pi sigma_k^3): sum n sigma^3 / sum n sigma^2 = sum eps / sum(eps/sigma).
double sauterMeanDiameter(const double* solidsFractions, const double* diameters, int n) {
    constexpr const char* where = "kineticTheory::sauterMeanDiameter";
    double volume = 0.0, surface = 0.0;
    for (int k = 0; k < n; ++k) {
        char name[40];
        if (!(diameters[k] > 0.0) || !std::isfinite(diameters[k])) {
            std::snprintf(name, sizeof name, "diameter[%d]", k);
            throwOutOfRange(where, name, diameters[k], "(0, inf)");
        }
        if (!(solidsFractions[k] >= 0.0 && solidsFractions[k] < 1.0)) {
            std::snprintf(name, sizeof name, "solidsFraction[%d]", k);
            throwOutOfRange(where, name, solidsFractions[k], "[0, 1)");
        }
        volume += solidsFractions[k];
        surface += solidsFractions[k] / diameters[k];
    }
    if (!(surface > 0.0)) throwOutOfRange(where, "sum of solidsFraction", volume, "(0, 1)");
    return volume / surface;
}

}  // namespace denseBed::closures::kineticTheory
