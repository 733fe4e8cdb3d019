#pragma once
// TFM collisional dissipation of granular energy (Nieuwland/Kuipers KTGF; models.md §3.2):
//   gamma_s = 3 (1 - e^2) eps^2 rho g0 theta [(4/d) sqrt(theta/pi) - div(u_s)]  [W/m^3]
//           = gamma0 - gamma1 div(u_s).
// gamma has no eps_s factor issue (same in both conventions of GranularState.h).
#include <cmath>

#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/kineticTheory/GranularState.h"

namespace denseBed::closures::kineticTheory {

// gamma0 = 3 (1 - e^2) eps^2 rho g0 theta (4/d) sqrt(theta/pi) [W/m^3]; Lun et al. (1984); models.md §3.2.
inline double collisionalDissipationRate(const GranularState& s) {
    constexpr const char* where = "kineticTheory::collisionalDissipationRate";
    checkGranularState(where, s);
    const double e = s.solidsFraction, r = s.restitution;
    return requireFinite(where, "gamma0",
                         3.0 * (1.0 - r * r) * e * e * s.density * s.radialDistribution * s.granularTemperature *
                             (4.0 / s.diameter) * std::sqrt(s.granularTemperature / pi));
}

// gamma1 = 3 (1 - e^2) eps^2 rho g0 theta [Pa], the coefficient of -div(u_s); models.md §3.2.
inline double collisionalDissipationDivergenceCoefficient(const GranularState& s) {
    constexpr const char* where = "kineticTheory::collisionalDissipationDivergenceCoefficient";
    checkGranularState(where, s);
    const double e = s.solidsFraction, r = s.restitution;
    return requireFinite(where, "gamma1",
                         3.0 * (1.0 - r * r) * e * e * s.density * s.radialDistribution * s.granularTemperature);
}

// gamma_s = gamma0 - gamma1 div(u_s) [W/m^3]; velocityDivergence = div(u_s) [1/s]; models.md §3.2.
inline double collisionalDissipation(const GranularState& s, double velocityDivergence) {
    requireFinite("kineticTheory::collisionalDissipation", "velocityDivergence", velocityDivergence);
    return requireFinite("kineticTheory::collisionalDissipation", "gamma_s",
                         collisionalDissipationRate(s) -
                             collisionalDissipationDivergenceCoefficient(s) * velocityDivergence);
}

// Jenkins & Savage (1983), J. Fluid Mech. 130, 187: gamma_s = 12 (1 - e^2) eps^2 rho g0 theta^3/2 / (d sqrt(pi)),
// the rate above without the div(u_s) term, so gamma1 = 0 [Pa] (OpenFOAM's kineticTheory uses this form).
inline double jenkinsSavageDivergenceCoefficient(const GranularState& s) {
    checkGranularState("kineticTheory::jenkinsSavageDivergenceCoefficient", s);
    return 0.0;
}
}  // namespace denseBed::closures::kineticTheory
