#include "styles/pair_gran_spring_dashpot.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>

#include "support/ArgReader.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_global.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

namespace ct = denseBed::closures::contact;

namespace LAMMPS_NS {

PairGranSpringDashpot::PairGranSpringDashpot(LAMMPS* lmp) : PairGran(lmp) {
    // delta_t (3 values); "1": antisymmetric in (i, j), as LIGGGHTS' tangential history.
    historyOffset_ = add_history_value("deltaTx", "1");
    add_history_value("deltaTy", "1");
    add_history_value("deltaTz", "1");
}

PairGranSpringDashpot::~PairGranSpringDashpot() { freeMaterial(); }

void PairGranSpringDashpot::settings(int narg, char** arg) {
    denseBed::liggghts::ArgReader args(error, "Pair gran/springdashpot", narg, arg, 0);
    while (args.more()) {
        const std::string key = args.keyword();
        args.unknownKeyword(key, "none: the material comes from fix property/global kn, "
                                 "coefficientRestitution, coefficientRestitutionTangential, coefficientFriction");
    }
}

void PairGranSpringDashpot::freeMaterial() {
    memory->destroy(kn_);
    memory->destroy(kt_);
    memory->destroy(friction_);
    memory->destroy(dampNormalPerRootMass_);
    memory->destroy(dampTangentialPerRootMass_);
    if (unitMassParameters_) {
        for (int i = 0; i <= ntypes_; ++i) delete[] unitMassParameters_[i];
        delete[] unitMassParameters_;
        unitMassParameters_ = nullptr;
    }
}

namespace {
// A peratomtypepair property/global table, or a LIGGGHTS error naming what is missing.
FixPropertyGlobal* materialTable(Modify* modify, Error* error, const char* name, int ntypes) {
    auto* fix = static_cast<FixPropertyGlobal*>(
        modify->find_fix_property(name, "property/global", "peratomtypepair", ntypes, ntypes,
                                  "pair gran/springdashpot", false));
    if (!fix) {
        std::ostringstream msg;
        msg << "Pair gran/springdashpot: needs 'fix ID all property/global " << name << " peratomtypepair "
            << ntypes << " <" << ntypes * ntypes << " values>'";
        error->all(__FILE__, __LINE__, msg.str().c_str());
    }
    return fix;
}
}  // namespace

void PairGranSpringDashpot::readMaterial() {
    freeMaterial();
    ntypes_ = atom->ntypes;
    const int n = ntypes_ + 1;
    memory->create(kn_, n, n, "pair:kn");
    memory->create(kt_, n, n, "pair:kt");
    memory->create(friction_, n, n, "pair:friction");
    memory->create(dampNormalPerRootMass_, n, n, "pair:dampNormal");
    memory->create(dampTangentialPerRootMass_, n, n, "pair:dampTangential");
    unitMassParameters_ = new ct::SpringDashpotParameters*[n];
    for (int i = 0; i < n; ++i) unitMassParameters_[i] = new ct::SpringDashpotParameters[n]();

    FixPropertyGlobal* kn = materialTable(modify, error, "kn", ntypes_);
    FixPropertyGlobal* en = materialTable(modify, error, "coefficientRestitution", ntypes_);
    FixPropertyGlobal* et = materialTable(modify, error, "coefficientRestitutionTangential", ntypes_);
    FixPropertyGlobal* mu = materialTable(modify, error, "coefficientFriction", ntypes_);
    for (int i = 1; i <= ntypes_; ++i)
        for (int j = 1; j <= ntypes_; ++j) {
            const double k = kn->compute_array(i - 1, j - 1), e = en->compute_array(i - 1, j - 1),
                         t = et->compute_array(i - 1, j - 1), f = mu->compute_array(i - 1, j - 1);
            auto bad = [&](const char* what, double v, const char* range) {
                std::ostringstream msg;
                msg << "Pair gran/springdashpot: " << what << " for types " << i << " " << j << " is " << v
                    << ", expected a value in " << range;
                error->all(__FILE__, __LINE__, msg.str().c_str());
            };
            if (!(k > 0.0)) bad("kn", k, "(0, inf)");
            if (!(e > 0.0 && e <= 1.0)) bad("coefficientRestitution", e, "(0, 1]");
            if (!(t > 0.0 && t <= 1.0)) bad("coefficientRestitutionTangential", t, "(0, 1]");
            if (!(f >= 0.0)) bad("coefficientFriction", f, "[0, inf)");
            // Table 2.1 with m_ab = 1 kg: eta scales with sqrt(m_ab), so eta = eta(1 kg) sqrt(m_ab).
            const auto p = ct::springDashpot(k, e, t, f, 1.0);
            unitMassParameters_[i][j] = p;
            kn_[i][j] = k;
            kt_[i][j] = p.tangentialStiffness;
            friction_[i][j] = f;
            dampNormalPerRootMass_[i][j] = p.normalDamping;
            dampTangentialPerRootMass_[i][j] = p.tangentialDamping;
        }
}

void PairGranSpringDashpot::init_style() {
    PairGran::init_style();
    // Modify::init (next) runs FixContactHistory::init, which looks for pair style "gran" by name.
    static char granName[] = "gran";
    if (!ownStyleName_ && force->pair_style && std::strcmp(force->pair_style, granName) != 0) {
        ownStyleName_ = force->pair_style;
        force->pair_style = granName;
    }
}

void PairGranSpringDashpot::init_list(int id, NeighList* ptr) {
    // Neighbor::init, after Modify::init: give the style its own name back.
    if (ownStyleName_) {
        force->pair_style = ownStyleName_;
        ownStyleName_ = nullptr;
    }
    PairGran::init_list(id, ptr);
}

const ct::SpringDashpotParameters& PairGranSpringDashpot::pairParameters(int itype, int jtype) const {
    return unitMassParameters_[itype][jtype];
}

void PairGranSpringDashpot::init_granular() {
    readMaterial();
    // The DEM step must resolve the shortest contact (models.md §2.6: dt <= t_c/20; warn above t_c/10).
    double rmin = 1e300, rhoMin = 1e300;
    for (int i = 0; i < atom->nlocal; ++i) {
        if (atom->radius[i] <= 0.0) continue;
        rmin = std::fmin(rmin, atom->radius[i]);
        if (atom->rmass) rhoMin = std::fmin(rhoMin, atom->rmass[i] / (4.18879020478639 * std::pow(atom->radius[i], 3)));
    }
    double local[2] = {rmin, rhoMin}, global[2];
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, world);
    if (global[0] < 1e299 && global[1] < 1e299 && comm->me == 0) {
        const double m = global[1] * 4.18879020478639 * std::pow(global[0], 3);
        double kmax = 0.0;
        for (int i = 1; i <= ntypes_; ++i)
            for (int j = 1; j <= ntypes_; ++j) kmax = std::fmax(kmax, kn_[i][j]);
        // e_n = 1 gives the shortest contact for a given k_n: a lower bound on t_c.
        const double tc = ct::normalContactTime(kmax, 1.0, 0.5 * m);
        if (update->dt > tc / 10.0) {
            std::ostringstream msg;
            msg << "Pair gran/springdashpot: timestep " << update->dt << " s is above t_c/10 = " << tc / 10.0
                << " s for the smallest particle (thesis practice: t_c/17 to t_c/50)";
            error->warning(__FILE__, __LINE__, msg.str().c_str());
        }
    }
}

void PairGranSpringDashpot::compute_force(int eflag, int vflag, int /*addflag*/) {
    if (eflag || vflag)
        ev_setup(eflag, vflag);
    else
        evflag = vflag_fdotr = 0;

    double** x = atom->x;
    double** v = atom->v;
    double** f = atom->f;
    double** omega = atom->omega;
    double** torque = atom->torque;
    const double* radius = atom->radius;
    const double* rmass = atom->rmass;
    const double* mass = atom->mass;
    const int* type = atom->type;
    const int* mask = atom->mask;
    const int nlocal = atom->nlocal;
    const double dt = update->dt;
    const bool updateHistory = computeflag() && shearupdate();
    const int freezeBit = freeze_group_bit();

    const int inum = list->inum;
    const int* ilist = list->ilist;
    const int* numneigh = list->numneigh;
    int** firstneigh = list->firstneigh;
    double** firstHistory = listgranhistory ? listgranhistory->firstdouble : nullptr;
    // Contact flags: FixContactHistory::pre_exchange carries a pair's history through a neighbour-list
    // build only if its flag is set, as LIGGGHTS' own contact models do (normal_model_*.h). Without it
    // the tangential displacement restarted at every build and every full run set-up.
    int** firstContactFlag = listgranhistory ? listgranhistory->firstneigh : nullptr;
    const int stride = dnum();

    for (int ii = 0; ii < inum; ++ii) {
        const int i = ilist[ii];
        const int itype = type[i];
        const double ri = radius[i];
        double* historyOfI = firstHistory ? firstHistory[i] : nullptr;
        int* contactFlagOfI = firstContactFlag ? firstContactFlag[i] : nullptr;
        const int* jlist = firstneigh[i];
        for (int jj = 0; jj < numneigh[i]; ++jj) {
            const int j = jlist[jj] & NEIGHMASK;
            double* deltaT = historyOfI ? &historyOfI[stride * jj + historyOffset_] : nullptr;
            // n_ab points from a = i to b = j (T1-6).
            const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
            const double rsq = dx * dx + dy * dy + dz * dz;
            const double rj = radius[j];
            const double radsum = ri + rj;
            if (rsq >= radsum * radsum) {  // no contact: the tangential displacement restarts (T1-2)
                if (deltaT) deltaT[0] = deltaT[1] = deltaT[2] = 0.0;
                if (contactFlagOfI && updateHistory) contactFlagOfI[jj] = 0;
                continue;
            }
            if (contactFlagOfI && updateHistory) contactFlagOfI[jj] = 1;
            const int jtype = type[j];
            const double r = std::sqrt(rsq);
            const double rinv = 1.0 / r;
            const double nx = dx * rinv, ny = dy * rinv, nz = dz * rinv;
            const double overlap = radsum - r;  // T1-1

            double mi = rmass ? rmass[i] : mass[itype];
            double mj = rmass ? rmass[j] : mass[jtype];
            double meff = mi * mj / (mi + mj);  // T1-5
            if (mask[i] & freezeBit) meff = mj;
            if (mask[j] & freezeBit) meff = mi;
            const double rootMass = std::sqrt(meff);

            // T1-8: contact-point velocity of a relative to b.
            const double wx = ri * omega[i][0] + rj * omega[j][0];
            const double wy = ri * omega[i][1] + rj * omega[j][1];
            const double wz = ri * omega[i][2] + rj * omega[j][2];
            const double vx = v[i][0] - v[j][0] + (wy * nz - wz * ny);
            const double vy = v[i][1] - v[j][1] + (wz * nx - wx * nz);
            const double vz = v[i][2] - v[j][2] + (wx * ny - wy * nx);
            const double vn = vx * nx + vy * ny + vz * nz;  // > 0 approaching
            const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;  // T1-10

            // T1-15: F_n = -k_n delta_n n - eta_n v_n (force on a).
            const double fnScalar = -kn_[itype][jtype] * overlap - dampNormalPerRootMass_[itype][jtype] * rootMass * vn;
            double fx = fnScalar * nx, fy = fnScalar * ny, fz = fnScalar * nz;

            // Tangential: delta_t += v_t dt, kept in the tangent plane with its length (models.md §2.4 notes).
            double ftx = 0.0, fty = 0.0, ftz = 0.0;
            const double mu = friction_[itype][jtype];
            if (mu > 0.0 && deltaT) {
                double sx = deltaT[0], sy = deltaT[1], sz = deltaT[2];
                if (updateHistory) {
                    const double before = std::sqrt(sx * sx + sy * sy + sz * sz);
                    const double sn = sx * nx + sy * ny + sz * nz;
                    sx -= sn * nx, sy -= sn * ny, sz -= sn * nz;
                    const double after = std::sqrt(sx * sx + sy * sy + sz * sz);
                    if (after > 0.0) {
                        const double scale = before / after;
                        sx *= scale, sy *= scale, sz *= scale;
                    }
                    sx += vtx * dt, sy += vty * dt, sz += vtz * dt;
                }
                // T1-16/T1-17 (closures::contact::tangentialForce).
                double s3[3] = {sx, sy, sz};
                const double vt3[3] = {vtx, vty, vtz};
                double ft3[3];
                ct::tangentialForce(s3, vt3, kt_[itype][jtype], dampTangentialPerRootMass_[itype][jtype] * rootMass,
                                    mu, fnScalar, ft3);
                ftx = ft3[0], fty = ft3[1], ftz = ft3[2];
                sx = s3[0], sy = s3[1], sz = s3[2];
                if (updateHistory) deltaT[0] = sx, deltaT[1] = sy, deltaT[2] = sz;
                fx += ftx, fy += fty, fz += ftz;
            }

            // T1-11 torque: T_a = R_a n x F_t; for b, R_b (-n) x (-F_t) = R_b n x F_t.
            const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;
            f[i][0] += fx, f[i][1] += fy, f[i][2] += fz;
            torque[i][0] += ri * cx, torque[i][1] += ri * cy, torque[i][2] += ri * cz;
            if (j < nlocal) {
                f[j][0] -= fx, f[j][1] -= fy, f[j][2] -= fz;
                torque[j][0] += rj * cx, torque[j][1] += rj * cy, torque[j][2] += rj * cz;
            }
            // Virial with the LIGGGHTS sign convention (del = x_i - x_j).
            if (evflag) ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fx, fy, fz, -dx, -dy, -dz);
        }
    }
}

}  // namespace LAMMPS_NS
