#pragma once
#include <cmath>

#include "denseBed/closures/drag/DragState.h"

namespace denseBed::closures::drag {

// Garside & Al-Dibouni (1977) through Syamlal & O'Brien (1988) (models.md §2.8.7):
//   beta = (3/4) C_D eps_g phi rho_g |u - v| / (V_r^2 d),  C_D = (0.63 + 4.8 sqrt(V_r/Re_s))^2,
//   Re_s = rho_g d |u - v| / mu_g (not porosity-weighted),
// so F = C_D Re_s / (24 V_r^2), written as (0.63 sqrt(Re_s) + 4.8 sqrt(V_r))^2 / (24 V_r^2) to stay
// finite at Re_s = 0.
inline double garsideTerminalVelocityRatio(double eps, double ReS) {
    const double A = std::pow(eps, 4.14);
    const double B = eps <= 0.85 ? 0.8 * std::pow(eps, 1.28) : std::pow(eps, 2.65);
    const double x = 0.06 * ReS;
    return 0.5 * (A - x + std::sqrt(x * x + 0.12 * ReS * (2.0 * B - A) + A * A));
}

struct Garside {
    static constexpr const char* name = "Garside";
    static constexpr const char* citation = "Garside & Al-Dibouni (1977) via Syamlal & O'Brien (1988); models.md §2.8.7";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double eps = s.gasFraction();
        const double ReS = s.gasDensity * s.slipVelocity * s.diameter / s.gasViscosity;
        const double Vr = garsideTerminalVelocityRatio(eps, ReS);
        const double root = 0.63 * std::sqrt(ReS) + 4.8 * std::sqrt(Vr);
        return makeResult(s, root * root / (24.0 * Vr * Vr), s.reynolds());
    }
};

}  // namespace denseBed::closures::drag
