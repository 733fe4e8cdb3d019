#include "denseBed/closures/kineticTheory/RadialDistributions.h"

#include <cmath>
#include <sstream>

namespace denseBed::closures::kineticTheory {

void checkRadialDistributionArguments(const char* where, double solidsFraction, double maxPacking) {
    if (!(maxPacking > 0.0 && maxPacking < 1.0)) throwOutOfRange(where, "maxPacking", maxPacking, "(0, 1)");
    if (!(solidsFraction >= 0.0 && solidsFraction < maxPacking)) {
        std::ostringstream allowed;
        allowed.precision(10);
        allowed << "[0, maxPacking = " << maxPacking << ")";
        throwOutOfRange(where, "solidsFraction", solidsFraction, allowed.str().c_str());
    }
}

// ------------------------------------------------------------------------------------------------
// Ma & Ahmadi (1986); models.md §3.3.

double MaAhmadi::formula(double eps, double epsMax) {
    const double r = eps / epsMax;
    return numerator(eps) / std::pow(1.0 - r * r * r, exponent);
}

double MaAhmadi::uncappedG0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::MaAhmadi::uncappedG0", eps, epsMax);
    return requireFinite("kineticTheory::MaAhmadi::uncappedG0", "g0", formula(eps, epsMax));
}

double MaAhmadi::g0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::MaAhmadi::g0", eps, epsMax);
    return formula(cappedSolidsFraction(eps, epsMax), epsMax);
}

double MaAhmadi::dg0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::MaAhmadi::dg0", eps, epsMax);
    const double e = cappedSolidsFraction(eps, epsMax);
    const double r = e / epsMax;
    const double D = 1.0 - r * r * r;
    const double dNum = 2.5 + e * (2.0 * 4.5904 + e * 3.0 * 4.515439);
    // d/de [N D^-b] = N' D^-b + N b D^-(b+1) 3 e^2/eps_max^3
    return dNum / std::pow(D, exponent) +
           numerator(e) * exponent * std::pow(D, -exponent - 1.0) * 3.0 * r * r / epsMax;
}

// A_s = 4 int_0^eps g0 dt with 1 - t/eps_max = z^p, p = 1/(1 - b): the integrand
// 4 eps_max p N(t) (1 + tau + tau^2)^(-b), tau = 1 - z^p, is smooth on [z_eps, 1]
// (mfm-closures.md §4.3; mfm_extra.py graded_As). 12-point Gauss-Legendre.
double MaAhmadi::reducedExcessFreeEnergy(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::MaAhmadi::reducedExcessFreeEnergy", eps, epsMax);
    static constexpr double node[6] = {0.1252334085114689154724414, 0.3678314989981801937526915,
                                       0.5873179542866174472967024, 0.7699026741943046870368938,
                                       0.9041172563704748566784659, 0.9815606342467192506905491};
    static constexpr double weight[6] = {0.2491470458134027850005624, 0.2334925365383548087608499,
                                         0.2031674267230659217490645, 0.1600783285433462263346525,
                                         0.1069393259953184309602547, 0.0471753363865118271946160};
    const double e = cappedSolidsFraction(eps, epsMax);
    if (e == 0.0) return 0.0;
    const double p = 1.0 / (1.0 - exponent);
    const double ze = std::pow(1.0 - e / epsMax, 1.0 / p);
    const double half = 0.5 * (1.0 - ze), mid = 0.5 * (1.0 + ze);
    double sum = 0.0;
    for (int k = 0; k < 6; ++k) {
        for (int sign = -1; sign <= 1; sign += 2) {
            const double z = mid + sign * half * node[k];
            const double tau = 1.0 - std::pow(z, p);
            const double t = epsMax * tau;
            sum += weight[k] * numerator(t) * std::pow(1.0 + tau + tau * tau, -exponent);
        }
    }
    return 4.0 * epsMax * p * half * sum;
}

// ------------------------------------------------------------------------------------------------
// Lun & Savage (1986); models.md §3.3: g0 = y^(-2.5 eps_max), y = 1 - eps/eps_max.

double LunSavage::formula(double eps, double epsMax) { return std::pow(1.0 - eps / epsMax, -2.5 * epsMax); }

double LunSavage::uncappedG0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::LunSavage::uncappedG0", eps, epsMax);
    return requireFinite("kineticTheory::LunSavage::uncappedG0", "g0", formula(eps, epsMax));
}

double LunSavage::g0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::LunSavage::g0", eps, epsMax);
    return formula(cappedSolidsFraction(eps, epsMax), epsMax);
}

double LunSavage::dg0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::LunSavage::dg0", eps, epsMax);
    const double y = 1.0 - cappedSolidsFraction(eps, epsMax) / epsMax;
    return 2.5 * std::pow(y, -2.5 * epsMax - 1.0);
}

// A_s = 4 eps_max [1 - y^c]/c, c = 1 - 2.5 eps_max (= -4 eps_max ln y when c = 0), via expm1.
double LunSavage::reducedExcessFreeEnergy(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::LunSavage::reducedExcessFreeEnergy", eps, epsMax);
    const double lny = std::log1p(-cappedSolidsFraction(eps, epsMax) / epsMax);
    const double c = 1.0 - 2.5 * epsMax;
    const double x = c * lny;
    const double ratio = std::abs(x) < 1e-300 ? -lny : -std::expm1(x) / c;  // (1 - y^c)/c
    return 4.0 * epsMax * ratio;
}

// ------------------------------------------------------------------------------------------------
// Sinclair & Jackson (1989); models.md §3.3: g0 = 1/(1 - U), U = (eps/eps_max)^(1/3).

double SinclairJackson::formula(double eps, double epsMax) { return 1.0 / (1.0 - std::cbrt(eps / epsMax)); }

double SinclairJackson::uncappedG0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::SinclairJackson::uncappedG0", eps, epsMax);
    return requireFinite("kineticTheory::SinclairJackson::uncappedG0", "g0", formula(eps, epsMax));
}

double SinclairJackson::g0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::SinclairJackson::g0", eps, epsMax);
    return formula(cappedSolidsFraction(eps, epsMax), epsMax);
}

// dg0/deps = U / (3 eps (1 - U)^2): infinite at eps = 0.
double SinclairJackson::dg0(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::SinclairJackson::dg0", eps, epsMax);
    const double e = cappedSolidsFraction(eps, epsMax);
    const double U = std::cbrt(e / epsMax);
    return requireFinite("kineticTheory::SinclairJackson::dg0", "dg0 (infinite at solidsFraction = 0)",
                         U / (3.0 * e * (1.0 - U) * (1.0 - U)));
}

// A_s = 4 * 3 eps_max [-ln(1 - U) - U - U^2/2] (t = eps_max u^3); series sum_{k>=3} U^k/k for small U.
double SinclairJackson::reducedExcessFreeEnergy(double eps, double epsMax) {
    checkRadialDistributionArguments("kineticTheory::SinclairJackson::reducedExcessFreeEnergy", eps, epsMax);
    const double U = std::cbrt(cappedSolidsFraction(eps, epsMax) / epsMax);
    double bracket;
    if (U < 0.1) {
        bracket = 0.0;
        double Uk = U * U * U;
        for (int k = 3; k <= 24; ++k, Uk *= U) bracket += Uk / k;
    } else {
        bracket = -std::log1p(-U) - U - 0.5 * U * U;
    }
    return 12.0 * epsMax * bracket;
}

// ------------------------------------------------------------------------------------------------

namespace {
template <class... Models>
std::vector<RadialDistributionModel> tableOf(RadialDistributionList<Models...>) {
    return {radialDistributionModel<Models>()...};
}
}  // namespace

std::vector<RadialDistributionModel> radialDistributionTable() { return tableOf(AllRadialDistributions{}); }

std::string radialDistributionNames() {
    std::string names;
    for (const auto& m : radialDistributionTable()) names += (names.empty() ? "" : ", ") + std::string(m.name);
    return names;
}

RadialDistributionModel findRadialDistribution(const std::string& name) {
    for (const auto& m : radialDistributionTable())
        if (name == m.name) return m;
    throw ClosureError("kineticTheory: unknown radial distribution '" + name +
                       "' (valid: " + radialDistributionNames() + ")");
}

}  // namespace denseBed::closures::kineticTheory
