#pragma once
#include <cmath>

#include "denseBed/closures/drag/DragState.h"

namespace denseBed::closures::drag {

// Koch & Hill (2001) in the Kuipers-group form (Bokkers et al. 2004), total-force normalisation:
// F_KH = F_0(phi) + F_3(phi) Re / 2 (models.md §2.8.7).
inline double kochHillTotalF(double phi, double Re) {
    double F0;
    if (phi < 0.4) {
        const double phiLnPhi = phi > 0.0 ? phi * std::log(phi) : 0.0;
        F0 = (1.0 + 3.0 * std::sqrt(0.5 * phi) + (135.0 / 64.0) * phiLnPhi + 16.14 * phi) /
             (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi);
    } else {
        const double eps = 1.0 - phi;
        F0 = 10.0 * phi / (eps * eps * eps);
    }
    const double eps = 1.0 - phi;
    const double eps5 = eps * eps * eps * eps * eps;
    const double F3 = 0.0673 + 0.212 * phi + 0.0232 / eps5;
    return F0 + 0.5 * F3 * Re;
}

// Used with -V_p grad(P) applied separately (Eq. 2.7, model A): F = eps_g F_KH (models.md §2.8.7).
struct KochHill {
    static constexpr const char* name = "KochHill";
    static constexpr const char* citation = "Koch & Hill (2001), Kuipers-group form, F = eps_g F_KH; models.md §2.8.7";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds();
        return makeResult(s, s.gasFraction() * kochHillTotalF(s.solidsFraction, Re), Re);
    }
};

}  // namespace denseBed::closures::drag
