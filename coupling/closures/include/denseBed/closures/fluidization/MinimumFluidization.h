#pragma once
// Minimum fluidization velocity: Ergun for one species, mixing rules for mixtures
// (models.md §2.10; cases.md §7.2, §8.1).
#include <cstddef>

#include "denseBed/closures/core/Constants.h"

namespace denseBed::closures::fluidization {

// Ar = rho_g (rho_p - rho_g) g d^3 / mu_g^2.
double archimedesNumber(double diameter, double particleDensity, double gasDensity = airDensity,
                        double gasViscosity = airViscosity, double gravity = standardGravity);

// Ergun (1952) at incipient fluidization, solved for Re_mf (models.md §2.10):
//   (1.75/(psi eps^3)) Re^2 + (150 (1 - eps)/(psi^2 eps^3)) Re = Ar,  U_mf = Re mu_g/(rho_g d).
// The thesis uses eps_mf = 0.40 ("critical voidage", Table 6.2) and spheres (psi = 1).
struct ErgunUmfInput {
    double diameter;                       // [m]
    double particleDensity;                // [kg/m^3]
    double gasDensity = airDensity;        // [kg/m^3]
    double gasViscosity = airViscosity;    // [Pa s]
    double voidageAtUmf = 0.40;            // eps_mf [-]
    double sphericity = 1.0;               // psi [-]
    double gravity = standardGravity;      // [m/s^2]
};
double ergunMinimumFluidizationVelocity(const ErgunUmfInput& in);

// Cheung, Nienow & Rowe (1974): U_mf,mix = U_mf,S (U_mf,L/U_mf,S)^(x_L^2), x_L the mass fraction of the
// large (jetsam) species (cases.md §7.2: reproduces Table 6.2 "predicted" for Cases I-V).
double cheungMixtureUmf(double umfSmall, double umfLarge, double massFractionLarge);

// Ternary and higher: the fraction-weighted geometric mean prod_i U_mf,i^x_i. It reproduces the
// 1.17 m/s the thesis attributes to "Obata et al. (1982)" for Case VI; the true Obata form is
// unverified (models.md §2.10, §9 item 15). x_i are mass fractions summing to 1.
double geometricMeanMixtureUmf(const double* umf, const double* massFractions, std::size_t n);

}  // namespace denseBed::closures::fluidization
