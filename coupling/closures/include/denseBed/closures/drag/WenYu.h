#pragma once
#include <cmath>

#include "denseBed/closures/drag/DragState.h"

namespace denseBed::closures::drag {

// Wen & Yu (1966) in the F form: thesis Eq. 5.2, models.md §2.8.2.
// The thesis prints only the Schiller-Naumann branch; above Re = 1000 the standard law takes
// C_d = 0.44, i.e. F = eps^-3.65 * 0.44 Re / 24 [models.md §2.8.2, L].
inline double wenYuF(double phi, double Re) {
    const double voidage = std::pow(1.0 - phi, -3.65);
    if (Re < 1000.0) return voidage * (1.0 + 0.15 * std::pow(Re, 0.687));
    return voidage * 0.44 * Re / 24.0;
}

struct WenYu {
    static constexpr const char* name = "WenYu";
    static constexpr const char* citation = "Wen & Yu (1966); thesis Eq. 5.2";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds();
        return makeResult(s, wenYuF(s.solidsFraction, Re), Re);
    }
};

}  // namespace denseBed::closures::drag
