#include "styles/fix_drag_dense.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <exception>
#include <sstream>
#include <string>

#include "denseBed/closures/core/Constants.h"
#include "support/ArgReader.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

namespace drag = denseBed::closures::drag;
namespace cfd = denseBed::cfdDem;

namespace LAMMPS_NS {

namespace {
std::string labelOf(const char* id) { return std::string("Fix drag/dense (id ") + id + ")"; }

// Round-off of a CFD-to-particle mapping may give eps_g slightly above 1; more than this is an error.
constexpr double voidFractionTolerance = 1e-6;
}  // namespace

FixDragDense::FixDragDense(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    const std::string label = labelOf(id);
    denseBed::liggghts::ArgReader args(error, label, narg, arg, 3);
    std::string model;
    bool haveModel = false;
    while (args.more()) {
        const std::string key = args.keyword();
        if (key == "model") {
            model = args.anyWord(key);
            haveModel = true;
        } else if (key == "gasVelocity") {
            double u[3];
            for (double& c : u) c = args.number(key, -1e300, 1e300, "(-inf, inf) [m/s]");
            uniform_.setVelocity(u[0], u[1], u[2]);
        } else if (key == "voidFraction") {
            uniform_.setVoidFraction(args.number(key, 0.0, 1.0, "(0, 1]", true));
        } else if (key == "pressureGradient") {
            double g[3];
            for (double& c : g) c = args.number(key, -1e300, 1e300, "(-inf, inf) [Pa/m]");
            uniform_.setPressureGradient(g[0], g[1], g[2]);
        } else if (key == "gasDensity") {
            uniform_.setGasDensity(args.number(key, 0.0, 1e300, "(0, inf) [kg/m^3]", true));
        } else if (key == "gasViscosity") {
            uniform_.setGasViscosity(args.number(key, 0.0, 1e300, "(0, inf) [Pa s]", true));
        } else if (key == "sauterDiameter") {
            uniform_.setSauterDiameter(args.number(key, 0.0, 1e300, "[0, inf) [m] (0 = own diameter)"));
        } else if (key == "integration") {
            integration_ = args.word(key, "exponential|explicit") == "explicit" ? Integration::explicit_
                                                                               : Integration::exponential;
        } else if (key == "exchange") {
            exchange_ = args.word(key, "semiImplicit|conservative") == "conservative" ? Exchange::conservative
                                                                                     : Exchange::semiImplicit;
        } else {
            args.unknownKeyword(key,
                                "model, gasVelocity, voidFraction, pressureGradient, gasDensity, gasViscosity, "
                                "sauterDiameter, integration, exchange");
        }
    }
    if (!haveModel) args.fail("missing keyword 'model' (drag law, one of " + drag::dragLawNames() + ")");
    try {
        law_ = drag::findDragLaw(model);  // selected once, here
    } catch (const std::exception&) {
        args.fail("keyword 'model' expects one of " + drag::dragLawNames() + ", got '" + model + "'");
    }

    vector_flag = 1;
    size_vector = 3;
    global_freq = 1;
    extvector = 1;
    peratom_flag = 1;
    size_peratom_cols = 3;
    peratom_freq = 1;
    restart_peratom = 1;  // K, so that a resumed conservative run freezes the drag the uninterrupted one froze

    grow_arrays(atom->nmax);
    atom->add_callback(0);
    atom->add_callback(1);
}

FixDragDense::~FixDragDense() {
    atom->delete_callback(id, 0);
    atom->delete_callback(id, 1);
    memory->destroy(dragForce_);
    memory->destroy(dragCoefficient_);
    memory->destroy(gasVelocity_);
    memory->destroy(gasPressureGradient_);
    memory->destroy(gasVoidFraction_);
    memory->destroy(gasSauter_);
    memory->destroy(gasDensityAtom_);
    memory->destroy(frozenDrag_);
}

int FixDragDense::setmask() { return FixConst::POST_FORCE; }

void FixDragDense::setGasFieldProvider(cfd::GasFieldProvider* provider) {
    provider_ = provider ? provider : &uniform_;
}

void FixDragDense::init() {
    const std::string label = labelOf(id);
    if (!atom->radius_flag || !atom->rmass_flag)
        error->all(FLERR, (label + ": requires per-particle radius and mass (atom_style granular or sphere)").c_str());
    if (std::strstr(update->integrate_style, "respa"))
        error->all(FLERR, (label + ": run_style respa is not supported").c_str());
    if (integration_ != Integration::exponential) return;
    // The exact exponential update reads the force the other fixes put in atom->f before it: any force
    // added after it would not take part in the relaxation.
    const int me = modify->find_fix(id);
    for (int j = me + 1; j < modify->nfix; ++j) {
        if (!(modify->fmask[j] & FixConst::POST_FORCE)) continue;
        const std::string text = label + ": 'integration exponential' needs drag/dense to be the last fix with "
                                 "post_force, but fix '" + modify->fix[j]->id + "' (" + modify->fix[j]->style +
                                 ") comes after it; define that fix before this one, or use "
                                 "'integration explicit'";
        error->all(FLERR, text.c_str());
    }
}

// A run starts from full-step velocities v_n and the first half kick of velocity Verlet lasts dt/2.
void FixDragDense::setup(int /*vflag*/) {
    impulse_[0] = impulse_[1] = impulse_[2] = 0.0;
    applyDrag(0.5 * update->dt, 0.5 * update->dt, true);
}

// Between the half kicks: v is v_{n+1/2} and the next kick pair moves it to v_{n+3/2} over dt. The force of
// the last step of a run drives only its final half kick: the next run's set-up evaluates the force anew.
void FixDragDense::post_force(int /*vflag*/) {
    const bool last = update->ntimestep == update->laststep;
    applyDrag(update->dt, last ? 0.5 * update->dt : update->dt, false);
}

// Whether K (dragCoefficient_) belongs to the current particles: evaluated with this particle count, or
// restored from the restart file for every particle before the first evaluation. Collective.
bool FixDragDense::coefficientsValid() {
    if (evaluations_ > 0) return static_cast<double>(atom->natoms) == natomsEvaluated_;
    double restored = static_cast<double>(restoredAtoms_), total = 0.0;
    MPI_Allreduce(&restored, &total, 1, MPI_DOUBLE, MPI_SUM, world);
    return total == static_cast<double>(atom->natoms) && atom->natoms > 0;
}

void FixDragDense::applyDrag(double h, double kick, bool freeze) {
    if (atom->nmax > capacity_) grow_arrays(atom->nmax);
    const int nlocal = atom->nlocal;
    double** x = atom->x;
    double** v = atom->v;
    double** f = atom->f;
    const double* radius = atom->radius;
    const double* rmass = atom->rmass;
    const int* mask = atom->mask;
    const int* tag = atom->tag;
    const bool exponential = integration_ == Integration::exponential;
    const bool conservative = exchange_ == Exchange::conservative;
    // exchange conservative, at the set-up of a run: F = K (u_g - v) from the K that the coupling mapped
    // (the last evaluation's, before this one overwrites it), frozen for the run of (laststep - firststep) dt.
    const bool frozenValid = conservative && freeze && coefficientsValid();
    const double runTime = static_cast<double>(update->laststep - update->firststep) * update->dt;
    if (conservative && freeze) {
        local_ = ExchangeSummary();
        local_.noCoefficients = !frozenValid;
        local_.runTime = runTime;
    }

    cfd::ParticleView particles;
    particles.count = static_cast<std::size_t>(nlocal);
    particles.position = x;
    particles.radius = radius;
    particles.tag = tag;
    particles.type = atom->type;
    particles.step = static_cast<long>(update->ntimestep);
    particles.time = update->get_cur_time();

    localTotal_[0] = localTotal_[1] = localTotal_[2] = 0.0;
    ++evaluations_;
    int i = nlocal;   // an error before the particle loop names no particle
    try {
        const cfd::GasFieldView gas = provider_->fields(particles);
        if (nlocal > 0 && !(gas.velocity.known() && gas.voidFraction.known() && gas.pressureGradient.known() &&
                            gas.gasDensity.known() && gas.gasViscosity.known()))
            throw denseBed::ClosureError("gas field provider '" + provider_->describe() +
                                         "' leaves a required field (velocity, voidFraction, pressureGradient, "
                                         "gasDensity, gasViscosity) unset");
        for (i = 0; i < nlocal; ++i) {
            double* drag = dragForce_[i];
            if (!(mask[i] & groupbit)) {
                drag[0] = drag[1] = drag[2] = 0.0;
                dragCoefficient_[i] = 0.0;
                frozenDrag_[i][3] = 0.0;
                continue;
            }
            const double* u = gas.velocity[i];
            const double* gradP = gas.pressureGradient[i];
            double eps = gas.voidFraction[i];
            if (eps > 1.0 && eps <= 1.0 + voidFractionTolerance) eps = 1.0;
            cfd::checkGasValues("gas field", eps, gas.gasDensity[i], gas.gasViscosity[i]);

            const double d = 2.0 * radius[i];
            const double phi = 1.0 - eps;
            double epsI = gas.speciesSolidsFraction.known() ? gas.speciesSolidsFraction[i] : phi;
            epsI = epsI < 0.0 ? 0.0 : (epsI > phi ? phi : epsI);
            const double dS = gas.sauterDiameter.known() && gas.sauterDiameter[i] > 0.0 ? gas.sauterDiameter[i] : d;
            const double w[3] = {u[0] - v[i][0], u[1] - v[i][1], u[2] - v[i][2]};  // u_g - v
            if (conservative && freeze) {
                // Explicit over the run: the slip u_g - v of a particle under drag alone becomes
                // (1 - K dt_run/m) times itself, without reversing only for K dt_run/m < 1.
                const double Kmapped = dragCoefficient_[i];
                const double ratio = Kmapped * runTime / rmass[i];
                const bool frozen = frozenValid && std::isfinite(ratio) && ratio < 1.0;
                for (int c = 0; c < 3; ++c) frozenDrag_[i][c] = frozen ? Kmapped * w[c] : 0.0;
                frozenDrag_[i][3] = frozen ? 1.0 : 0.0;
                ++(frozen ? local_.frozen : local_.semiImplicit);
                if (frozenValid && !(ratio <= local_.worstRatio)) {
                    local_.worstRatio = ratio;
                    local_.worstK = Kmapped;
                    local_.worstMass = rmass[i];
                    local_.worstTag = tag[i];
                }
            }
            const double slip = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
            const auto state =
                drag::DragState::polydisperse(phi, epsI, slip, d, dS, gas.gasDensity[i], gas.gasViscosity[i]);
            const double K = drag::particleDragCoefficient(state, law_.evaluate(state).F);
            const double volume = denseBed::closures::sphereVolume(d);
            const double pressure[3] = {-volume * gradP[0], -volume * gradP[1], -volume * gradP[2]};

            if (conservative && frozenDrag_[i][3] > 0.0) {
                for (int c = 0; c < 3; ++c) drag[c] = frozenDrag_[i][c];
            } else if (exponential) {
                // Total force m (v_inf - v)(1 - e^{-K h/m})/h with v_inf = u_g + F_o/K, F_o = f + pressure:
                // drag = r K (u_g - v) - (1 - r) F_o with r = (1 - e^{-x})/x, x = K h/m.
                const double xK = K * h / rmass[i];
                const double r = xK > 0.0 ? -std::expm1(-xK) / xK : 1.0;
                for (int c = 0; c < 3; ++c) drag[c] = r * K * w[c] - (1.0 - r) * (f[i][c] + pressure[c]);
            } else {
                for (int c = 0; c < 3; ++c) drag[c] = K * w[c];
            }
            if (!(std::isfinite(drag[0]) && std::isfinite(drag[1]) && std::isfinite(drag[2])))
                throw denseBed::ClosureError("drag force is not finite (velocity or force of the particle not finite)");
            for (int c = 0; c < 3; ++c) {
                f[i][c] += drag[c] + pressure[c];
                localTotal_[c] += drag[c];
                impulse_[c] += drag[c] * kick;
            }
            dragCoefficient_[i] = K;
        }
        natomsEvaluated_ = static_cast<double>(atom->natoms);
    } catch (const std::exception& e) {
        std::ostringstream msg;
        msg << labelOf(id) << ": model " << law_.name << ", gas field '" << provider_->describe() << "'";
        if (i < nlocal) msg << ", particle " << tag[i];
        msg << ": " << e.what();
        // error->one prints only to the screen, which the coupled DEM has off, and then aborts: the message
        // goes to the terminal and the LIGGGHTS log first.
        std::fprintf(stderr, "ERROR on proc %d: %s\n", comm->me, msg.str().c_str());
        std::fflush(stderr);
        if (logfile) {
            std::fprintf(logfile, "ERROR on proc %d: %s\n", comm->me, msg.str().c_str());
            std::fflush(logfile);
        }
        error->one(FLERR, msg.str().c_str());
    }
}

double FixDragDense::compute_vector(int n) {
    if (reducedAt_ != evaluations_) {
        MPI_Allreduce(localTotal_, globalTotal_, 3, MPI_DOUBLE, MPI_SUM, world);
        reducedAt_ = evaluations_;
    }
    return globalTotal_[n];
}

void* FixDragDense::extract(const char* name, int& dim) {
    if (std::strcmp(name, "dragForce") == 0) {
        dim = 2;  // per-atom [nlocal][3]
        return dragForce_;
    }
    if (std::strcmp(name, "dragCoefficient") == 0) {
        dim = 1;  // per-atom [nlocal]
        return dragCoefficient_;
    }
    return nullptr;
}

void FixDragDense::grow_arrays(int nmax) {
    if (nmax <= capacity_) return;
    memory->grow(dragForce_, nmax, 3, "drag/dense:dragForce");
    memory->grow(dragCoefficient_, nmax, "drag/dense:dragCoefficient");
    memory->grow(gasVelocity_, nmax, 3, "drag/dense:gasVelocity");
    memory->grow(gasPressureGradient_, nmax, 3, "drag/dense:gasPressureGradient");
    memory->grow(gasVoidFraction_, nmax, "drag/dense:gasVoidFraction");
    memory->grow(gasSauter_, nmax, "drag/dense:gasSauter");
    memory->grow(gasDensityAtom_, nmax, "drag/dense:gasDensity");
    memory->grow(frozenDrag_, nmax, 4, "drag/dense:frozenDrag");
    const double unset = std::numeric_limits<double>::quiet_NaN();
    for (int i = capacity_; i < nmax; ++i) {
        dragForce_[i][0] = dragForce_[i][1] = dragForce_[i][2] = 0.0;
        dragCoefficient_[i] = 0.0;
        for (int c = 0; c < 3; ++c) gasVelocity_[i][c] = gasPressureGradient_[i][c] = 0.0;
        gasVoidFraction_[i] = unset;
        gasSauter_[i] = 0.0;
        gasDensityAtom_[i] = unset;
        for (int c = 0; c < 4; ++c) frozenDrag_[i][c] = 0.0;
    }
    capacity_ = nmax;
    array_atom = dragForce_;
}

void FixDragDense::copy_arrays(int i, int j, int /*delflag*/) {
    for (int c = 0; c < 3; ++c) {
        dragForce_[j][c] = dragForce_[i][c];
        gasVelocity_[j][c] = gasVelocity_[i][c];
        gasPressureGradient_[j][c] = gasPressureGradient_[i][c];
    }
    for (int c = 0; c < 4; ++c) frozenDrag_[j][c] = frozenDrag_[i][c];
    dragCoefficient_[j] = dragCoefficient_[i];
    gasVoidFraction_[j] = gasVoidFraction_[i];
    gasSauter_[j] = gasSauter_[i];
    gasDensityAtom_[j] = gasDensityAtom_[i];
}

namespace {
constexpr int exchangeWidth = 17;  // drag force 3, K 1, u_g 3, grad p 3, eps_g 1, <d> 1, rho_g 1, frozen drag 4
}

int FixDragDense::pack_exchange(int i, double* buf) {
    int m = 0;
    for (int c = 0; c < 3; ++c) buf[m++] = dragForce_[i][c];
    buf[m++] = dragCoefficient_[i];
    for (int c = 0; c < 3; ++c) buf[m++] = gasVelocity_[i][c];
    for (int c = 0; c < 3; ++c) buf[m++] = gasPressureGradient_[i][c];
    buf[m++] = gasVoidFraction_[i];
    buf[m++] = gasSauter_[i];
    buf[m++] = gasDensityAtom_[i];
    for (int c = 0; c < 4; ++c) buf[m++] = frozenDrag_[i][c];
    return m;
}

int FixDragDense::unpack_exchange(int nlocal, double* buf) {
    if (nlocal >= capacity_) grow_arrays(atom->nmax > nlocal ? atom->nmax : nlocal + 1);
    int m = 0;
    for (int c = 0; c < 3; ++c) dragForce_[nlocal][c] = buf[m++];
    dragCoefficient_[nlocal] = buf[m++];
    for (int c = 0; c < 3; ++c) gasVelocity_[nlocal][c] = buf[m++];
    for (int c = 0; c < 3; ++c) gasPressureGradient_[nlocal][c] = buf[m++];
    gasVoidFraction_[nlocal] = buf[m++];
    gasSauter_[nlocal] = buf[m++];
    gasDensityAtom_[nlocal] = buf[m++];
    for (int c = 0; c < 4; ++c) frozenDrag_[nlocal][c] = buf[m++];
    return m;
}

// Per-atom restart data (LAMMPS convention: the count of values, itself included, then the values): K.
int FixDragDense::pack_restart(int i, double* buf) {
    buf[0] = 2.0;
    buf[1] = dragCoefficient_[i];
    return 2;
}

void FixDragDense::unpack_restart(int nlocal, int nth) {
    if (nlocal >= capacity_) grow_arrays(atom->nmax > nlocal ? atom->nmax : nlocal + 1);
    double** extra = atom->extra;
    int m = 0;
    for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
    dragCoefficient_[nlocal] = extra[nlocal][m + 1];
    ++restoredAtoms_;
}

int FixDragDense::size_restart(int /*i*/) { return 2; }
int FixDragDense::maxsize_restart() { return 2; }

void FixDragDense::dragImpulse(double out[3]) { MPI_Allreduce(impulse_, out, 3, MPI_DOUBLE, MPI_SUM, world); }

FixDragDense::ExchangeSummary FixDragDense::exchangeSummary() {
    ExchangeSummary s = local_;
    const long counts[2] = {local_.frozen, local_.semiImplicit};
    long total[2] = {0, 0};
    MPI_Allreduce(counts, total, 2, MPI_LONG, MPI_SUM, world);
    s.frozen = total[0];
    s.semiImplicit = total[1];
    int me = 0;
    MPI_Comm_rank(world, &me);
    struct { double value; int rank; } mine = {local_.worstRatio, me}, worst = {0.0, 0};
    MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
    double values[3] = {local_.worstK, local_.worstMass, static_cast<double>(local_.worstTag)};
    MPI_Bcast(values, 3, MPI_DOUBLE, worst.rank, world);
    s.worstRatio = worst.value;
    s.worstK = values[0];
    s.worstMass = values[1];
    s.worstTag = static_cast<int>(values[2]);
    return s;
}

double FixDragDense::memory_usage() { return static_cast<double>(exchangeWidth) * sizeof(double) * capacity_; }

FixDragDense::AtomGas FixDragDense::atomGasField(bool sauter, bool density) {
    if (atom->nmax > capacity_) grow_arrays(atom->nmax);
    provider_ = &atomGas_;
    atomSauter_ = sauter;
    atomDensity_ = density;
    filledAtoms_ = static_cast<double>(atom->natoms);
    const int n = atom->nlocal;
    return {n ? gasVelocity_[0] : nullptr, n ? gasPressureGradient_[0] : nullptr, gasVoidFraction_, gasSauter_,
            gasDensityAtom_};
}

cfd::GasFieldView FixDragDense::AtomGasProvider::fields(const cfd::ParticleView& particles) {
    FixDragDense& f = fix_;
    if (static_cast<double>(f.atom->natoms) != f.filledAtoms_) {
        std::ostringstream msg;
        msg << "the gas values were filled for " << static_cast<long>(f.filledAtoms_) << " particles, the DEM now has "
            << static_cast<long>(f.atom->natoms) << ": ";
        if (static_cast<double>(f.atom->natoms) < f.filledAtoms_)
            msg << "particles left the DEM box inside a flow step (they went through a wall, which can happen when "
                << "particles are created overlapping or the DEM step is too long for the impacts), or a fix deleted "
                << "them. Remedy: create the particles inside the mesh without overlap, a smaller DEM time step, or "
                << "delete particles only between flow steps";
        else
            msg << "particles created inside a flow step. Remedy: insert them between flow steps, or none while coupled";
        throw denseBed::ClosureError(msg.str());
    }
    for (std::size_t i = 0; i < particles.count; ++i)
        if (std::isnan(f.gasVoidFraction_[i]))
            throw denseBed::ClosureError("particle " + std::to_string(particles.tag ? particles.tag[i] : static_cast<int>(i)) +
                                         " has no gas values (created after the coupling filled them)");
    cfd::GasFieldView v;
    const int n = static_cast<int>(particles.count);
    const cfd::UniformGasField& u = f.uniform_;
    v.velocity = {n ? f.gasVelocity_[0] : nullptr, 3};
    v.pressureGradient = {n ? f.gasPressureGradient_[0] : nullptr, 3};
    v.voidFraction = {f.gasVoidFraction_, 1};
    if (f.atomSauter_) v.sauterDiameter = {f.gasSauter_, 1};
    gasDensity_ = u.gasDensity();
    gasViscosity_ = u.gasViscosity();
    if (f.atomDensity_) v.gasDensity = {f.gasDensityAtom_, 1};
    else v.gasDensity = {&gasDensity_, 0};
    v.gasViscosity = {&gasViscosity_, 0};
    return v;
}

}  // namespace LAMMPS_NS
