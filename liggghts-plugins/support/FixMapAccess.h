#pragma once
// The one place that touches a private member of LIGGGHTS: Modify::fix_map (private in 3.8.0).
#include <map>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;
class Fix;
}  // namespace LAMMPS_NS

namespace denseBed::liggghts {

using FixCreator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);

// The fix-style table of `lmp`, through the standard explicit-instantiation access rule
// (platform.md §3).
std::map<std::string, FixCreator>& fixStyleMap(LAMMPS_NS::LAMMPS* lmp);

}  // namespace denseBed::liggghts
