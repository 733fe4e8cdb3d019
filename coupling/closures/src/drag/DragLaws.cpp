#include "denseBed/closures/drag/DragLaws.h"

namespace denseBed::closures::drag {

namespace {
template <class... Laws>
std::vector<DragLawEntry> tableOf(DragLawList<Laws...>) {
    return {DragLawEntry{Laws::name, Laws::citation, &Laws::evaluate}...};
}
}  // namespace

std::vector<DragLawEntry> dragLawTable() { return tableOf(AllDragLaws{}); }

std::string dragLawNames() {
    std::string names;
    for (const auto& law : dragLawTable()) names += (names.empty() ? "" : ", ") + std::string(law.name);
    return names;
}

DragLawEntry findDragLaw(const std::string& name) {
    for (const auto& law : dragLawTable())
        if (name == law.name) return law;
    throw ClosureError("drag: unknown drag law '" + name + "' (valid: " + dragLawNames() + ")");
}

}  // namespace denseBed::closures::drag
