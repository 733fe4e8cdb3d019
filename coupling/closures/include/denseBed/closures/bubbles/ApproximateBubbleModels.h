#pragma once
// Approximate bubble-formation models at a slot orifice in a pseudo-2D bed (thesis Ch4 §4.2):
// a cylindrical bubble (radius R_b, depth delta) grows at the orifice while its centre rises
// (height S); it detaches when S = R_b.
//
//   Equation of motion:  g R_b^2 = C_o d/dt (R_b^2 dS/dt)                  (thesis Eq. 4.1)
//   Gas mass balance:    d/dt (pi R_b^2 delta) = Q - 2 pi R_b delta U_ex      (thesis Eq. 4.2)
//   Detachment:          S = R_b  ->  t_det, D_det = 2 R_b(t_det)
//
// Three closures for the exchange (leakage) velocity U_ex (models.md §5.3):
//   HarrisonLeung  Case 1, Harrison & Leung / Davidson-Schuler, U_ex = 0 (analytic and RK4)
//   Zenz           Case 2, Zenz, U_ex = U_mf (RK4; R_b saturates at R_max = Q/(2 pi delta U_mf))
//   CaramHsu       Case 3, Caram & Hsu (1986) in the Nieuwland et al. (1996) form, READING of
//                  models.md §5.3 [T-R lo]:
//                      U_ex = U_mf [1 + (alpha R_b d2R_b/dt2 + beta (dR_b/dt)^2) / (g R_b)]
//                  with alpha = beta = 1 by default, R_b(0) = w_or/2,
//                  dR_b/dt(0) = Q/(2 pi R_b(0) delta) - U_mf, S(0) = dS/dt(0) = 0.
//                  WARNING: this reading does NOT reproduce the thesis's Table 4.7
//                  (it gives t_det = 0.10-0.17 s where the thesis has 0.19-0.26 s). The exact
//                  Caram-Hsu expression must come from Olaofe et al. CES 66 (2011) 2764 or
//                  Nieuwland et al. (1996). alpha, beta and the initial radius are inputs so that
//                  alternative readings can be selected; replacing the closure means replacing
//                  caramHsuRadiusAcceleration() in the .cpp (one function).
//
// Numerics: classical 4th-order Runge-Kutta with a fixed step (thesis L7201-7203). Detachment is the
// first sign change of S - R_b; it is located inside the last step by a bracketed root search on the
// length of a partial RK4 step from the start of that step, so t_det keeps the 4th-order accuracy
// of the integrator (no linear interpolation error).
//
// Singular start of Cases 1/2: R_b = 0 at t = 0 makes the right-hand sides 0/0 (dS/dt = P/R_b^2,
// leakage ~ R_b = sqrt(A)). Cases 1/2 are integrated in the conservative variables of Eqs. 4.1/4.2,
// A = R_b^2 and P = R_b^2 dS/dt, and started at t_0 = 1e-2 t_det,Case1 from the EXACT solution of
// the constant-U_ex problem (bubbleExactConstantExchange below), so the start adds no error and
// the RK4 integration from t_0 on is smooth (4th-order convergence).
//
// Units SI throughout. Every error is a ClosureError naming the function, argument, value and range.
#include <string>
#include <vector>

#include "denseBed/closures/core/Constants.h"

namespace denseBed::closures::bubbles {

enum class BubbleModel { HarrisonLeung, Zenz, CaramHsu };

// Physics name of a model: "HarrisonLeung", "Zenz", "CaramHsu".
const char* bubbleModelName(BubbleModel model);

// Name -> model. Accepts the physics names and the aliases "Case1", "Case2", "Case3"
// (case-insensitive). Throws ClosureError listing the valid names otherwise.
BubbleModel bubbleModelFromName(const std::string& name);

// All models, in case order.
std::vector<BubbleModel> allBubbleModels();

struct BubbleInputs {
    double injectionVelocity = 0.0;        // U_o [m/s], > 0 (no default: 10/15/20 in the thesis)
    double orificeWidth = 0.014;           // w_or [m] (thesis L7037-7041)
    double bedDepth = 0.0;                 // delta [m], > 0 (10/15/18 mm for the 1/2/3 mm small beds)
    double minFluidizationVelocity = 0.0;  // U_mf [m/s]: U_ex of Case 2 and the scale of Case 3 (> 0
                                           // there); unused by Case 1 (may be 0)
    double virtualMassCoefficient = 1.0;   // C_o [-]: not given in the thesis; 1 = potential-flow
                                           // added mass of a circular cylinder (models.md §5.2)
    double gravity = standardGravity;      // g [m/s^2]
    // Q = U_o w_or delta by default (models.md §5.2). true: Q = (U_o - U_mf) w_or delta, i.e. the
    // background flow through the orifice area is subtracted. The thesis does not say which [?].
    bool subtractBackgroundFlow = false;
    double timeStep = 1.0e-4;              // RK4 step [s]
    double maxTime = 2.0;                  // give up (ClosureError) when no detachment by then [s]
    // Case 3 reading (see the warning above): U_ex = U_mf[1 + (alpha R R'' + beta R'^2)/(g R)].
    double caramHsuAlpha = 1.0;            // > 0
    double caramHsuBeta = 1.0;
    double caramHsuInitialRadiusFactor = 0.5;  // R_b(0) = factor * w_or (models.md §5.3: w_or/2)
};

struct BubbleDetachment {
    double time = 0.0;      // t_det [s]
    double diameter = 0.0;  // D_det = 2 R_b(t_det) [m]
    double radius = 0.0;    // R_b(t_det) = S(t_det) [m]
    long steps = 0;         // RK4 steps taken (0 for the analytic Case 1)
};

// One point of the time history of a bubble.
struct BubbleSample {
    double time = 0.0;          // t [s]
    double radius = 0.0;        // R_b [m]
    double radiusRate = 0.0;    // dR_b/dt [m/s] (infinite at t = 0 in Cases 1/2: reported as 0 there)
    double centreHeight = 0.0;  // S [m]
    double centreVelocity = 0.0;  // dS/dt [m/s]
};

// Q [m^3/s] from the inputs (models.md §5.2): U_o w_or delta, or (U_o - U_mf) w_or delta.
double injectionFlowRate(const BubbleInputs& in);

// Case 1 analytic (models.md §5.3 [I]): t_det = (4 C_o/g)^(2/3) (Q/(pi delta))^(1/3).
double harrisonLeungDetachmentTime(double flowRate, double bedDepth, double virtualMassCoefficient,
                                   double gravity = standardGravity);
// Case 1 analytic: D_det = 2 sqrt(Q t_det/(pi delta)).
double harrisonLeungDetachmentDiameter(double flowRate, double bedDepth,
                                       double virtualMassCoefficient,
                                       double gravity = standardGravity);
// Case 1 analytic from the inputs (steps = 0).
BubbleDetachment harrisonLeungAnalytic(const BubbleInputs& in);

// Case 2 saturation radius R_max = Q/(2 pi delta U_mf) (models.md §5.3): dR_b/dt = 0 in Eq. 4.2.
double zenzMaximumRadius(double flowRate, double bedDepth, double exchangeVelocity);

// Exact solution of Eqs. 4.1/4.2 from R_b = S = dS/dt = 0 with a constant U_ex >= 0 (Case 1:
// U_ex = 0; Case 2: U_ex = U_mf). Derived here, not in the thesis: with q = Q/(pi delta),
// R_max = q/(2 U_ex), tau = R_max/U_ex and r = R_b/R_max,
//   t = tau [-ln(1-r) - r],  R_b^2 dS/dt = (g tau R_max^2/C_o) sum_{k>=4} r^k/k,
//   S = (g tau^2/C_o) sum_{n>=4} (r^n/n)(H_n - H_3)   (H_n harmonic numbers; closed form with Li2).
// Used for the singular start of the RK4 runs and as a check in the tests.
BubbleSample bubbleExactConstantExchange(double flowRate, double bedDepth, double exchangeVelocity,
                                         double virtualMassCoefficient, double gravity, double time);

// Detachment by RK4 for the chosen model. history == nullptr: no allocation. Otherwise the history
// (t = 0, the start t_0 for Cases 1/2, every step, and the detachment point) is appended to it.
// Throws ClosureError for bad inputs, for no detachment before maxTime, or when the state leaves
// the physical range (R_b <= 0, not finite).
BubbleDetachment bubbleDetachment(BubbleModel model, const BubbleInputs& in,
                                  std::vector<BubbleSample>* history = nullptr);

// State at time t by RK4, ignoring detachment (e.g. to see the Case 2 saturation at R_max).
BubbleSample bubbleStateAt(BubbleModel model, const BubbleInputs& in, double time);

}  // namespace denseBed::closures::bubbles
