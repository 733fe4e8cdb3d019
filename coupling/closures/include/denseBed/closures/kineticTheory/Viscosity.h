#pragma once
// TFM solids shear and bulk viscosities (Nieuwland/Kuipers KTGF). Convention: GranularState.h
// (mixture-volume; the Kuipers per-solids-fraction value is this / eps_s).
#include <cmath>

#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/kineticTheory/GranularState.h"

namespace denseBed::closures::kineticTheory {

// lambda_s = (4/3) eps^2 rho d g0 (1 + e) sqrt(theta/pi) [Pa s]; Lun et al. (1984);
// models.md §3.2 (times eps_s), mfm-closures.md §5.
inline double solidsBulkViscosity(const GranularState& s) {
    checkGranularState("kineticTheory::solidsBulkViscosity", s);
    const double e = s.solidsFraction;
    return requireFinite("kineticTheory::solidsBulkViscosity", "lambda_s",
                         (4.0 / 3.0) * e * e * s.density * s.diameter * s.radialDistribution *
                             (1.0 + s.restitution) * std::sqrt(s.granularTemperature / pi));
}

// mu_s = c_mu (5/96) pi rho d sqrt(theta/pi) [1 + (4/5)(1 + e) eps g0]^2 / (((1 + e)/2) g0)
//        + (4/5) eps^2 rho d g0 (1 + e) sqrt(theta/pi)   [Pa s];
// Nieuwland et al. (1996) / Kuipers group, models.md §3.2 (times eps_s), mfm-closures.md §11.
// sonineFactor = c_mu (1.016 Chapman-Cowling, 1 for first Sonine).
inline double solidsShearViscosity(const GranularState& s, double sonineFactor = chapmanCowlingViscosityFactor) {
    constexpr const char* where = "kineticTheory::solidsShearViscosity";
    checkGranularState(where, s);
    requirePositive(where, "sonineFactor", sonineFactor);
    const double e = s.solidsFraction, g0 = s.radialDistribution, r = s.restitution;
    const double sq = std::sqrt(s.granularTemperature / pi);
    const double K = 1.0 + 0.8 * (1.0 + r) * e * g0;
    const double kinetic = sonineFactor * (5.0 / 96.0) * pi * s.density * s.diameter * sq * K * K /
                           (0.5 * (1.0 + r) * g0);
    const double collisional = 0.8 * e * e * s.density * s.diameter * g0 * (1.0 + r) * sq;
    return requireFinite(where, "mu_s", kinetic + collisional);
}

// Gidaspow (1994), "Multiphase flow and fluidization", ch. 9: the form above with the strict first
// Sonine approximation (c_mu = 1); the two differ only in that factor.
inline double gidaspowShearViscosity(const GranularState& s) { return solidsShearViscosity(s, 1.0); }
// mu_s = eps rho d sqrt(pi theta) / (6 (3 - e)) [1 + (2/5)(1 + e)(3e - 1) eps g0]
//        + (4/5) eps^2 rho d g0 (1 + e) sqrt(theta/pi)   [Pa s];
// Syamlal, Rogers & O'Brien (1993), MFIX theory guide (no dilute 1/g0 term: mu_s -> 0 as eps -> 0).
inline double syamlalShearViscosity(const GranularState& s) {
    constexpr const char* where = "kineticTheory::syamlalShearViscosity";
    checkGranularState(where, s);
    const double e = s.solidsFraction, g0 = s.radialDistribution, r = s.restitution;
    const double kinetic = e * s.density * s.diameter * std::sqrt(pi * s.granularTemperature) / (6.0 * (3.0 - r)) *
                           (1.0 + 0.4 * (1.0 + r) * (3.0 * r - 1.0) * e * g0);
    const double collisional =
        0.8 * e * e * s.density * s.diameter * g0 * (1.0 + r) * std::sqrt(s.granularTemperature / pi);
    return requireFinite(where, "mu_s", kinetic + collisional);
}
}  // namespace denseBed::closures::kineticTheory
