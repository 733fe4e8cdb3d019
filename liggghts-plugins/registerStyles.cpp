#include "registerStyles.h"

#include "styles/fix_drag_dense.h"
#include "styles/fix_wall_pseudo2d.h"
#include "styles/pair_gran_spring_dashpot.h"
#include "support/FixMapAccess.h"

#include "force.h"
#include "lammps.h"

namespace denseBed::liggghts {

namespace {
template <class T>
LAMMPS_NS::Pair* createPair(LAMMPS_NS::LAMMPS* lmp) {
    return new T(lmp);
}
template <class T>
LAMMPS_NS::Fix* createFix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
    return new T(lmp, narg, arg);
}
}  // namespace

// THE list of denseBed's LIGGGHTS styles (the counterpart of LAMMPS's plugin init).
void registerStyles(LAMMPS_NS::LAMMPS* lmp) {
    (*lmp->force->pair_map)[pairSpringDashpot] = &createPair<LAMMPS_NS::PairGranSpringDashpot>;
    auto& fixes = fixStyleMap(lmp);
    fixes[fixWallPseudo2d] = &createFix<LAMMPS_NS::FixWallPseudo2d>;
    fixes[fixDragDense] = &createFix<LAMMPS_NS::FixDragDense>;
}

}  // namespace denseBed::liggghts
