#pragma once
// What every drag law sees, and what it gives back, in the normalisation of van der Hoef et al.
// (2005) / Beetstra et al. (2007) used throughout the thesis (models.md §2.2, Eqs. 2.6-2.7):
//   F    = F_d / (3 pi mu_g d eps_g |u_g - v|)               (dimensionless drag, -> 1 in dilute Stokes flow)
//   beta = 18 mu_g eps_g eps_i F / d^2                        (exchange coefficient, kg m^-3 s^-1)
//   Re   = eps_g rho_g |u_g - v| d / mu_g                     (porosity-weighted, models.md §0.2)
// The pressure-gradient force -V_p grad(P) is applied separately ("model A", models.md §1 item 3).
#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/core/Constants.h"

namespace denseBed::closures::drag {

struct DragState {
    double solidsFraction;   // phi = 1 - eps_g, all species in the cell [-]
    double speciesFraction;  // eps_i of the species beta is for; = phi for one species or a DEM particle [-]
    double slipVelocity;     // |u_g - v_i| [m/s]
    double diameter;         // d_i of the particle or species [m]
    double sauterDiameter;   // local Sauter mean <d> of the solids [m]; = d_i for one species
    double gasDensity;       // rho_g [kg/m^3]
    double gasViscosity;     // mu_g [Pa s]

    // One species (or one DEM particle): eps_i = phi and <d> = d.
    static DragState monodisperse(double phi, double slip, double d, double rhoG = airDensity,
                                  double muG = airViscosity) {
        return {phi, phi, slip, d, d, rhoG, muG};
    }
    // Species i of a mixture with volume fraction eps_i in a cell of total solids fraction phi.
    static DragState polydisperse(double phi, double epsI, double slip, double d, double dSauter,
                                  double rhoG = airDensity, double muG = airViscosity) {
        return {phi, epsI, slip, d, dSauter, rhoG, muG};
    }

    double gasFraction() const { return 1.0 - solidsFraction; }
    // Porosity-weighted particle Reynolds number with the given diameter.
    double reynolds(double d) const { return gasFraction() * gasDensity * slipVelocity * d / gasViscosity; }
    double reynolds() const { return reynolds(diameter); }
    // Polydispersity factor y_i = d_i / <d> (thesis Eq. 5.3).
    double diameterRatio() const { return diameter / sauterDiameter; }
};

struct DragResult {
    double F;     // dimensionless drag, Eq. 2.6
    double beta;  // exchange coefficient of species i, Eq. 2.7 with eps_i [kg m^-3 s^-1]
    double Re;    // Reynolds number the law used
};

// Eq. 2.7 generalised to a species: beta_i = 18 mu eps_g eps_i F / d_i^2 (models.md §2.2, §4.5).
inline double exchangeCoefficient(const DragState& s, double F) {
    return 18.0 * s.gasViscosity * s.gasFraction() * s.speciesFraction * F / (s.diameter * s.diameter);
}

// Force on one particle per unit slip velocity, 3 pi mu d eps_g F = V_p beta/(1 - eps_g) [kg/s] (models.md §2.2).
inline double particleDragCoefficient(const DragState& s, double F) {
    return 3.0 * pi * s.gasViscosity * s.diameter * s.gasFraction() * F;
}

// Range checks shared by every law: a state outside them is an error, not a clipped value.
inline void checkDragState(const char* law, const DragState& s) {
    requireInRangeHalfOpen(law, "solidsFraction", s.solidsFraction, 0.0, 1.0, "[0, 1)");
    requireInRange(law, "speciesFraction", s.speciesFraction, 0.0, s.solidsFraction, "[0, solidsFraction]");
    requireNonNegative(law, "slipVelocity", s.slipVelocity);
    requirePositive(law, "diameter", s.diameter);
    requirePositive(law, "sauterDiameter", s.sauterDiameter);
    requirePositive(law, "gasDensity", s.gasDensity);
    requirePositive(law, "gasViscosity", s.gasViscosity);
}

inline DragResult makeResult(const DragState& s, double F, double Re) {
    return {F, exchangeCoefficient(s, F), Re};
}

}  // namespace denseBed::closures::drag
