#pragma once
// Solids wall boundary of the TFM: the Johnson & Jackson (1987) partial-slip condition.
#include <cmath>

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/kineticTheory/GranularState.h"

namespace denseBed::closures::kineticTheory {

// Johnson & Jackson (1987), J. Fluid Mech. 176, 67 (their wall shear stress with the KTGF collision
// frequency): tau_w = -c u_slip, c = pi sqrt(3) phi' rho_s eps_s g0 sqrt(theta) / (6 eps_max) [kg/m^2/s],
// phi' the specularity coefficient (0: free slip, 1: diffuse walls), theta in m^2/s^2. The wall balance
// mu_s du/dn = -c u_slip with the mixture-volume shear viscosity mu_s (GranularState.h) gives the
// partial-slip fraction of the wall velocity.
inline double johnsonJacksonSlipCoefficient(const GranularState& s, double specularity, double maxPacking) {
    constexpr const char* where = "kineticTheory::johnsonJacksonSlipCoefficient";
    checkGranularState(where, s);
    requireInRange(where, "specularity", specularity, 0.0, 1.0, "[0, 1]");
    requireInRangeHalfOpen(where, "maxPacking", maxPacking, 0.0, 1.0, "(0, 1)");
    requirePositive(where, "maxPacking", maxPacking);
    return pi * std::sqrt(3.0) * specularity * s.density * s.solidsFraction * s.radialDistribution *
           std::sqrt(s.granularTemperature) / (6.0 * maxPacking);
}

// Share of the wall velocity taken from the wall (refValue 0) in a partial-slip face: the discrete balance
// mu_s (u_c - u_w) / delta = c u_w gives u_w = (1 - f) u_c with f = c / (c + mu_s / delta); delta is
// the wall-to-cell-centre distance. 0 when both vanish (no solids at the wall: free slip).
inline double partialSlipFraction(double slipCoefficient, double shearViscosity, double wallDistance) {
    constexpr const char* where = "kineticTheory::partialSlipFraction";
    requireNonNegative(where, "slipCoefficient", slipCoefficient);
    requireNonNegative(where, "shearViscosity", shearViscosity);
    requirePositive(where, "wallDistance", wallDistance);
    const double denominator = slipCoefficient + shearViscosity / wallDistance;
    return denominator > 0.0 ? slipCoefficient / denominator : 0.0;
}

}  // namespace denseBed::closures::kineticTheory
