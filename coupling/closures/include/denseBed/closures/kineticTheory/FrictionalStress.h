#pragma once
// Frictional (enduring-contact) solids stress of the continuum models, optional (the thesis has none;
// models.md §3.2). Mixture-volume convention of GranularState.h: the normal stress adds to P_s and the
// viscosity to mu_s.
#include <cmath>

#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::kineticTheory {

struct JohnsonJacksonFrictionCoefficients {
    double Fr;                // [Pa]
    double eta;               // exponent of (eps - eps_min) [-]
    double p;                 // exponent of (eps_max - eps) [-]
    double minSolidsFraction; // eps_min, onset of enduring contacts [-]
    double delta;             // smallest eps_max - eps in the denominator (keeps P_f finite) [-]
};

// P_f = Fr (eps - eps_min)^eta / max(eps_max - eps, delta)^p for eps > eps_min, else 0 [Pa];
// Johnson & Jackson (1987), J. Fluid Mech. 176, 67, with delta as in OpenFOAM v1912 (alphaDeltaMin).
// dPdEps: dP_f/d eps at fixed eps_max [Pa].
inline double johnsonJacksonFrictionalPressure(double eps, double epsMax, const JohnsonJacksonFrictionCoefficients& c,
                                               double* dPdEps = nullptr) {
    if (dPdEps) *dPdEps = 0.0;
    if (!(eps > c.minSolidsFraction)) return 0.0;
    const double gap = std::max(epsMax - eps, c.delta);
    const double num = std::pow(eps - c.minSolidsFraction, c.eta);
    const double P = c.Fr * num / std::pow(gap, c.p);
    if (dPdEps) {
        *dPdEps = c.Fr * (c.eta * std::pow(eps - c.minSolidsFraction, c.eta - 1.0) / std::pow(gap, c.p) +
                          (epsMax - eps > c.delta ? c.p * num / std::pow(gap, c.p + 1.0) : 0.0));
    }
    return requireFinite("kineticTheory::johnsonJacksonFrictionalPressure", "P_f", P);
}

// mu_f = P_f sin(phi) / (2 sqrt(I_2D)), capped at maxViscosity [Pa s]; Schaeffer (1987), J. Differ. Equ.
// 66, 19. I_2D = devD:devD / 2 is the second invariant of the deviatoric strain rate [1/s^2]; phi the
// angle of internal friction [rad]. A solid body (I_2D = 0) with P_f > 0 gets maxViscosity.
inline double schaefferFrictionalViscosity(double frictionalPressure, double angleOfInternalFriction,
                                           double deviatoricStrainRateInvariant, double maxViscosity) {
    constexpr const char* where = "kineticTheory::schaefferFrictionalViscosity";
    requireNonNegative(where, "frictionalPressure", frictionalPressure);
    requireInRange(where, "angleOfInternalFriction", angleOfInternalFriction, 0.0, 1.5707963267948966,
                   "[0, pi/2] rad");
    requireNonNegative(where, "deviatoricStrainRateInvariant", deviatoricStrainRateInvariant);
    requirePositive(where, "maxViscosity", maxViscosity);
    const double num = frictionalPressure * std::sin(angleOfInternalFriction);
    if (num <= 0.0) return 0.0;
    const double den = 2.0 * std::sqrt(deviatoricStrainRateInvariant);
    return num >= maxViscosity * den ? maxViscosity : num / den;
}

}  // namespace denseBed::closures::kineticTheory
