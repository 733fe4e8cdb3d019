#pragma once
// Segregation algebra of the thesis (models.md §6.1-6.4): average particle heights, the binary
// axial segregation index of Goldschmidt et al. (2003), the ternary indices s_A, s_B, the height
// index eta (Eq. 6.15) and the segregation rate (least-squares slope of s(t)).
//
// Heights h are measured from the distributor (the bed bottom) [m]; individual heights must be
// finite and >= 0, mean heights that enter a ratio must be > 0. Fractions x are overall volume
// (= mass) fractions of the prescribed composition. Indices are returned as fractions (x100 for %).
// Nothing allocates. Bad input throws ClosureError naming the function, argument, value and range.
#include <cstddef>
#include <vector>

namespace denseBed::closures::segregation {

// ---- average heights (models.md §6.1, thesis Eqs. 2.38, 2.39) ----------------------------------

// DEM number average <h> = (1/N) sum_i h_i (Eq. 2.38). n >= 1.
double averageHeight(const double* heights, std::size_t n);
double averageHeight(const std::vector<double>& heights);

// Weighted average <h> = sum_i w_i h_i / sum_i w_i: volume weights V_i for lumped classes of
// particles (§6.3), or cell solids fractions eps_s,k with cell-centre heights (Eq. 2.39, equal cell
// volumes). Weights >= 0 with a positive sum; the two arrays must have the same length.
double weightedAverageHeight(const double* heights, const double* weights, std::size_t n);
double weightedAverageHeight(const std::vector<double>& heights, const std::vector<double>& weights);

// Mean height of the lumped class a+b from the species means and their total volumes:
// (V_a <h_a> + V_b <h_b>)/(V_a + V_b) (models.md §6.3). Equal volumes: the plain mean.
double lumpedAverageHeight(double meanHeightA, double volumeA, double meanHeightB, double volumeB);

// ---- binary index, Goldschmidt et al. (2003) (models.md §6.2, thesis Eq. 2.40) -----------------

// S_max = (2 - x_small)/(1 - x_small): complete separation into two layers of equal packing,
// small on top. x_small in (0, 1).
double binaryMaxSegregationRatio(double xSmall);

// s = (S - 1)/(S_max - 1), S = <h_small>/<h_large>. 0 mixed, 1 fully separated, < 0 inverted.
double binarySegregationIndex(double meanHeightSmall, double meanHeightLarge, double xSmall);

// ---- ternary indices (models.md §6.3, thesis Eqs. 6.9-6.14) ------------------------------------

// S_max,A = (2 - x_s)/(1 - x_s) (Eq. 6.11); x_s in (0, 1).
double ternaryMaxSegregationRatioA(double xSmall);
// S_max,B = 1 + 1/x_l (Eq. 6.14); x_l in (0, 1).
double ternaryMaxSegregationRatioB(double xLarge);

// s_A = (S_A - 1)/(S_max,A - 1), S_A = <h_s>/<h_{m+l}> (Eqs. 6.9, 6.10). <h_{m+l}> is the
// volume-weighted mean of the medium and large particles together (lumpedAverageHeight).
double ternarySegregationIndexA(double meanHeightSmall, double meanHeightMediumLarge, double xSmall);
// s_B = (S_B - 1)/(S_max,B - 1), S_B = <h_{s+m}>/<h_l> (Eqs. 6.12, 6.13).
double ternarySegregationIndexB(double meanHeightSmallMedium, double meanHeightLarge, double xLarge);

// Overall fractions of a ternary mixture; each in [0, 1], summing to 1 (within 1e-6).
struct TernaryComposition {
    double small = 0.0;
    double medium = 0.0;
    double large = 0.0;
};

// ---- height index (models.md §6.3, thesis Eq. 6.15) --------------------------------------------

// Initial mean height of all particles: x_s<h_s>_0 + x_m<h_m>_0 + x_l<h_l>_0 (denominator of 6.15).
double initialMeanHeight(const TernaryComposition& x, double initialHeightSmall,
                         double initialHeightMedium, double initialHeightLarge);

// eta_{p,t} = <h_p>_t / (x_s<h_s>_0 + x_m<h_m>_0 + x_l<h_l>_0) - 1 (Eq. 6.15); 0 at t = 0 for a
// mixed bed.
double heightIndex(double meanHeightSpecies, const TernaryComposition& x, double initialHeightSmall,
                   double initialHeightMedium, double initialHeightLarge);
// Same with the denominator given (initialMeanHeight, > 0).
double heightIndex(double meanHeightSpecies, double initialMeanHeightAll);

// ---- segregation rate (models.md §6.4) ---------------------------------------------------------

// Slope [1/s] of the linear least-squares fit s = a + b t over the samples with
// windowBegin <= t_i <= windowEnd (two-pass, centred sums; no allocation). At least two samples with
// distinct times must fall in the window; the arrays must have the same length. For the "initial
// rate" pass the window before the quasi-steady maximum.
double segregationRate(const double* times, const double* indices, std::size_t n, double windowBegin,
                       double windowEnd);
double segregationRate(const std::vector<double>& times, const std::vector<double>& indices,
                       double windowBegin, double windowEnd);
// Whole series.
double segregationRate(const std::vector<double>& times, const std::vector<double>& indices);

}  // namespace denseBed::closures::segregation
