#pragma once
#include "denseBed/closures/drag/DragState.h"

namespace denseBed::closures::drag {

// Ergun (1952) in the F form: thesis Eq. 5.1, models.md §2.8.1.
inline double ergunF(double phi, double Re) {
    const double eps2 = (1.0 - phi) * (1.0 - phi);
    return (150.0 * phi + 1.75 * Re) / (18.0 * eps2);
}

// Ergun (1952) for every solids fraction (the packed-bed law on its own).
struct Ergun {
    static constexpr const char* name = "Ergun";
    static constexpr const char* citation = "Ergun (1952); thesis Eq. 5.1";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds();
        return makeResult(s, ergunF(s.solidsFraction, Re), Re);
    }
};

}  // namespace denseBed::closures::drag
