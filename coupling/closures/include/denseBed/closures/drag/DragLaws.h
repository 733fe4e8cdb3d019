#pragma once
// THE list of drag laws. The name table, the CLI, the tests (and later the OpenFOAM and LIGGGHTS
// wrappers) iterate AllDragLaws, so a new law is added here and nowhere else (docs/models/drag.md).
#include <string>
#include <vector>

#include "denseBed/closures/drag/Beetstra.h"
#include "denseBed/closures/drag/DragState.h"
#include "denseBed/closures/drag/Ergun.h"
#include "denseBed/closures/drag/ErgunWenYu.h"
#include "denseBed/closures/drag/Foscolo.h"
#include "denseBed/closures/drag/Garside.h"
#include "denseBed/closures/drag/KochHill.h"
#include "denseBed/closures/drag/WenYu.h"

namespace denseBed::closures::drag {

template <class... Laws>
struct DragLawList {};

using AllDragLaws = DragLawList<ErgunWenYu, Ergun, WenYu, ErgunModified, Beetstra, BeetstraPolydisperse,
                                BeetstraPolydisperseCubic, KochHill, Foscolo, Garside>;

using DragLawFunction = DragResult (*)(const DragState&);

struct DragLawEntry {
    const char* name;
    const char* citation;
    DragLawFunction evaluate;
};

// Every law, in list order. Selection happens once, outside any loop over cells or particles.
std::vector<DragLawEntry> dragLawTable();

// The law called `name`; ClosureError listing the valid names if there is none.
DragLawEntry findDragLaw(const std::string& name);

// "ErgunWenYu, Ergun, ..." for messages and --help.
std::string dragLawNames();

}  // namespace denseBed::closures::drag
