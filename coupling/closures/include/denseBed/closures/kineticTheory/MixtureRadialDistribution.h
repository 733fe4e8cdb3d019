#pragma once
// Pair radial distribution at contact for a polydisperse mixture by the Santos, Yuste & Lopez de Haro
// (1999) mapping of a monodisperse g0 (thesis Eq. 2.34-2.35; models.md §4.3; mfm-closures.md §4.1):
//   g_ij = 1/(1 - eps) + [g0(eps) - 1/(1 - eps)] * z_ij,  z_ij = sigma_i sigma_j / (sigma_ij <sigma>),
//   sigma_ij = (sigma_i + sigma_j)/2,  <sigma> = xi_3/xi_2 = sum eps_k / sum(eps_k/sigma_k) (Sauter mean).
// For identical species z_ij = 1 and g_ij = g0. eps is the TOTAL solids fraction of the cell.
#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::kineticTheory {

// Sauter mean diameter xi_3/xi_2 = sum eps_k / sum(eps_k/sigma_k) of n species [m]; the species with
// eps_k = 0 do not count. ClosureError if every eps_k is zero or an argument is out of range.
double sauterMeanDiameter(const double* solidsFractions, const double* diameters, int n);

// Santos-Yuste-Lopez de Haro mapping factor z_ij = sigma_i sigma_j / (sigma_ij <sigma>) [-].
inline double santosMappingFactor(double diameterI, double diameterJ, double sauterDiameter) {
    return diameterI * diameterJ / (0.5 * (diameterI + diameterJ) * sauterDiameter);
}

// g_ij at contact [-] from the monodisperse g0 at the total solids fraction (Santos et al. 1999;
// mfm-closures.md eq. 4.1). Checks: diameters, sauterDiameter and g0 > 0 and finite, 0 <= solidsFraction < 1.
inline double mixtureContactValue(double diameterI, double diameterJ, double sauterDiameter,
                                  double solidsFraction, double g0) {
    constexpr const char* where = "kineticTheory::mixtureContactValue";
    requirePositive(where, "diameterI", diameterI);
    requirePositive(where, "diameterJ", diameterJ);
    requirePositive(where, "sauterDiameter", sauterDiameter);
    requireInRangeHalfOpen(where, "solidsFraction", solidsFraction, 0.0, 1.0, "[0, 1)");
    requirePositive(where, "g0", g0);
    const double dilute = 1.0 / (1.0 - solidsFraction);
    return dilute + (g0 - dilute) * santosMappingFactor(diameterI, diameterJ, sauterDiameter);
}

}  // namespace denseBed::closures::kineticTheory
