#pragma once
// Monodisperse radial distribution functions at contact, g0(eps; eps_max), their derivative
// dg0/deps and the reduced excess free energy A_s(eps) = 4 int_0^eps g0(t) dt = F_ex/(n theta)
// (models.md §3.3, §4.3; mfm-closures.md §4.1, §4.3). THE list of RDFs is AllRadialDistributions.
//
// Every function takes (solidsFraction, maxPacking) and throws ClosureError unless
// 0 < maxPacking < 1 and 0 <= solidsFraction < maxPacking (also for Carnahan-Starling, which ignores
// maxPacking in its formula, so that every model is used on the same range).
//
// Explicit cap (models.md §3.3 "cap g0 at 0.999 eps_max"): the three models that diverge at eps_max
// (MaAhmadi, LunSavage, SinclairJackson) are evaluated at eps_eff = min(eps, 0.999 eps_max). For
// eps >= 0.999 eps_max, g0, dg0 AND A_s all return their value at the cap (dg0 is not zeroed, so an
// implicit pressure derivative stays stiff). uncappedG0 is the bare formula (diverges; for tests and
// for callers with their own limiter). Carnahan-Starling does not diverge and is never capped.
#include <string>
#include <vector>

#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::kineticTheory {

// Fraction of eps_max at which the diverging RDFs are frozen (models.md §3.3).
inline constexpr double radialDistributionCapFraction = 0.999;

// Range check shared by every RDF: 0 < maxPacking < 1 and 0 <= solidsFraction < maxPacking.
void checkRadialDistributionArguments(const char* where, double solidsFraction, double maxPacking);

// The solids fraction a diverging RDF is evaluated at: min(eps, 0.999 eps_max).
inline double cappedSolidsFraction(double solidsFraction, double maxPacking) {
    const double cap = radialDistributionCapFraction * maxPacking;
    return solidsFraction < cap ? solidsFraction : cap;
}

// Carnahan & Starling (1969): g0 = (1 - eps/2)/(1 - eps)^3; A_s = (4 eps - 3 eps^2)/(1 - eps)^2.
// Does not diverge at eps_max (models.md §4.3: not acceptable for the MFM default).
struct CarnahanStarling {
    static constexpr const char* name = "CarnahanStarling";
    static constexpr const char* citation = "Carnahan & Starling (1969); models.md §4.3";
    static double uncappedG0(double eps, double epsMax) {
        checkRadialDistributionArguments("kineticTheory::CarnahanStarling::g0", eps, epsMax);
        const double a = 1.0 - eps;
        return (1.0 - 0.5 * eps) / (a * a * a);
    }
    static double g0(double eps, double epsMax) { return uncappedG0(eps, epsMax); }
    static double dg0(double eps, double epsMax) {
        checkRadialDistributionArguments("kineticTheory::CarnahanStarling::dg0", eps, epsMax);
        const double a = 1.0 - eps;
        return (2.5 - eps) / (a * a * a * a);
    }
    static double reducedExcessFreeEnergy(double eps, double epsMax) {
        checkRadialDistributionArguments("kineticTheory::CarnahanStarling::reducedExcessFreeEnergy", eps,
                                         epsMax);
        const double a = 1.0 - eps;
        return (4.0 * eps - 3.0 * eps * eps) / (a * a);
    }
};

// Ma & Ahmadi (1986), Kuipers-group default, diverging at eps_max (models.md §3.3, mfm-closures §4.1):
// g0 = (1 + 2.5 eps + 4.5904 eps^2 + 4.515439 eps^3) / [1 - (eps/eps_max)^3]^0.67802.
// A_s by the graded 12-point Gauss-Legendre rule of mfm-closures.md §4.3 (mfm_extra.py graded_As).
struct MaAhmadi {
    static constexpr const char* name = "MaAhmadi";
    static constexpr const char* citation = "Ma & Ahmadi (1986); models.md §3.3, mfm-closures.md §4.1";
    static constexpr double exponent = 0.67802;
    static double numerator(double t) { return 1.0 + t * (2.5 + t * (4.5904 + t * 4.515439)); }
    static double formula(double eps, double epsMax);  // unchecked, uncapped
    static double uncappedG0(double eps, double epsMax);
    static double g0(double eps, double epsMax);
    static double dg0(double eps, double epsMax);
    static double reducedExcessFreeEnergy(double eps, double epsMax);
};

// Lun & Savage (1986): g0 = (1 - eps/eps_max)^(-2.5 eps_max); closed-form A_s.
struct LunSavage {
    static constexpr const char* name = "LunSavage";
    static constexpr const char* citation = "Lun & Savage (1986); models.md §3.3";
    static double formula(double eps, double epsMax);  // unchecked, uncapped
    static double uncappedG0(double eps, double epsMax);
    static double g0(double eps, double epsMax);
    static double dg0(double eps, double epsMax);
    static double reducedExcessFreeEnergy(double eps, double epsMax);
};

// Sinclair & Jackson (1989) / Ogawa-type: g0 = 1/(1 - (eps/eps_max)^(1/3)); closed-form A_s.
// Note dg0 ~ eps^(-2/3) is infinite at eps = 0 (dg0(0) throws ClosureError, never returns inf).
struct SinclairJackson {
    static constexpr const char* name = "SinclairJackson";
    static constexpr const char* citation = "Sinclair & Jackson (1989); models.md §3.3";
    static double formula(double eps, double epsMax);  // unchecked, uncapped
    static double uncappedG0(double eps, double epsMax);
    static double g0(double eps, double epsMax);
    static double dg0(double eps, double epsMax);
    static double reducedExcessFreeEnergy(double eps, double epsMax);
};

template <class... Models>
struct RadialDistributionList {};

// THE list; the first entry is the default (mfm-closures.md §4.1).
using AllRadialDistributions = RadialDistributionList<MaAhmadi, CarnahanStarling, LunSavage, SinclairJackson>;
using DefaultRadialDistribution = MaAhmadi;

using RadialDistributionFunction = double (*)(double solidsFraction, double maxPacking);

// A selected RDF: plain function pointers, chosen once outside any loop over cells.
struct RadialDistributionModel {
    const char* name;
    const char* citation;
    RadialDistributionFunction g0;                       // g0(eps) [-], capped as described above
    RadialDistributionFunction dg0;                      // dg0/deps [-]
    RadialDistributionFunction reducedExcessFreeEnergy;  // A_s = 4 int_0^eps g0 [-]
};

template <class Model>
constexpr RadialDistributionModel radialDistributionModel() {
    return {Model::name, Model::citation, &Model::g0, &Model::dg0, &Model::reducedExcessFreeEnergy};
}

inline constexpr RadialDistributionModel defaultRadialDistributionModel() {
    return radialDistributionModel<DefaultRadialDistribution>();
}

// Every RDF, in list order.
std::vector<RadialDistributionModel> radialDistributionTable();

// The RDF called `name` (exact spelling); ClosureError listing the valid names if there is none.
RadialDistributionModel findRadialDistribution(const std::string& name);

// "MaAhmadi, CarnahanStarling, LunSavage, SinclairJackson" for messages and --help.
std::string radialDistributionNames();

}  // namespace denseBed::closures::kineticTheory
