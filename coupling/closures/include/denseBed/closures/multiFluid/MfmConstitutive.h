#pragma once
// N-species multi-fluid model (MFM) constitutive functions of van Sint Annaland et al. (2009) as
// re-derived in mfm-closures.md (revised Enskog theory for a hard-sphere mixture, near-elastic
// eta_ij = (1 + e_ij)/2 factors, mixture Maxwellian at u_s and one mixture theta, first Sonine
// approximation, Santos-Yuste-Lopez de Haro g_ij). Reference implementation: mfm_reference.py closures().
//
// CONVENTIONS (mfm-closures.md §2):
//   * theta is the MIXTURE granular temperature in J (theta = m_i <C_i^2>/3); for N = 1, theta = m theta'.
//   * Transport coefficients are MIXTURE-VOLUME: tau_s = -2 mu_s S - lambda_s div(u_s) I,
//     q = -kappa_s grad(theta [J]) + sum_i ell_i v_i. The Kuipers per-solids-fraction form is value/eps_s.
//   * For N = 1 (or N identical species) every quantity equals the TFM of kineticTheory/ (with the same
//     Sonine factors): p_s = solidsPressure, mu_s = solidsShearViscosity, lambda_s = solidsBulkViscosity,
//     m kappa_s = granularConductivity, gamma0/gamma1 = collisionalDissipation* (theta' = theta/m).
//
// Per cell: one call of multiFluidClosures(input, result). No heap allocation: every vector and matrix
// has the fixed maximum size maxSpecies (Eigen fixed-max storage). Species with eps_i < 1e-10 are dropped
// from the cell (their n_i counts as 0 in every sum and they are excluded from the linear systems); their
// per-species outputs are those of a test particle of zero concentration: g_ij, the K factors, mu_i^ex,
// H_ij are evaluated, kinetic fluxes (b_i, h_i, ell_i, K_ij, t_i, p_i, mu_i, lambda_i) are 0 and theta_i = theta.
// A cell with every species dropped returns the empty-cell values: g_ij = g0(0), zero fluxes, T = theta I.
#include <array>

#include <Eigen/Core>

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/kineticTheory/GranularState.h"
#include "denseBed/closures/kineticTheory/MaxPacking.h"
#include "denseBed/closures/kineticTheory/RadialDistributions.h"

namespace denseBed::closures::multiFluid {

inline constexpr int maxSpecies = 8;
inline constexpr double droppedSpeciesFraction = 1e-10;        // eps_i below this: dropped (§7.6)
inline constexpr double speciesTemperatureMinSolids = 1e-4;    // theta_i only where eps > this (§3)
inline constexpr double speciesTemperatureMinRatio = 0.2;      // clip of 1 + h_i div(u) (§3)
inline constexpr double speciesTemperatureMaxRatio = 5.0;

using SpeciesArray = std::array<double, maxSpecies>;
using SpeciesVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, maxSpecies, 1>;
using SpeciesMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, maxSpecies, maxSpecies>;

struct MfmOptions {
    // 2 (default): second Sonine term in diffusion kept -> Schur-corrected friction K and thermal force t;
    // 1: first approximation K = K(0) = (8/3) kappa_ij s_ij, t = 0 (mfm-closures.md §7.3, §13).
    int sonineDiffusion = 2;
    // c_mu, c_kappa on the kinetic parts (mfm-closures.md §7.1, §7.4). Default: the Kuipers TFM values,
    // so that identical species reproduce the default TFM; 1.0 for strict first Sonine.
    double viscositySonineFactor = kineticTheory::chapmanCowlingViscosityFactor;
    double conductivitySonineFactor = kineticTheory::chapmanCowlingConductivityFactor;
    // Also solve the mixture formulation, D and D^T (mfm-closures.md §7.3(b)); off by default.
    bool mixtureDiffusion = false;
};

struct MfmInput {
    int numberOfSpecies = 1;   // N, 1..maxSpecies
    SpeciesArray diameter{};   // sigma_i [m]
    SpeciesArray density{};    // rho_i, material density [kg/m^3]
    SpeciesArray solidsFraction{};  // eps_i [-]; sum < maxPacking
    std::array<SpeciesArray, maxSpecies> restitution{};  // e_ij [-], symmetric, in [0, 1]
    double granularTemperature = 0.0;  // mixture theta [J], > 0
    double maxPacking = kineticTheory::thesisMaxPacking;  // eps_max of g0, per cell (MaxPacking.h)
    kineticTheory::RadialDistributionModel radialDistribution = kineticTheory::defaultRadialDistributionModel();
    double velocityDivergence = 0.0;  // div(u_s) [1/s]: species temperatures and total dissipation only
    MfmOptions options;

    // Every pair e_ij = e.
    void setRestitution(double e) {
        for (auto& row : restitution) row.fill(e);
    }
};

struct MfmResult {
    int numberOfSpecies = 0;  // N
    int activeSpecies = 0;    // species kept (eps_i >= 1e-10)

    // ---- state (§2)
    SpeciesVector particleMass;   // m_i = pi rho_i sigma_i^3/6 [kg]
    SpeciesVector numberDensity;  // n_i [1/m^3] (0 for a dropped species)
    double totalNumberDensity = 0;          // n [1/m^3]
    double solidsFraction = 0;              // eps = sum of kept eps_i [-]
    double radialDistribution = 0;          // g0(eps) [-]
    double radialDistributionDerivative = 0;  // g0'(eps) [-]
    double reducedExcessFreeEnergy = 0;     // A_s(eps) = 4 int_0^eps g0 [-]
    SpeciesMatrix contactValue;             // g_ij, Santos et al. (4.1) [-]

    // ---- pressure (§4.2)
    double pressure = 0;            // p_s (4.2) [Pa]
    SpeciesVector partialPressure;  // p_i (4.3), sum = p_s [Pa]

    // ---- collisional-transfer factors (§7)
    SpeciesVector shearFactor;       // K_i^mu [-]
    SpeciesVector conductionFactor;  // K_i^kappa [-]
    SpeciesVector thermalFactor;     // K_i^T [-]
    SpeciesVector dufourFactor;      // K_i^D [-]

    // ---- shear viscosity (§7.1, §8.1, §8.4)
    SpeciesVector shearCoefficient;    // b_i [s]
    SpeciesVector kineticViscosity;    // eta_i^k = n_i theta b_i/2 [Pa s] (without c_mu)
    double kineticShearViscosity = 0;       // c_mu sum eta_i^k K_i^mu [Pa s]
    double collisionalShearViscosity = 0;   // mu_c0 [Pa s]
    double shearViscosity = 0;              // mu_s [Pa s]
    SpeciesVector partialShearViscosity;    // mu_i, sum = mu_s [Pa s]

    // ---- bulk viscosity and species temperatures (§7.2, §8.2)
    SpeciesMatrix energyExchange;        // Q_ij [1/(m^3 s)]
    SpeciesVector compressionWorkExcess; // Delta_i [-]
    SpeciesVector temperatureCoefficient;  // h_i [s], sum n_i h_i = 0
    SpeciesVector speciesTemperature;    // theta_i = theta clip(1 + h_i div u, 0.2, 5) where eps > 1e-4 [J]
    int clippedSpeciesTemperatures = 0;  // how many theta_i the clip changed (never silent)
    double collisionalBulkViscosity = 0;      // lambda_c0 [Pa s]
    double nonEquipartitionBulkViscosity = 0; // lambda_h = (theta/2) sum Q_ij (h_i - h_j)^2 >= 0 [Pa s]
    double bulkViscosity = 0;                 // lambda_s [Pa s]
    SpeciesVector partialBulkViscosity;       // lambda_i, sum = lambda_s [Pa s]

    // ---- heat flux (§7.4): q = -kappa_s grad theta + sum ell_i v_i
    double kineticConductivity = 0;      // c_kappa kappa_kin [1/(m s)]
    double collisionalConductivity = 0;  // kappa_c0 [1/(m s)]
    double conductivity = 0;             // kappa_s [1/(m s)] (TFM units: m kappa_s for N = 1)
    SpeciesVector dufourCoefficient;     // ell_i [Pa]

    // ---- solid-solid momentum exchange (§7.3(a), §9): Phi_i = sum_j K_ij (u_j - u_i) + t_i grad ln theta
    SpeciesMatrix frictionOperator;            // K~ (symmetric, K~ 1 = 0) [kg/(m^3 s)]
    SpeciesMatrix friction;                    // K_ij = -K~_ij (i != j), 0 on the diagonal [kg/(m^3 s)]
    SpeciesMatrix frictionFirstApproximation;  // K(0)_ij = (8/3) kappa_ij s_ij (i != j), 0 on the diagonal
    SpeciesVector thermalForce;                // t_i, sum = 0 [Pa] (0 for sonineDiffusion 1)

    // ---- dissipation (§5): gamma = gamma0 - gamma1 div(u_s)
    double dissipationRate = 0;                 // gamma0 [W/m^3]
    double dissipationDivergenceCoefficient = 0;  // gamma1 [Pa]
    double dissipation = 0;                     // gamma0 - gamma1 * input.velocityDivergence [W/m^3]

    // ---- thermodynamics (§4.3, §4.4)
    double excessFreeEnergy = 0;              // F^ex [J/m^3]
    SpeciesVector excessChemicalPotential;    // mu_i^ex/theta [-] (elastic)
    SpeciesMatrix chemicalPotentialHessian;   // H_ij = d(mu_i^ex/theta)/dn_j [m^3]
    double chemicalPotentialRestitution = 0;  // eta_bar = sum x_i x_j eta_ij [-]
    SpeciesMatrix thermodynamicForceMatrix;   // T_ik = theta (delta_ik + eta_bar n_i H_ik) [J]

    // ---- mixture formulation (§7.3(b)), only with options.mixtureDiffusion
    bool hasMixtureDiffusion = false;
    SpeciesMatrix diffusion;             // D [m^2/s], v_i = -sum_l D_il d_l - D_i^T grad ln theta
    SpeciesVector thermalDiffusion;      // D^T from the thermal force only [m^2/s]
    SpeciesVector thermalDiffusionFull;  // D^T + D d^T (d^T_i = (n_i K_i^T - w_i p_s/theta)/n) [m^2/s]
};

// All MFM constitutive functions for one cell (mfm-closures.md §7.7). ClosureError on bad input:
// numberOfSpecies outside [1, 8], diameter/density <= 0, eps_i outside [0, 1), sum eps_i outside
// [0, maxPacking), maxPacking outside (0, 1), e_ij outside [0, 1] or not symmetric, theta <= 0,
// sonineDiffusion not 1 or 2, Sonine factors <= 0.
void multiFluidClosures(const MfmInput& input, MfmResult& result);

}  // namespace denseBed::closures::multiFluid
