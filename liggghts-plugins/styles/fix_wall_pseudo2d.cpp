#include "styles/fix_wall_pseudo2d.h"

#include <cmath>
#include <cstring>
#include <string>

#include "support/ArgReader.h"

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

namespace ct = denseBed::closures::contact;

namespace LAMMPS_NS {

FixWallPseudo2d::FixWallPseudo2d(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    const std::string label = std::string("Fix wall/pseudo2d (id ") + id + ")";
    denseBed::liggghts::ArgReader args(error, label, narg, arg, 3);
    bool haveKn = false, haveEn = false, haveEt = false, haveFriction = false;
    double en = 1.0, et = 1.0;
    while (args.more()) {
        const std::string key = args.keyword();
        if (key == "axis") {
            const std::string a = args.word(key, "x|y|z");
            axis_ = a[0] - 'x';
        } else if (key == "lo") {
            lo_ = args.number(key, -1e300, 1e300, "(-inf, inf)");
            hasLo_ = true;
        } else if (key == "hi") {
            hi_ = args.number(key, -1e300, 1e300, "(-inf, inf)");
            hasHi_ = true;
        } else if (key == "kn") {
            kn_ = args.number(key, 0.0, 1e300, "(0, inf)", true);
            haveKn = true;
        } else if (key == "en") {
            en = args.number(key, 0.0, 1.0, "(0, 1]", true);
            haveEn = true;
        } else if (key == "et") {
            et = args.number(key, 0.0, 1.0, "(0, 1]", true);
            haveEt = true;
        } else if (key == "nearWallList") {
            nearWallList_ = args.word(key, "yes|no") == "yes";
        } else if (key == "friction") {
            friction_ = args.number(key, 0.0, 1e300, "[0, inf)");
            haveFriction = true;
        } else {
            args.unknownKeyword(key, "axis, lo, hi, kn, en, et, friction, nearWallList");
        }
    }
    if (!hasLo_ && !hasHi_) args.fail("needs at least one wall: 'lo <position>' and/or 'hi <position>'");
    if (hasLo_ && hasHi_ && !(hi_ > lo_)) args.fail("'hi' must be above 'lo'");
    if (!haveKn) args.fail("missing keyword 'kn' (normal stiffness, N/m)");
    if (!haveEn) args.fail("missing keyword 'en' (normal restitution, (0, 1])");
    if (!haveEt) args.fail("missing keyword 'et' (tangential restitution, (0, 1])");
    if (!haveFriction) args.fail("missing keyword 'friction' (wall friction coefficient, >= 0)");

    // Table 2.1 with m_ab = 1 kg; eta ~ sqrt(m_ab) and m_ab = m_a for a wall.
    const auto p = ct::springDashpot(kn_, en, et, friction_, ct::reducedMassWithWall(1.0));
    kt_ = p.tangentialStiffness;
    dampNormalPerRootMass_ = p.normalDamping;
    dampTangentialPerRootMass_ = p.tangentialDamping;

    ntypes_ = atom->ntypes;
    vector_flag = 1;
    size_vector = 3 * ntypes_ + 3;  // friction per type, contact count, normal load of the lo and hi walls
    global_freq = 1;
    extvector = 1;
    memory->create(localFriction_, size_vector, "wall/pseudo2d:localFriction");
    memory->create(globalFriction_, size_vector, "wall/pseudo2d:globalFriction");
    for (int k = 0; k < size_vector; ++k) localFriction_[k] = globalFriction_[k] = 0.0;
}

FixWallPseudo2d::~FixWallPseudo2d() {
    memory->destroy(localFriction_);
    memory->destroy(globalFriction_);
    memory->destroy(nearWall_);
    delete[] historyId_;
}

int FixWallPseudo2d::setmask() { return FixConst::POST_FORCE; }

void FixWallPseudo2d::post_create() {
    // Per-atom tangential displacement for the lo and hi walls, migrated and restarted by LIGGGHTS.
    const std::string name = std::string("wallHistory_") + id;
    historyId_ = new char[name.size() + 1];
    std::strcpy(historyId_, name.c_str());
    history_ = static_cast<FixPropertyAtom*>(
        modify->find_fix_property(historyId_, "property/atom", "vector", 6, 0, style, false));
    if (!history_) {
        const char* fixarg[15] = {historyId_, "all", "property/atom", historyId_, "vector", "yes", "no", "no",
                                  "0", "0", "0", "0", "0", "0"};
        modify->add_fix(14, const_cast<char**>(fixarg));
        history_ = static_cast<FixPropertyAtom*>(
            modify->find_fix_property(historyId_, "property/atom", "vector", 6, 0, style));
    }
}

void FixWallPseudo2d::init() {
    if (!atom->sphere_flag) error->fix_error(__FILE__, __LINE__, this, "requires atom style sphere");
    history_ = static_cast<FixPropertyAtom*>(
        modify->find_fix_property(historyId_, "property/atom", "vector", 6, 0, style));
}

void FixWallPseudo2d::setup(int /*vflag*/) { applyWalls(false, true); }

void FixWallPseudo2d::post_force(int /*vflag*/) {
    // The near-wall list holds while the neighbour lists do: rebuilt with them, and only under the
    // settings that guarantee a build before any particle has moved skin/2 (every 1, delay 0, check yes).
    const bool listValid = nearWallList_ && neighbor->every == 1 && neighbor->delay == 0 &&
                           neighbor->dist_check == 1 && listBuild_ == neighbor->ncalls &&
                           listNlocal_ == atom->nlocal;
    applyWalls(true, !listValid);
}

void FixWallPseudo2d::applyWalls(bool updateHistory, bool fullScan) {
    const int nlocal = atom->nlocal;
    for (int k = 0; k < size_vector; ++k) localFriction_[k] = 0.0;
    if (!fullScan) {
        // Between builds: the listed particles only; an unlisted one is more than R + skin/2 from both
        // walls (its history was zeroed at the build).
        double** x = atom->x;
        const double* radius = atom->radius;
        double** hist = history_->array_atom;
        for (int k = 0; k < nNearWall_; ++k) {
            const int i = nearWall_[k];
            const double c = x[i][axis_], R = radius[i];
            for (int wall = 0; wall < 2; ++wall) {
                const bool exists = wall == 0 ? hasLo_ : hasHi_;
                const double gap = wall == 0 ? c - lo_ : hi_ - c;
                if (!exists || gap >= R) {
                    double* deltaT = &hist[i][3 * wall];
                    deltaT[0] = deltaT[1] = deltaT[2] = 0.0;
                    continue;
                }
                contact(i, wall, gap, updateHistory);
            }
        }
        return;
    }
    // Every particle (setup, a neighbour-list build, or the list off): contacts, and the list anew.
    double** x = atom->x;
    const double* radius = atom->radius;
    const int* mask = atom->mask;
    double** hist = history_->array_atom;
    if (nlocal > maxNearWall_) {
        maxNearWall_ = nlocal;
        memory->destroy(nearWall_);
        memory->create(nearWall_, maxNearWall_, "wall/pseudo2d:nearWall");
    }
    nNearWall_ = 0;
    const double margin = neighbor->skin;
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & groupbit)) continue;
        const double c = x[i][axis_], R = radius[i];
        bool near = false;
        for (int wall = 0; wall < 2; ++wall) {
            const bool exists = wall == 0 ? hasLo_ : hasHi_;
            const double gap = wall == 0 ? c - lo_ : hi_ - c;  // centre-to-wall distance
            if (exists && gap < R + margin) near = true;
            if (!exists || gap >= R) {
                double* deltaT = &hist[i][3 * wall];
                deltaT[0] = deltaT[1] = deltaT[2] = 0.0;
                continue;
            }
            contact(i, wall, gap, updateHistory);
        }
        if (near) nearWall_[nNearWall_++] = i;
    }
    listBuild_ = neighbor->ncalls;
    listNlocal_ = nlocal;
}

void FixWallPseudo2d::contact(int i, int wall, double gap, bool updateHistory) {
    double** v = atom->v;
    double** f = atom->f;
    double** omega = atom->omega;
    double** torque = atom->torque;
    const double* rmass = atom->rmass;
    const double* mass = atom->mass;
    const int* type = atom->type;
    const double dt = update->dt;
    const double R = atom->radius[i];
    double* deltaT = &history_->array_atom[i][3 * wall];
    // n_ab from the particle to the wall (out of the domain), overlap R - gap (models.md §2.5).
    double n[3] = {0.0, 0.0, 0.0};
    n[axis_] = wall == 0 ? -1.0 : 1.0;
    const double overlap = R - gap;
    const double m = rmass ? rmass[i] : mass[type[i]];
    const double rootMass = std::sqrt(ct::reducedMassWithWall(m));
    // T1-8 with v_b = 0, omega_b = 0: v_ab = v_a + R_a omega_a x n.
    const double* w = omega[i];
    const double va[3] = {v[i][0] + R * (w[1] * n[2] - w[2] * n[1]), v[i][1] + R * (w[2] * n[0] - w[0] * n[2]),
                          v[i][2] + R * (w[0] * n[1] - w[1] * n[0])};
    const double vn = va[axis_] * n[axis_];
    double vt[3] = {va[0], va[1], va[2]};
    vt[axis_] = 0.0;

    const double fn = -kn_ * overlap - dampNormalPerRootMass_ * rootMass * vn;  // T1-15
    double ft[3] = {0.0, 0.0, 0.0};
    if (friction_ > 0.0) {
        double s[3] = {deltaT[0], deltaT[1], deltaT[2]};
        s[axis_] = 0.0;  // the plane's tangent space is fixed: no rotation needed
        if (updateHistory)
            for (int d = 0; d < 3; ++d) s[d] += vt[d] * dt;
        // T1-16/T1-17 (closures::contact::tangentialForce).
        ct::tangentialForce(s, vt, kt_, dampTangentialPerRootMass_ * rootMass, friction_, fn, ft);
        if (updateHistory) deltaT[0] = s[0], deltaT[1] = s[1], deltaT[2] = s[2];
    }
    for (int d = 0; d < 3; ++d) f[i][d] += fn * n[d] + ft[d];
    // T_a = R_a n x F_t.
    torque[i][0] += R * (n[1] * ft[2] - n[2] * ft[1]);
    torque[i][1] += R * (n[2] * ft[0] - n[0] * ft[2]);
    torque[i][2] += R * (n[0] * ft[1] - n[1] * ft[0]);
    double* sum = &localFriction_[3 * (type[i] - 1)];
    sum[0] += ft[0], sum[1] += ft[1], sum[2] += ft[2];
    localFriction_[3 * ntypes_] += 1.0;
    // Normal load the wall carries (force of the particles on the wall, positive when pressed).
    localFriction_[3 * ntypes_ + 1 + wall] += -fn;
}

double FixWallPseudo2d::compute_vector(int n) {
    if (reducedAt_ != update->ntimestep) {
        MPI_Allreduce(localFriction_, globalFriction_, size_vector, MPI_DOUBLE, MPI_SUM, world);
        reducedAt_ = update->ntimestep;
    }
    return globalFriction_[n];
}

}  // namespace LAMMPS_NS
