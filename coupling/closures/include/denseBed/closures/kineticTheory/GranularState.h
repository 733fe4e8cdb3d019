#pragma once
// The state every two-fluid (TFM) kinetic-theory closure sees, in the Nieuwland/Kuipers KTGF of the
// thesis (models.md §3.2; van der Hoef et al. 2006, Nieuwland et al. 1996, Goldschmidt et al. 2001).
//
// CONVENTION (all TFM closures): MIXTURE-VOLUME coefficients, as mfm_reference.py tfm():
//   stress tau_s = -[(lambda - 2/3 mu) div(u_s) I + mu (grad u_s + grad u_s^T)] enters as -div(tau_s),
//   heat flux q = -kappa grad(theta). The Kuipers per-solids-fraction form of models.md §3.2
//   (momentum equation with div(eps_s tau_s)) uses mu/eps_s, lambda/eps_s, kappa/eps_s.
//   Pressure and dissipation have no such factor. theta is the TFM granular temperature <C^2>/3 [m^2/s^2].
#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/kineticTheory/RadialDistributions.h"

namespace denseBed::closures::kineticTheory {

// Chapman-Cowling third-approximation corrections on the kinetic (dilute) parts, Kuipers convention
// (models.md §3.2). Pass 1.0 for the strict first Sonine approximation.
inline constexpr double chapmanCowlingViscosityFactor = 1.016;
inline constexpr double chapmanCowlingConductivityFactor = 1.02513;

struct GranularState {
    double solidsFraction;       // eps_s [-]
    double diameter;             // d_p [m]
    double density;              // rho_s, particle material density [kg/m^3]
    double granularTemperature;  // theta = <C^2>/3 [m^2/s^2]
    double restitution;          // e (normal, particle-particle) [-]
    double radialDistribution;   // g0(eps_s) at contact [-] (RadialDistributions.h)
};

// Range checks shared by every TFM closure: a state outside them is an error, not a clipped value.
inline void checkGranularState(const char* where, const GranularState& s) {
    requireInRangeHalfOpen(where, "solidsFraction", s.solidsFraction, 0.0, 1.0, "[0, 1)");
    requirePositive(where, "diameter", s.diameter);
    requirePositive(where, "density", s.density);
    requireNonNegative(where, "granularTemperature", s.granularTemperature);
    requireInRange(where, "restitution", s.restitution, 0.0, 1.0, "[0, 1]");
    requirePositive(where, "radialDistribution", s.radialDistribution);
}

// A checked state with g0 from the chosen RDF at eps_s (default Ma-Ahmadi, models.md §3.3).
inline GranularState granularState(double solidsFraction, double diameter, double density,
                                   double granularTemperature, double restitution, double maxPacking,
                                   const RadialDistributionModel& rdf = defaultRadialDistributionModel()) {
    GranularState s{solidsFraction, diameter, density, granularTemperature, restitution,
                    rdf.g0(solidsFraction, maxPacking)};
    checkGranularState("kineticTheory::granularState", s);
    return s;
}

}  // namespace denseBed::closures::kineticTheory
