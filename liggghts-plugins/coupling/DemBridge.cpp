#include "coupling/DemBridge.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "registerStyles.h"
#include "styles/fix_drag_dense.h"

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"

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
}

DemBridge::~DemBridge() { delete lmp_; }

void DemBridge::command(const std::string& line) {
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
    std::snprintf(line, sizeof line, "fix denseBedDrag all drag/dense model %s gasDensity %.17g gasViscosity %.17g",
                  s.law.c_str(), s.gasDensity, s.gasViscosity);
    command(line);
    const int index = lmp_->modify->find_fix("denseBedDrag");
    drag_ = static_cast<LAMMPS_NS::FixDragDense*>(lmp_->modify->fix[index]);
    drag_->setGasFieldProvider(&gasField_);
}

void DemBridge::evolve(int steps) {
    // A full set-up every flow step: the forces of the first half kick are those of the new gas field
    // (not the last sub-cycle's), and a run resumed from a restart file does exactly what the
    // uninterrupted run did. It costs about one DEM step per sub-cycle.
    char line[64];
    std::snprintf(line, sizeof line, "run %d post no", steps);
    command(line);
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
