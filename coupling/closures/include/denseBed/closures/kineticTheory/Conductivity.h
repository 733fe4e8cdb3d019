#pragma once
// TFM granular conductivity (Nieuwland/Kuipers KTGF). Convention: GranularState.h
// (mixture-volume, q = -kappa grad(theta), theta in m^2/s^2; the Kuipers per-solids-fraction value
// is this / eps_s; the MFM kappa per grad(theta in J) is this / m_p).
#include <cmath>

#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/kineticTheory/GranularState.h"

namespace denseBed::closures::kineticTheory {

// kappa_s = c_kappa (75/384) pi rho d sqrt(theta/pi) [1 + (6/5)(1 + e) eps g0]^2 / (((1 + e)/2) g0)
//           + 2 eps^2 rho d g0 (1 + e) sqrt(theta/pi)   [kg m^-1 s^-1];
// Nieuwland et al. (1996) / Kuipers group, models.md §3.2 (times eps_s), mfm-closures.md §11.
// sonineFactor = c_kappa (1.02513 Chapman-Cowling, 1 for first Sonine).
inline double granularConductivity(const GranularState& s,
                                   double sonineFactor = chapmanCowlingConductivityFactor) {
    constexpr const char* where = "kineticTheory::granularConductivity";
    checkGranularState(where, s);
    requirePositive(where, "sonineFactor", sonineFactor);
    const double e = s.solidsFraction, g0 = s.radialDistribution, r = s.restitution;
    const double sq = std::sqrt(s.granularTemperature / pi);
    const double K = 1.0 + 1.2 * (1.0 + r) * e * g0;
    const double kinetic = sonineFactor * (75.0 / 384.0) * pi * s.density * s.diameter * sq * K * K /
                           (0.5 * (1.0 + r) * g0);
    const double collisional = 2.0 * e * e * s.density * s.diameter * g0 * (1.0 + r) * sq;
    return requireFinite(where, "kappa_s", kinetic + collisional);
}

}  // namespace denseBed::closures::kineticTheory
