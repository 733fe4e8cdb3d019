#pragma once
#include <cmath>

#include "denseBed/closures/drag/DragState.h"

namespace denseBed::closures::drag {

// Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53:489, monodisperse: thesis Eq. 5.5, models.md §2.8.5.
// The inertial term is rewritten with Re^c, c = (1 + 4 phi)/2 > 0.343, multiplied into numerator and
// denominator so that Re = 0 gives the Stokes value without 0 * inf; one log and three exp in all.
inline double beetstraF(double phi, double Re) {
    const double eps = 1.0 - phi;
    const double eps2 = eps * eps;
    const double viscous = 10.0 * phi / eps2 + eps2 * (1.0 + 1.5 * std::sqrt(phi));
    if (Re <= 0.0) return viscous;
    const double lnRe = std::log(Re);
    const double c = 0.5 * (1.0 + 4.0 * phi);
    const double ReC = std::exp(c * lnRe);                       // Re^c
    const double ReC343 = ReC * std::exp(-0.343 * lnRe);         // Re^(c - 0.343)
    const double tenPow = std::exp(3.0 * phi * 2.302585092994046);  // 10^(3 phi)
    const double a = 1.0 / eps + 3.0 * phi * eps;
    const double inertial = 0.413 * Re / (24.0 * eps2) * (a * ReC + 8.4 * ReC343) / (ReC + tenPow);
    return viscous + inertial;
}

struct Beetstra {
    static constexpr const char* name = "Beetstra";
    static constexpr const char* citation = "Beetstra, van der Hoef & Kuipers (2007); thesis Eq. 5.5";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds();
        return makeResult(s, beetstraF(s.solidsFraction, Re), Re);
    }
};

// Polydisperse Beetstra as the thesis extraction shows it: F_i = y_i F(phi, <Re>), with <Re> from the
// local Sauter mean and the particle's own slip velocity, for every phi, no switch
// (thesis Eq. 5.10; models.md §2.8.6, "model A" with the cubic term dropped).
struct BeetstraPolydisperse {
    static constexpr const char* name = "BeetstraPolydisperse";
    static constexpr const char* citation = "Beetstra et al. (2007), factor y_i; thesis Eq. 5.10";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds(s.sauterDiameter);
        return makeResult(s, s.diameterRatio() * beetstraF(s.solidsFraction, Re), Re);
    }
};

// The other reading of §2.8.6: Beetstra's (2007, erratum) model-A factor y_i + 0.064 y_i^3, as in
// CFDEMcoupling-PFM BeetstraDragPoly (models.md §2.8.6, [L]).
struct BeetstraPolydisperseCubic {
    static constexpr const char* name = "BeetstraPolydisperseCubic";
    static constexpr const char* citation = "Beetstra et al. (2007), factor y_i + 0.064 y_i^3; models.md §2.8.6";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds(s.sauterDiameter);
        const double y = s.diameterRatio();
        return makeResult(s, (y + 0.064 * y * y * y) * beetstraF(s.solidsFraction, Re), Re);
    }
};

}  // namespace denseBed::closures::drag
