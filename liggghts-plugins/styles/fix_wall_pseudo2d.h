#pragma once
// fix wall/pseudo2d: the front and back walls of a pseudo-2D bed as two planes normal to one axis,
// with the thesis contact law (Table 2.1; models.md §2.5: m_b -> inf, R_b -> inf), including the
// tangential history and Coulomb friction mu_w. No mesh: a plane test per particle.
//
//   fix ID group wall/pseudo2d axis z lo 0.0 hi 0.015 kn 9000 en 0.97 et 0.33 friction 0.1
//
// Output (global vector, 3 * ntypes + 3): the summed tangential (friction) force of the walls on
// each atom type, (Fx, Fy, Fz) for type 1, then type 2, ...; then the number of wall contacts; then the
// normal load carried by the lo wall and by the hi wall [N] (what the particles press on them).
// Per-atom tangential history (6 values) is kept in fix property/atom "wallHistory_ID" (restart on).
//
// Near-wall list (issue 9 §2, default 'nearWallList yes'): at each neighbour-list build every particle is
// tested and those within R + skin of a wall are listed; until the next build only they are tested. With
// LIGGGHTS' 'neigh_modify every 1 delay 0 check yes' (delay 0 is what the project's scripts set) no
// particle moves skin/2 between builds, so an unlisted one cannot touch a wall: results are bitwise those
// of testing every particle every step ('nearWallList no', kept for benchmarking; other neigh_modify
// settings also test every particle every step).
#include "denseBed/closures/contact/SpringDashpot.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixPropertyAtom;

class FixWallPseudo2d : public Fix {
public:
    FixWallPseudo2d(LAMMPS* lmp, int narg, char** arg);
    ~FixWallPseudo2d() override;

    int setmask() override;
    void post_create() override;
    void init() override;
    void setup(int vflag) override;
    void post_force(int vflag) override;
    double compute_vector(int n) override;

private:
    void applyWalls(bool updateHistory, bool fullScan);
    void contact(int i, int wall, double gap, bool updateHistory);

    int axis_ = 2;
    bool hasLo_ = false, hasHi_ = false;
    double lo_ = 0.0, hi_ = 0.0;
    double kn_ = 0.0, kt_ = 0.0, friction_ = 0.0;
    double dampNormalPerRootMass_ = 0.0, dampTangentialPerRootMass_ = 0.0;
    bool nearWallList_ = true;
    int* nearWall_ = nullptr;       // local indices of the particles within R + skin of a wall at the last build
    int nNearWall_ = 0, maxNearWall_ = 0;
    bigint listBuild_ = -1;         // neighbor->ncalls at the list's build
    int listNlocal_ = -1;
    FixPropertyAtom* history_ = nullptr;
    char* historyId_ = nullptr;

    int ntypes_ = 0;
    double* localFriction_ = nullptr;   // 3 * ntypes + 1, this rank, last post_force
    double* globalFriction_ = nullptr;  // reduced on demand
    bigint reducedAt_ = -1;
};

}  // namespace LAMMPS_NS
