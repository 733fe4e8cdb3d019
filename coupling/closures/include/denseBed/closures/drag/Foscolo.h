#pragma once
#include <cmath>

#include "denseBed/closures/drag/DragState.h"

namespace denseBed::closures::drag {

// Foscolo, Gibilaro & Waldram (1983), Richardson-Zaki n = 4.8:
// F = eps_g^-4.8 (17.3 + 0.336 Re) / 18 (models.md §2.8.7).
struct Foscolo {
    static constexpr const char* name = "Foscolo";
    static constexpr const char* citation = "Foscolo, Gibilaro & Waldram (1983); models.md §2.8.7";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds();
        const double F = std::pow(s.gasFraction(), -4.8) * (17.3 + 0.336 * Re) / 18.0;
        return makeResult(s, F, Re);
    }
};

}  // namespace denseBed::closures::drag
