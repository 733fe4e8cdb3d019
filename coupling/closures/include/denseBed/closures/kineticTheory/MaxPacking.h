#pragma once
// Maximum packing fraction eps_max, fixed or composition-dependent for a binary mixture
// (thesis Ch2 §2.8-2.9; models.md §4.6). eps_max is where the diverging g0 of RadialDistributions.h
// diverges; the MFM takes it per cell (multiFluid::MfmInput::maxPacking).
//
// Uncertain in the reference (models.md §4.6, §9 item 5), selectable by name:
//   * where the exponent 1.7 of Brouwers (2006) Eq. 2.48 sits: "amplitude" (default, on the
//     4 beta c(1-c)(u-1) term; gives 0.676 at c_L = 0.5, u = 5/3), "skew" (on the 0.08 skew term),
//     or "none" (both factors linear; 0.688);
//   * the sign of the skew term: "negative" (default; peak at c_L > 0.5, "skewed towards the large
//     particle") or "positive".
#include <string>

#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::kineticTheory {

inline constexpr double maAhmadiMaxPacking = 0.64356;  // Ma & Ahmadi (1986) constant, models.md §3.3
inline constexpr double thesisMaxPacking = 0.60;       // thesis default (VSA 2009b), models.md §4.6

// Fixed eps_max: the value itself, checked to lie in (0, 1) (models.md §4.6).
double fixedMaxPacking(double maxPacking);

// Volume fraction of the large species among the solids, c_L = eps_L/(eps_S + eps_L) [-];
// 0.5 (the neutral label composition of the shifted curve) for an empty cell.
double largeVolumeFraction(double smallSolidsFraction, double largeSolidsFraction);

// Number (mole) fraction of large spheres from their volume fraction and the size ratio u = d_L/d_S:
// X_L = (c_L/u^3) / (c_L/u^3 + 1 - c_L).
double largeNumberFraction(double largeVolumeFraction, double sizeRatio);

// Mangelsdorf & Washington via Brouwers (2007), thesis Eq. 2.47 (models.md §4.6):
//   eps_rcp = phi_m + 4 beta (1 - phi_m) X_L (1 - X_L)(u - 1),  beta = 0.20, phi_m = 0.64.
// largeFraction is X_L (number fraction; the thesis notes it is about the volume fraction near u = 1),
// sizeRatio u = d_L/d_S >= 1. ClosureError if the result is not in (0, 1).
double mangelsdorfWashingtonMaxPacking(double largeFraction, double sizeRatio, double monosizedPacking = 0.64,
                                       double beta = 0.20);

enum class BrouwersExponentPlacement { Amplitude, Skew, None };
enum class BrouwersSkewSign { Negative, Positive };

// "amplitude" | "skew" | "none"; ClosureError listing them otherwise.
BrouwersExponentPlacement brouwersExponentPlacementByName(const std::string& name);
// "negative" | "positive"; ClosureError listing them otherwise.
BrouwersSkewSign brouwersSkewSignByName(const std::string& name);

struct Brouwers2006Options {
    BrouwersExponentPlacement exponentPlacement = BrouwersExponentPlacement::Amplitude;
    BrouwersSkewSign skewSign = BrouwersSkewSign::Negative;
    double monosizedPacking = 0.64;  // phi_m
    double beta = 0.20;              // beta of Eq. 2.47 (not legible for 2.48; models.md §9 item 5)
    double exponent = 1.7;
    double skew = 0.08;
};

// Brouwers (2006), thesis Eq. 2.48 (models.md §4.6), valid for 1 <= u <= 2.5:
//   eps_rcp = 1 - (1 - phi_m)[1 - 4 beta c_L (1 - c_L)(u - 1)^a (1 -/+ 0.08 (u - 1)^b (1 - 2 c_L))],
//   (a, b) = (1.7, 1) "amplitude", (1, 1.7) "skew", (1, 1) "none".
double brouwers2006MaxPacking(double largeVolumeFraction, double sizeRatio, const Brouwers2006Options& options = {});

// The thesis recipe (models.md §4.6, implementation [I]): the Brouwers curve shifted by a constant so
// that it passes through the run label eps_max(0.5):
//   eps_max,cell = phi_B(c_L) + [maxPackingAtHalf - phi_B(0.5)].  ClosureError if not in (0, 1).
double shiftedBrouwersMaxPacking(double largeVolumeFraction, double sizeRatio, double maxPackingAtHalf,
                                 const Brouwers2006Options& options = {});

// The same shift through another anchor composition: eps_max,cell = phi_B(c_L) + [value - phi_B(c_anchor)].
// c_anchor = 0.5 is shiftedBrouwersMaxPacking; c_anchor = 0 (or 1) makes the monodisperse value the given
// one (phi_B(0) = phi_B(1) = phi_m), so a region of one species has the fixed eps_max of a TFM run.
double anchoredBrouwersMaxPacking(double largeVolumeFraction, double sizeRatio, double valueAtAnchor,
                                  double anchorLargeFraction, const Brouwers2006Options& options = {});

}  // namespace denseBed::closures::kineticTheory
