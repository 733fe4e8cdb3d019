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

// Gidaspow (1994), ch. 9: the form above at c_kappa = 1 (strict first Sonine approximation).
inline double gidaspowGranularConductivity(const GranularState& s) { return granularConductivity(s, 1.0); }
// kappa_s = 15 eps rho d sqrt(pi theta) / (4 (41 - 33 eta))
//           [1 + (12/5) eta^2 (4 eta - 3) eps g0 + (16/(15 pi)) (41 - 33 eta) eta eps g0],  eta = (1 + e)/2;
// Syamlal, Rogers & O'Brien (1993), MFIX theory guide.
inline double syamlalGranularConductivity(const GranularState& s) {
    constexpr const char* where = "kineticTheory::syamlalGranularConductivity";
    checkGranularState(where, s);
    const double e = s.solidsFraction, g0 = s.radialDistribution, eta = 0.5 * (1.0 + s.restitution);
    const double a = 41.0 - 33.0 * eta;
    return requireFinite(where, "kappa_s",
                         15.0 * e * s.density * s.diameter * std::sqrt(pi * s.granularTemperature) / (4.0 * a) *
                             (1.0 + 2.4 * eta * eta * (4.0 * eta - 3.0) * e * g0 +
                              16.0 / (15.0 * pi) * a * eta * e * g0));
}
}  // namespace denseBed::closures::kineticTheory
