#pragma once
// denseBed's LIGGGHTS styles, added at run time to an instance of Debian's libliggghts 3.8.0.
// Call registerStyles(lmp) right after creating the instance and before any input is read
// (platform.md §3: registration is per instance).

namespace LAMMPS_NS {
class LAMMPS;
}

namespace denseBed::liggghts {

// Adds every denseBed pair, fix and compute style to `lmp`. Safe to call more than once.
void registerStyles(LAMMPS_NS::LAMMPS* lmp);

// Style names, for messages and documentation.
inline constexpr const char* pairSpringDashpot = "gran/springdashpot";
inline constexpr const char* fixWallPseudo2d = "wall/pseudo2d";
inline constexpr const char* fixDragDense = "drag/dense";

}  // namespace denseBed::liggghts
