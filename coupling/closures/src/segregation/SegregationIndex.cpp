#include "denseBed/closures/segregation/SegregationIndex.h"

#include <cmath>
#include <sstream>
#include <string>

#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::segregation {

namespace {

void requireLength(const char* where, const char* argument, std::size_t n, std::size_t minimum) {
    if (n < minimum) {
        std::ostringstream msg;
        msg << where << ": " << argument << " has " << n << " entries; at least " << minimum
            << " needed";
        throw ClosureError(msg.str());
    }
}

void requireSameLength(const char* where, const char* a, std::size_t na, const char* b,
                       std::size_t nb) {
    if (na != nb) {
        std::ostringstream msg;
        msg << where << ": " << a << " has " << na << " entries but " << b << " has " << nb
            << " (they must match)";
        throw ClosureError(msg.str());
    }
}

void requireHeight(const char* where, const char* argument, std::size_t i, double h) {
    if (!(h >= 0.0) || !std::isfinite(h)) {
        const std::string name = std::string(argument) + "[" + std::to_string(i) + "]";
        throwOutOfRange(where, name.c_str(), h, "[0, inf) (height above the distributor, m)");
    }
}

// Fraction strictly inside (0, 1).
void requireFraction(const char* where, const char* argument, double x) {
    if (!(x > 0.0 && x < 1.0)) throwOutOfRange(where, argument, x, "(0, 1)");
}

// (S - 1)/(S_max - 1) with S = num/den (models.md §6.2).
double normalisedRatio(const char* where, double ratio, double maxRatio) {
    return requireFinite(where, "segregation index", (ratio - 1.0) / (maxRatio - 1.0));
}

}  // namespace

// DEM: <h> = (1/N) sum h_i; thesis Eq. 2.38, models.md §6.1.
double averageHeight(const double* heights, std::size_t n) {
    const char* where = "segregation::averageHeight";
    requireLength(where, "heights", n, 1);
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        requireHeight(where, "heights", i, heights[i]);
        sum += heights[i];
    }
    return requireFinite(where, "<h>", sum / static_cast<double>(n));
}

double averageHeight(const std::vector<double>& heights) {
    return averageHeight(heights.data(), heights.size());
}

// Continuum / volume-weighted: <h> = sum w_k h_k / sum w_k; thesis Eq. 2.39, models.md §6.1, §6.3.
double weightedAverageHeight(const double* heights, const double* weights, std::size_t n) {
    const char* where = "segregation::weightedAverageHeight";
    requireLength(where, "heights", n, 1);
    double sw = 0.0, swh = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        requireHeight(where, "heights", i, heights[i]);
        if (!(weights[i] >= 0.0) || !std::isfinite(weights[i])) {
            const std::string name = "weights[" + std::to_string(i) + "]";
            throwOutOfRange(where, name.c_str(), weights[i], "[0, inf)");
        }
        sw += weights[i];
        swh += weights[i] * heights[i];
    }
    if (!(sw > 0.0)) throwOutOfRange(where, "sum of weights", sw, "(0, inf)");
    return requireFinite(where, "<h>", swh / sw);
}

double weightedAverageHeight(const std::vector<double>& heights, const std::vector<double>& weights) {
    requireSameLength("segregation::weightedAverageHeight", "heights", heights.size(), "weights",
                      weights.size());
    return weightedAverageHeight(heights.data(), weights.data(), heights.size());
}

// Lumped class a+b, volume-weighted (models.md §6.3).
double lumpedAverageHeight(double meanHeightA, double volumeA, double meanHeightB, double volumeB) {
    const char* where = "segregation::lumpedAverageHeight";
    requireNonNegative(where, "meanHeightA", meanHeightA);
    requireNonNegative(where, "meanHeightB", meanHeightB);
    requireNonNegative(where, "volumeA", volumeA);
    requireNonNegative(where, "volumeB", volumeB);
    if (!(volumeA + volumeB > 0.0)) throwOutOfRange(where, "volumeA + volumeB", volumeA + volumeB, "(0, inf)");
    return (volumeA * meanHeightA + volumeB * meanHeightB) / (volumeA + volumeB);
}

// Goldschmidt et al. (2003); models.md §6.2, thesis Eq. 2.40: S_max = (2 - x)/(1 - x).
double binaryMaxSegregationRatio(double xSmall) {
    requireFraction("segregation::binaryMaxSegregationRatio", "xSmall", xSmall);
    return (2.0 - xSmall) / (1.0 - xSmall);
}

// Goldschmidt et al. (2003); models.md §6.2, thesis Eq. 2.40: s = (S - 1)/(S_max - 1).
double binarySegregationIndex(double meanHeightSmall, double meanHeightLarge, double xSmall) {
    const char* where = "segregation::binarySegregationIndex";
    requirePositive(where, "meanHeightSmall", meanHeightSmall);
    requirePositive(where, "meanHeightLarge", meanHeightLarge);
    requireFraction(where, "xSmall", xSmall);
    return normalisedRatio(where, meanHeightSmall / meanHeightLarge, (2.0 - xSmall) / (1.0 - xSmall));
}

// Thesis Eq. 6.11, models.md §6.3: S_max,A = (2 - x_s)/(1 - x_s).
double ternaryMaxSegregationRatioA(double xSmall) {
    requireFraction("segregation::ternaryMaxSegregationRatioA", "xSmall", xSmall);
    return (2.0 - xSmall) / (1.0 - xSmall);
}

// Thesis Eq. 6.14, models.md §6.3: S_max,B = 1 + 1/x_l.
double ternaryMaxSegregationRatioB(double xLarge) {
    requireFraction("segregation::ternaryMaxSegregationRatioB", "xLarge", xLarge);
    return 1.0 + 1.0 / xLarge;
}

// Thesis Eqs. 6.9, 6.10, models.md §6.3: s_A = (<h_s>/<h_{m+l}> - 1)/(S_max,A - 1).
double ternarySegregationIndexA(double meanHeightSmall, double meanHeightMediumLarge, double xSmall) {
    const char* where = "segregation::ternarySegregationIndexA";
    requirePositive(where, "meanHeightSmall", meanHeightSmall);
    requirePositive(where, "meanHeightMediumLarge", meanHeightMediumLarge);
    requireFraction(where, "xSmall", xSmall);
    return normalisedRatio(where, meanHeightSmall / meanHeightMediumLarge,
                           (2.0 - xSmall) / (1.0 - xSmall));
}

// Thesis Eqs. 6.12, 6.13, models.md §6.3: s_B = (<h_{s+m}>/<h_l> - 1)/(S_max,B - 1).
double ternarySegregationIndexB(double meanHeightSmallMedium, double meanHeightLarge, double xLarge) {
    const char* where = "segregation::ternarySegregationIndexB";
    requirePositive(where, "meanHeightSmallMedium", meanHeightSmallMedium);
    requirePositive(where, "meanHeightLarge", meanHeightLarge);
    requireFraction(where, "xLarge", xLarge);
    return normalisedRatio(where, meanHeightSmallMedium / meanHeightLarge, 1.0 + 1.0 / xLarge);
}

// Denominator of thesis Eq. 6.15 (models.md §6.3).
double initialMeanHeight(const TernaryComposition& x, double initialHeightSmall,
                         double initialHeightMedium, double initialHeightLarge) {
    const char* where = "segregation::initialMeanHeight";
    requireInRange(where, "x.small", x.small, 0.0, 1.0, "[0, 1]");
    requireInRange(where, "x.medium", x.medium, 0.0, 1.0, "[0, 1]");
    requireInRange(where, "x.large", x.large, 0.0, 1.0, "[0, 1]");
    const double sum = x.small + x.medium + x.large;
    if (std::fabs(sum - 1.0) > 1e-6)
        throwOutOfRange(where, "x.small + x.medium + x.large", sum, "[1 - 1e-6, 1 + 1e-6]");
    requirePositive(where, "initialHeightSmall", initialHeightSmall);
    requirePositive(where, "initialHeightMedium", initialHeightMedium);
    requirePositive(where, "initialHeightLarge", initialHeightLarge);
    return x.small * initialHeightSmall + x.medium * initialHeightMedium + x.large * initialHeightLarge;
}

// Thesis Eq. 6.15, models.md §6.3: eta = <h_p>_t / <h>_0 - 1.
double heightIndex(double meanHeightSpecies, double initialMeanHeightAll) {
    const char* where = "segregation::heightIndex";
    requireNonNegative(where, "meanHeightSpecies", meanHeightSpecies);
    requirePositive(where, "initialMeanHeightAll", initialMeanHeightAll);
    return meanHeightSpecies / initialMeanHeightAll - 1.0;
}

double heightIndex(double meanHeightSpecies, const TernaryComposition& x, double initialHeightSmall,
                   double initialHeightMedium, double initialHeightLarge) {
    return heightIndex(meanHeightSpecies,
                       initialMeanHeight(x, initialHeightSmall, initialHeightMedium, initialHeightLarge));
}

// models.md §6.4: slope of the linear least-squares fit of s(t), b = sum (t-tm)(s-sm) / sum (t-tm)^2.
double segregationRate(const double* times, const double* indices, std::size_t n, double windowBegin,
                       double windowEnd) {
    const char* where = "segregation::segregationRate";
    if (std::isnan(windowBegin)) throwOutOfRange(where, "windowBegin", windowBegin, "[-inf, inf]");
    if (std::isnan(windowEnd)) throwOutOfRange(where, "windowEnd", windowEnd, "[-inf, inf]");
    if (!(windowEnd >= windowBegin)) {
        std::ostringstream allowed;
        allowed.precision(10);
        allowed << "[windowBegin = " << windowBegin << ", inf)";
        throwOutOfRange(where, "windowEnd", windowEnd, allowed.str().c_str());
    }
    std::size_t m = 0;
    double st = 0.0, ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(times[i])) {
            const std::string name = "times[" + std::to_string(i) + "]";
            throwOutOfRange(where, name.c_str(), times[i], "(-inf, inf)");
        }
        if (times[i] < windowBegin || times[i] > windowEnd) continue;
        if (!std::isfinite(indices[i])) {
            const std::string name = "indices[" + std::to_string(i) + "]";
            throwOutOfRange(where, name.c_str(), indices[i], "(-inf, inf)");
        }
        ++m;
        st += times[i];
        ss += indices[i];
    }
    if (m < 2) {
        std::ostringstream msg;
        msg << where << ": " << m << " sample(s) in the window [" << windowBegin << ", " << windowEnd
            << "]; at least 2 with distinct times needed";
        throw ClosureError(msg.str());
    }
    const double tm = st / m, sm = ss / m;
    double stt = 0.0, sts = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (times[i] < windowBegin || times[i] > windowEnd) continue;
        stt += (times[i] - tm) * (times[i] - tm);
        sts += (times[i] - tm) * (indices[i] - sm);
    }
    if (!(stt > 0.0)) {
        std::ostringstream msg;
        msg << where << ": all " << m << " samples in the window [" << windowBegin << ", " << windowEnd
            << "] have the same time; at least 2 distinct times needed";
        throw ClosureError(msg.str());
    }
    return requireFinite(where, "slope", sts / stt);
}

double segregationRate(const std::vector<double>& times, const std::vector<double>& indices,
                       double windowBegin, double windowEnd) {
    requireSameLength("segregation::segregationRate", "times", times.size(), "indices", indices.size());
    return segregationRate(times.data(), indices.data(), times.size(), windowBegin, windowEnd);
}

double segregationRate(const std::vector<double>& times, const std::vector<double>& indices) {
    const double inf = HUGE_VAL;
    return segregationRate(times, indices, -inf, inf);
}

}  // namespace denseBed::closures::segregation
