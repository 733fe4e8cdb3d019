#include "coupling/DemBridge.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "registerStyles.h"
#include "styles/fix_drag_dense.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "input.h"
#include "integrate.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

namespace denseBed::liggghts {

namespace {
// LIGGGHTS' Error::all writes to its log and calls exit(1). With the screen off, a user would see the
// coupled solver stop without a word: while LIGGGHTS runs, an exit handler repeats its error line.
std::string activeLog;
std::string activeTask;    // what LIGGGHTS was asked to do, for the exit message
std::string activeScript;  // the input script that set the DEM up
bool insideLiggghts = false;

void reportLiggghtsExit() {
    if (!insideLiggghts) return;
    std::string last;
    if (std::FILE* f = std::fopen(activeLog.c_str(), "r")) {
        char line[4096];
        while (std::fgets(line, sizeof line, f))
            if (std::string(line).rfind("ERROR", 0) == 0) last = line;
        std::fclose(f);
    }
    std::fprintf(stderr, "\nLIGGGHTS stopped the run: %s(while %s; full LIGGGHTS log: %s)\n",
                 last.empty() ? "no ERROR line in its log " : last.c_str(), activeTask.c_str(), activeLog.c_str());
}

struct InsideLiggghts {
    explicit InsideLiggghts(const std::string& task) {
        insideLiggghts = true;
        activeTask = task;
    }
    ~InsideLiggghts() { insideLiggghts = false; }
};

// "<dir>/.tmp.<name>": in the same directory (so rename() is atomic) and with the same ending (LIGGGHTS
// picks formats by the file name's ending: .gz, .bin, .mpiio).
std::string temporaryName(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    return dir + ".tmp." + name;
}
// Particles created overlapping (each other or the faces of the box) are pushed apart by the contact
// force of the overlap at the first DEM steps: at 20% of the diameter, at ~10 m/s, through the walls and
// out of the gas mesh. The largest relative overlap allowed at creation is 1% of the smaller diameter
// (a bed settled under gravity overlaps by ~1e-5 d), or the script's ${maxInitialOverlap}.
// A check of the local particles of each rank: in a parallel run a pair across a LIGGGHTS subdomain
// boundary is not checked (the rank that finds an overlap stops the run).
void checkCreatedOverlaps(LAMMPS_NS::LAMMPS* lmp, const std::string& script) {
    using LAMMPS_NS::Atom;
    Atom* atom = lmp->atom;
    const int n = atom->nlocal;
    if (n == 0 || !atom->radius) return;
    double allowed = 0.01;
    const int v = lmp->input->variable->find(const_cast<char*>("maxInitialOverlap"));
    if (v >= 0) {
        const char* text = lmp->input->variable->retrieve(const_cast<char*>("maxInitialOverlap"));
        char* end = nullptr;
        allowed = text ? std::strtod(text, &end) : -1.0;
        if (!text || end == text || !(allowed >= 0.0))
            throw std::runtime_error("DEM: variable maxInitialOverlap of the LIGGGHTS script '" + script +
                                     "' must be a number >= 0 (the overlap allowed at creation, relative to the "
                                     "smaller diameter), got '" + (text ? text : "") + "'");
    }
    double** x = atom->x;
    const double* r = atom->radius;
    double rMax = 0.0;
    for (int i = 0; i < n; ++i) rMax = std::max(rMax, r[i]);
    const double h = 2.0 * rMax;
    if (!(h > 0.0)) return;
    const double* lo = lmp->domain->boxlo;
    const double* hi = lmp->domain->boxhi;
    auto key = [&](long a, long b, long c) { return (a * 73856093L) ^ (b * 19349663L) ^ (c * 83492791L); };
    std::unordered_map<long, std::vector<int>> bins;
    std::vector<long> cell(3 * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        for (int d = 0; d < 3; ++d) cell[3 * i + d] = static_cast<long>(std::floor((x[i][d] - lo[d]) / h));
        bins[key(cell[3 * i], cell[3 * i + 1], cell[3 * i + 2])].push_back(i);
    }
    double worst = 0.0, worstDelta = 0.0;
    int wi = -1, wj = -1, wface = -1;
    long pairs = 0;
    for (int i = 0; i < n; ++i) {
        for (int d = 0; d < 3; ++d) {   // the faces of the box (where the walls of the denseBed cases are)
            if (lmp->domain->periodicity[d]) continue;  // no wall there
            for (int side = 0; side < 2; ++side) {
                const double gap = side ? hi[d] - x[i][d] : x[i][d] - lo[d];
                const double delta = r[i] - gap;
                if (delta > allowed * 2.0 * r[i]) ++pairs;
                if (delta / (2.0 * r[i]) > worst) {
                    worst = delta / (2.0 * r[i]);
                    worstDelta = delta;
                    wi = i, wj = -1, wface = 2 * d + side;
                }
            }
        }
        for (long a = -1; a <= 1; ++a)
            for (long b = -1; b <= 1; ++b)
                for (long c = -1; c <= 1; ++c) {
                    auto it = bins.find(key(cell[3 * i] + a, cell[3 * i + 1] + b, cell[3 * i + 2] + c));
                    if (it == bins.end()) continue;
                    for (const int j : it->second) {
                        if (j <= i) continue;
                        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
                        const double delta = r[i] + r[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
                        const double rel = delta / (2.0 * std::min(r[i], r[j]));
                        if (rel > allowed) ++pairs;
                        if (rel > worst) {
                            worst = rel;
                            worstDelta = delta;
                            wi = i, wj = j, wface = -1;
                        }
                    }
                }
    }
    if (!(worst > allowed)) return;
    std::ostringstream msg;
    msg.precision(6);
    if (wj >= 0)
        msg << "DEM: particles " << atom->tag[wi] << " and " << atom->tag[wj] << " are created overlapping by "
            << worstDelta << " m (" << 100.0 * worst << "% of the smaller diameter)";
    else
        msg << "DEM: particle " << atom->tag[wi] << " is created overlapping the box face " << "xyz"[wface / 2]
            << " = " << (wface % 2 ? hi[wface / 2] : lo[wface / 2]) << " by " << worstDelta << " m ("
            << 100.0 * worst << "% of its diameter)";
    msg << "; " << pairs << " contacts overlap by more than " << 100.0 * allowed
        << "%: their contact forces would blow the bed apart in the first DEM steps (particles through the "
           "walls, out of the gas mesh). Remedy: create the particles without overlap in the LIGGGHTS script '"
        << script << "' (a lattice spacing of at least the largest diameter, centres at least a radius from "
                     "the walls, or an insertion fix), or allow it with 'variable maxInitialOverlap equal <fraction "
                     "of the diameter>' there";
    throw std::runtime_error(msg.str());
}
}  // namespace

DemBridge::DemBridge(MPI_Comm comm, const std::string& script, const std::string& log, bool screen,
                     const std::string& restartFile) {
    static const bool handlerRegistered = (std::atexit(reportLiggghtsExit) == 0);
    (void)handlerRegistered;
    activeLog = log;
    activeScript = script;
    std::FILE* probe = std::fopen(script.c_str(), "r");
    if (!probe) throw std::runtime_error("DEM: cannot open the LIGGGHTS input script '" + script + "'");
    std::fclose(probe);
    // ${resume} (0 or 1) and ${restartFile}: LIGGGHTS 3.8's if compares numbers, not strings.
    std::vector<std::string> args = {"denseDemFoam", "-log", log, "-var", "restartFile", restartFile,
                                     "-var", "resume", restartFile == "none" ? "0" : "1"};
    if (!screen) args.insert(args.end(), {"-screen", "none"});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    InsideLiggghts guard("running the LIGGGHTS input script '" + script + "'" +
                         (restartFile == "none" ? std::string()
                                                : " to resume from the DEM restart file '" + restartFile +
                                                      "' (an error reading it: the file is corrupt or truncated)"));
    lmp_ = new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), comm);
    registerStyles(lmp_);
    lmp_->input->file(script.c_str());
    if (restartFile == "none") checkCreatedOverlaps(lmp_, script);
    // LIGGGHTS cannot sort an empty box (its sort bin is half the neighbour cutoff, which comes from the
    // largest radius: "Atom sorting has bin size = 0.0" at the first run). Sorting only speeds up the
    // memory access, so a bed that starts without particles runs without it.
    if (lmp_->atom->natoms == 0 && lmp_->atom->sortfreq > 0) {
        command("atom_modify sort 0 0.0");
        command("print 'denseDemFoam: no particles at the start: atom sorting off (LIGGGHTS cannot sort an empty box)'");
    }
}

DemBridge::~DemBridge() { delete lmp_; }

void DemBridge::command(const std::string& line) {
    fullSetup_ = true;   // the command may change a style, the atoms or the box: the next run sets all up again
    run(line);
}

void DemBridge::run(const std::string& line) {
    InsideLiggghts guard("running the LIGGGHTS command '" + line + "' on the DEM of the input script '" + activeScript + "'");
    lmp_->input->one(line.c_str());
}

// A file that a kill or a full disk leaves half written would be read back as a valid-looking time
// directory: LIGGGHTS writes to a temporary name, and the file gets its name only once complete.
void DemBridge::writeComplete(const std::string& path, const std::string& commandBefore, const std::string& commandAfter) {
    const std::string tmp = temporaryName(path);
    command(commandBefore + tmp + commandAfter);
    int rank = 0;
    MPI_Comm_rank(lmp_->world, &rank);
    int failed = 0;
    if (rank == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) failed = errno;
    MPI_Bcast(&failed, 1, MPI_INT, 0, lmp_->world);
    if (failed)
        throw std::runtime_error("DEM: cannot rename the written '" + tmp + "' to '" + path + "' (" + std::strerror(failed) + ")");
}

double DemBridge::timestep() const { return lmp_->update->dt; }

void DemBridge::addDrag(const DragSettings& s) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "fix denseBedDrag all drag/dense model %s gasDensity %.17g gasViscosity %.17g exchange %s",
                  s.law.c_str(), s.gasDensity, s.gasViscosity, s.conservative ? "conservative" : "semiImplicit");
    command(line);
    const int index = lmp_->modify->find_fix("denseBedDrag");
    drag_ = static_cast<LAMMPS_NS::FixDragDense*>(lmp_->modify->fix[index]);
}

DemBridge::GasArrays DemBridge::gasAtParticles(bool sauter, bool density) {
    const auto a = drag_->atomGasField(sauter, density);
    return {a.velocity, a.pressureGradient, a.voidFraction, a.sauterDiameter, a.gasDensity};
}

MPI_Comm DemBridge::comm() const { return lmp_->world; }

int DemBridge::rank() const {
    int r = 0;
    MPI_Comm_rank(lmp_->world, &r);
    return r;
}

void DemBridge::evolve(int steps) {
    // Every run starts with the forces of its first half kick evaluated anew, so that they see the new gas
    // field (the drag fix's setup()). A full LIGGGHTS set-up (lmp->init(), box, ghosts, sort, neighbour
    // lists, forces) costs about ten DEM steps of a 1,500-particle bed. It is needed only on the first run
    // and after a command between runs (a write_restart or dump included, so that a run resumed from a
    // restart file repeats the uninterrupted one bit for bit). Otherwise only the forces are evaluated
    // (Verlet::setup_minimal(0): pair forces without a contact-history update, then every fix's setup()),
    // and the run goes on from there ("pre no"). "run N pre no" alone would skip the force evaluation
    // and start with the last sub-cycle's forces (docs/benchmarks.md, Case D).
    char line[64];
    LAMMPS_NS::Update* update = lmp_->update;
    if (fullSetup_ || setupMode_ == DemSetup::full || update->first_update == 0) {
        std::snprintf(line, sizeof line, "run %d post no", steps);
        run(line);
    } else {
        // the run's step window as Run::command sets it, which the fixes' setup() reads (drag/dense: the
        // duration of its frozen drag and the step of the last half kick)
        update->whichflag = 1;
        update->nsteps = steps;
        update->firststep = update->ntimestep;
        update->laststep = update->ntimestep + steps;
        update->beginstep = update->firststep;
        update->endstep = update->laststep;
        {
            InsideLiggghts guard("evaluating the forces before a run on the DEM of the input script '" + activeScript + "'");
            // the ghosts hold the velocities of the last step's half kick: bring them to the owners'
            // full-step values first, as a full set-up's new ghosts would be (the dashpots of pairs
            // across a rank boundary read them)
            lmp_->comm->forward_comm();
            update->integrate->setup_minimal(0);
        }
        std::snprintf(line, sizeof line, "run %d pre no post no", steps);
        run(line);
    }
    fullSetup_ = false;
}

ExchangeReport DemBridge::exchangeReport() {
    ExchangeReport r;
    drag_->dragImpulse(r.impulse);
    if (drag_->exchange() == LAMMPS_NS::FixDragDense::Exchange::conservative) {
        const auto s = drag_->exchangeSummary();
        r.frozen = s.frozen;
        r.semiImplicit = s.semiImplicit;
        r.noCoefficients = s.noCoefficients;
        r.worstRatio = s.worstRatio;
        r.worstTag = s.worstTag;
        r.worstK = s.worstK;
        r.worstMass = s.worstMass;
        r.flowStep = s.runTime;
    }
    return r;
}

void DemBridge::writeRestart(const std::string& path) { writeComplete(path, "write_restart ", ""); }

void DemBridge::writeParticles(const std::string& path) {
    writeComplete(path, "write_dump all custom ",
                  " id type x y z vx vy vz radius modify sort id format "
                  "\"%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"");
}

std::size_t DemBridge::localCount() const { return static_cast<std::size_t>(lmp_->atom->nlocal); }
long DemBridge::globalCount() const { return static_cast<long>(lmp_->atom->natoms); }
const double* DemBridge::positions() const { return lmp_->atom->nlocal ? lmp_->atom->x[0] : nullptr; }
const double* DemBridge::velocities() const { return lmp_->atom->nlocal ? lmp_->atom->v[0] : nullptr; }
const double* DemBridge::radii() const { return lmp_->atom->radius; }
const int* DemBridge::tags() const { return lmp_->atom->tag; }
const double* DemBridge::dragCoefficients() const { return drag_->dragCoefficient(); }

}  // namespace denseBed::liggghts
