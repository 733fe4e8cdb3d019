#include "support/FixMapAccess.h"

#include "lammps.h"
#include "modify.h"

namespace denseBed::liggghts {

namespace {
using FixMapPointer = std::map<std::string, FixCreator>*;

// An explicit instantiation may name a private member ([temp.explicit]/12); the friend function
// defined by the instantiation hands the member pointer out.
struct ModifyFixMapTag {
    using type = FixMapPointer LAMMPS_NS::Modify::*;
    friend type get(ModifyFixMapTag);
};
template <typename Tag, typename Tag::type Member>
struct MemberAccess {
    friend typename Tag::type get(Tag) { return Member; }
};
template struct MemberAccess<ModifyFixMapTag, &LAMMPS_NS::Modify::fix_map>;
}  // namespace

std::map<std::string, FixCreator>& fixStyleMap(LAMMPS_NS::LAMMPS* lmp) {
    return *(lmp->modify->*get(ModifyFixMapTag()));
}

}  // namespace denseBed::liggghts
