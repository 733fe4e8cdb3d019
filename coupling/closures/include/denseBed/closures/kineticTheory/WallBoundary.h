#pragma once
// Solids wall boundary of the TFM: the Johnson & Jackson (1987) partial-slip and granular-energy conditions.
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

// Johnson & Jackson (1987), granular energy at the wall (their Eq. for the fluctuation energy flux):
//   kappa_s dtheta/dn = G - D (n out of the flow), the production by slip
//   G = pi sqrt(3) phi' rho_s eps_s g0 sqrt(theta) u_slip^2 / (6 eps_max)   [W/m^2]
// and the dissipation by inelastic particle-wall collisions
//   D = sqrt(3) pi (1 - e_w^2) rho_s eps_s g0 theta^(3/2) / (4 eps_max)      [W/m^2],
// theta in m^2/s^2, u_slip the solids speed relative to the wall, e_w the particle-wall restitution.
inline double johnsonJacksonWallEnergyProduction(const GranularState& s, double specularity, double maxPacking,
                                                 double slipSpeed) {
    requireNonNegative("kineticTheory::johnsonJacksonWallEnergyProduction", "slipSpeed", slipSpeed);
    return johnsonJacksonSlipCoefficient(s, specularity, maxPacking) * slipSpeed * slipSpeed;
}
inline double johnsonJacksonWallDissipation(const GranularState& s, double wallRestitution, double maxPacking) {
    constexpr const char* where = "kineticTheory::johnsonJacksonWallDissipation";
    checkGranularState(where, s);
    requireInRange(where, "wallRestitution", wallRestitution, 0.0, 1.0, "[0, 1]");
    requireInRangeHalfOpen(where, "maxPacking", maxPacking, 0.0, 1.0, "(0, 1)");
    requirePositive(where, "maxPacking", maxPacking);
    return std::sqrt(3.0) * pi * (1.0 - wallRestitution * wallRestitution) * s.density * s.solidsFraction *
           s.radialDistribution * std::pow(s.granularTemperature, 1.5) / (4.0 * maxPacking);
}

}  // namespace denseBed::closures::kineticTheory
