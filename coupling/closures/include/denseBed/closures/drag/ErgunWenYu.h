#pragma once
#include "denseBed/closures/drag/Ergun.h"
#include "denseBed/closures/drag/WenYu.h"

namespace denseBed::closures::drag {

// "Basic Ergun drag" of the Kuipers group: Ergun for phi > 0.2, Wen-Yu for phi <= 0.2, hard switch,
// no blending (thesis L8865-8875; models.md §2.8.2). The default law of the thesis DEM, TFM and MFM.
inline constexpr double ergunWenYuSwitch = 0.2;

struct ErgunWenYu {
    static constexpr const char* name = "ErgunWenYu";
    static constexpr const char* citation = "Ergun (1952) / Wen & Yu (1966), switch at phi = 0.2; thesis Eqs. 5.1-5.2";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds();
        const double phi = s.solidsFraction;
        return makeResult(s, phi > ergunWenYuSwitch ? ergunF(phi, Re) : wenYuF(phi, Re), Re);
    }
};

// "Modified Ergun" of Ch5: y_i * Ergun for phi > 0.2, unmodified Wen-Yu below; Re with the
// particle's own d_i (thesis Eq. 5.9; models.md §2.8.4).
struct ErgunModified {
    static constexpr const char* name = "ErgunModified";
    static constexpr const char* citation = "y_i * Ergun (phi > 0.2) / Wen & Yu; thesis Eq. 5.9";
    static DragResult evaluate(const DragState& s) {
        checkDragState(name, s);
        const double Re = s.reynolds();
        const double phi = s.solidsFraction;
        const double F = phi > ergunWenYuSwitch ? s.diameterRatio() * ergunF(phi, Re) : wenYuF(phi, Re);
        return makeResult(s, F, Re);
    }
};

}  // namespace denseBed::closures::drag
