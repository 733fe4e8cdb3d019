#include "denseBed/closures/kineticTheory/MaxPacking.h"

#include <cmath>

namespace denseBed::closures::kineticTheory {

namespace {
double checkedPacking(const char* where, double value) {
    if (!(value > 0.0 && value < 1.0)) throwOutOfRange(where, "maxPacking (result)", value, "(0, 1)");
    return value;
}
}  // namespace

double fixedMaxPacking(double maxPacking) {
    if (!(maxPacking > 0.0 && maxPacking < 1.0))
        throwOutOfRange("kineticTheory::fixedMaxPacking", "maxPacking", maxPacking, "(0, 1)");
    return maxPacking;
}

double largeVolumeFraction(double smallSolidsFraction, double largeSolidsFraction) {
    constexpr const char* where = "kineticTheory::largeVolumeFraction";
    requireInRange(where, "smallSolidsFraction", smallSolidsFraction, 0.0, 1.0, "[0, 1]");
    requireInRange(where, "largeSolidsFraction", largeSolidsFraction, 0.0, 1.0, "[0, 1]");
    const double total = smallSolidsFraction + largeSolidsFraction;
    return total > 0.0 ? largeSolidsFraction / total : 0.5;
}

double largeNumberFraction(double largeVolumeFraction, double sizeRatio) {
    constexpr const char* where = "kineticTheory::largeNumberFraction";
    requireInRange(where, "largeVolumeFraction", largeVolumeFraction, 0.0, 1.0, "[0, 1]");
    requirePositive(where, "sizeRatio", sizeRatio);
    const double large = largeVolumeFraction / (sizeRatio * sizeRatio * sizeRatio);
    return large / (large + 1.0 - largeVolumeFraction);
}

// Mangelsdorf & Washington via Brouwers (2007); thesis Eq. 2.47, models.md §4.6.
double mangelsdorfWashingtonMaxPacking(double largeFraction, double sizeRatio, double monosizedPacking,
                                       double beta) {
    constexpr const char* where = "kineticTheory::mangelsdorfWashingtonMaxPacking";
    requireInRange(where, "largeFraction", largeFraction, 0.0, 1.0, "[0, 1]");
    if (!(sizeRatio >= 1.0) || !std::isfinite(sizeRatio)) throwOutOfRange(where, "sizeRatio", sizeRatio, "[1, inf)");
    if (!(monosizedPacking > 0.0 && monosizedPacking < 1.0))
        throwOutOfRange(where, "monosizedPacking", monosizedPacking, "(0, 1)");
    requireNonNegative(where, "beta", beta);
    const double X = largeFraction;
    return checkedPacking(where,
                          monosizedPacking + 4.0 * beta * (1.0 - monosizedPacking) * X * (1.0 - X) * (sizeRatio - 1.0));
}

BrouwersExponentPlacement brouwersExponentPlacementByName(const std::string& name) {
    if (name == "amplitude") return BrouwersExponentPlacement::Amplitude;
    if (name == "skew") return BrouwersExponentPlacement::Skew;
    if (name == "none") return BrouwersExponentPlacement::None;
    throw ClosureError("kineticTheory::brouwersExponentPlacementByName: unknown exponent placement '" + name +
                       "' (valid: amplitude, skew, none)");
}

BrouwersSkewSign brouwersSkewSignByName(const std::string& name) {
    if (name == "negative") return BrouwersSkewSign::Negative;
    if (name == "positive") return BrouwersSkewSign::Positive;
    throw ClosureError("kineticTheory::brouwersSkewSignByName: unknown skew sign '" + name +
                       "' (valid: negative, positive)");
}

// Brouwers (2006); thesis Eq. 2.48, models.md §4.6.
double brouwers2006MaxPacking(double largeVolumeFraction, double sizeRatio, const Brouwers2006Options& o) {
    constexpr const char* where = "kineticTheory::brouwers2006MaxPacking";
    requireInRange(where, "largeVolumeFraction", largeVolumeFraction, 0.0, 1.0, "[0, 1]");
    requireInRange(where, "sizeRatio", sizeRatio, 1.0, 2.5, "[1, 2.5]");
    if (!(o.monosizedPacking > 0.0 && o.monosizedPacking < 1.0))
        throwOutOfRange(where, "monosizedPacking", o.monosizedPacking, "(0, 1)");
    requireNonNegative(where, "beta", o.beta);
    requireNonNegative(where, "exponent", o.exponent);
    requireNonNegative(where, "skew", o.skew);
    const double c = largeVolumeFraction, du = sizeRatio - 1.0;
    const double a = o.exponentPlacement == BrouwersExponentPlacement::Amplitude ? o.exponent : 1.0;
    const double b = o.exponentPlacement == BrouwersExponentPlacement::Skew ? o.exponent : 1.0;
    const double sign = o.skewSign == BrouwersSkewSign::Negative ? -1.0 : 1.0;
    const double skew = 1.0 + sign * o.skew * std::pow(du, b) * (1.0 - 2.0 * c);
    const double bracket = 1.0 - 4.0 * o.beta * c * (1.0 - c) * std::pow(du, a) * skew;
    return checkedPacking(where, 1.0 - (1.0 - o.monosizedPacking) * bracket);
}

// Constant shift of the Brouwers curve to the run label eps_max(0.5); models.md §4.6 [I].
double shiftedBrouwersMaxPacking(double largeVolumeFraction, double sizeRatio, double maxPackingAtHalf,
                                 const Brouwers2006Options& options) {
    constexpr const char* where = "kineticTheory::shiftedBrouwersMaxPacking";
    if (!(maxPackingAtHalf > 0.0 && maxPackingAtHalf < 1.0))
        throwOutOfRange(where, "maxPackingAtHalf", maxPackingAtHalf, "(0, 1)");
    const double shift = maxPackingAtHalf - brouwers2006MaxPacking(0.5, sizeRatio, options);
    return checkedPacking(where, brouwers2006MaxPacking(largeVolumeFraction, sizeRatio, options) + shift);
}

double anchoredBrouwersMaxPacking(double largeVolumeFraction, double sizeRatio, double valueAtAnchor,
                                  double anchorLargeFraction, const Brouwers2006Options& options) {
    constexpr const char* where = "kineticTheory::anchoredBrouwersMaxPacking";
    if (!(valueAtAnchor > 0.0 && valueAtAnchor < 1.0)) throwOutOfRange(where, "valueAtAnchor", valueAtAnchor, "(0, 1)");
    if (!(anchorLargeFraction >= 0.0 && anchorLargeFraction <= 1.0))
        throwOutOfRange(where, "anchorLargeFraction", anchorLargeFraction, "[0, 1]");
    const double shift = valueAtAnchor - brouwers2006MaxPacking(anchorLargeFraction, sizeRatio, options);
    return checkedPacking(where, brouwers2006MaxPacking(largeVolumeFraction, sizeRatio, options) + shift);
}

}  // namespace denseBed::closures::kineticTheory
