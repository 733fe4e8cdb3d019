#pragma once
// TFM solids pressure (Nieuwland/Kuipers KTGF). Convention: GranularState.h.
#include "denseBed/closures/kineticTheory/GranularState.h"

namespace denseBed::closures::kineticTheory {

// P_s = [1 + 2(1 + e) eps g0] eps rho theta [Pa]; Lun et al. (1984) / Nieuwland et al. (1996);
// models.md §3.2 (T4-4), mfm-closures.md §11.
inline double solidsPressure(const GranularState& s) {
    checkGranularState("kineticTheory::solidsPressure", s);
    const double e = s.solidsFraction;
    return requireFinite("kineticTheory::solidsPressure", "P_s",
                         (1.0 + 2.0 * (1.0 + s.restitution) * e * s.radialDistribution) * e * s.density *
                             s.granularTemperature);
}

// P_s = 2 (1 + e) eps^2 rho g0 theta [Pa] (collisional part only, no kinetic eps rho theta term);
// Syamlal, Rogers & O'Brien (1993), MFIX documentation, theory guide, DOE/METC-94/1004.
inline double syamlalRogersOBrienSolidsPressure(const GranularState& s) {
    checkGranularState("kineticTheory::syamlalRogersOBrienSolidsPressure", s);
    const double e = s.solidsFraction;
    return requireFinite("kineticTheory::syamlalRogersOBrienSolidsPressure", "P_s",
                         2.0 * (1.0 + s.restitution) * e * e * s.density * s.radialDistribution *
                             s.granularTemperature);
}
}  // namespace denseBed::closures::kineticTheory
