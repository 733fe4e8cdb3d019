#pragma once
// The DEM side of the in-process CFD-DEM coupling: one LIGGGHTS instance with denseBed's styles, the
// user's input script, and the drag fix the coupling feeds. Plain C++ (no LIGGGHTS or OpenFOAM header),
// so the OpenFOAM solver and the LIGGGHTS internals stay in separate translation units.
#include <mpi.h>

#include <cstddef>
#include <memory>
#include <string>


namespace LAMMPS_NS {
class LAMMPS;
class FixDragDense;
}  // namespace LAMMPS_NS

namespace denseBed::liggghts {

struct DragSettings {
    std::string law = "ErgunWenYu";  // a name of closures::drag::AllDragLaws
    double gasDensity = 1.2;         // [kg/m^3], used where the gas field has none per particle
    double gasViscosity = 1.8e-5;    // [Pa s]
    // The particles' drag over a sub-cycle: K (u_g - v) frozen at the K and v the coupling mapped to the gas
    // (fix drag/dense `exchange conservative`), or the semi-implicit update from the current K and v.
    bool conservative = false;
};

// The momentum exchange of the last evolve(), all ranks (fix drag/dense dragImpulse, exchangeSummary).
struct ExchangeReport {
    double impulse[3] = {0.0, 0.0, 0.0};  // drag impulse the particles received [N s]
    long frozen = 0, semiImplicit = 0;    // particles with the frozen drag / the semi-implicit one
    bool noCoefficients = false;          // semi-implicit for want of mapped K (first flow step, insertion)
    double worstRatio = 0.0;              // largest K dt_flow / m, and its particle:
    int worstTag = -1;
    double worstK = 0.0, worstMass = 0.0, flowStep = 0.0;
};

class DemBridge {
public:
    // Creates the instance on `comm`, registers the styles and runs `script` (as `denseLiggghts -in script`
    // would). log: LIGGGHTS log file, or "none". restartFile: a LIGGGHTS restart to resume from, or
    // "none"; the script sees ${resume} (1 if resuming, else 0) and ${restartFile}, and then reads the
    // restart instead of creating the particles.
    DemBridge(MPI_Comm comm, const std::string& script, const std::string& log, bool screen,
              const std::string& restartFile = "none");
    ~DemBridge();
    DemBridge(const DemBridge&) = delete;
    DemBridge& operator=(const DemBridge&) = delete;

    void command(const std::string& line);
    double timestep() const;  // the DEM step of the script [s]

    // Appends `fix denseBedDrag all drag/dense model <law> ...` (after the script: the last post_force
    // fix, as the exact drag update requires); the coupling fills its per-atom gas values (gasAtParticles).
    void addDrag(const DragSettings& settings);

    // Advances the DEM `steps` steps with the gas field frozen. DemSetup::minimal (the default): a full
    // LIGGGHTS set-up only on the first run and after a command(), else only the forces are evaluated anew
    // before the run; DemSetup::full: a full set-up before every run (the behaviour before 22 December).
    enum class DemSetup { minimal, full };
    void setDemSetup(DemSetup mode) { setupMode_ = mode; }
    void evolve(int steps);

    // The drag impulse and (conservative) the frozen/semi-implicit split of the last evolve(). Collective.
    ExchangeReport exchangeReport();

    // The DEM state for a restart (LIGGGHTS write_restart: particles, contact and wall histories), and a
    // particle snapshot (dump custom: id type x y z vx vy vz radius, sorted by id, 17 digits). Each is
    // written to "<dir>/.tmp.<name>" and renamed to `path` when complete: a run killed while writing
    // leaves no partial file under `path`. Throws std::runtime_error if the rename fails.
    void writeRestart(const std::string& path);
    void writeParticles(const std::string& path);

    // Local particles (this rank), valid until the next evolve().
    std::size_t localCount() const;
    long globalCount() const;
    const double* positions() const;   // [n][3] [m]
    const double* velocities() const;  // [n][3] [m/s]
    const double* radii() const;       // [n] [m]
    const int* tags() const;           // [n] particle ids
    const double* dragCoefficients() const;  // K_a [kg/s] of the last DEM step

    // What the drag fix reads from the next evolve() on: per-atom arrays of the local particles, in local
    // order, to be filled now (vectors [n][3], scalars [n]); the values move with their particle when the
    // DEM migrates it to another rank inside the sub-cycle. sauterDiameter is read only if `sauter`,
    // gasDensity only if `density` (a compressible gas; otherwise the drag's constant gasDensity).
    struct GasArrays {
        double* velocity;
        double* pressureGradient;
        double* voidFraction;
        double* sauterDiameter;
        double* gasDensity;
    };
    GasArrays gasAtParticles(bool sauter, bool density = false);

    MPI_Comm comm() const;
    int rank() const;

private:
    // Runs commandBefore + temporary name + commandAfter, then renames the temporary file to `path`.
    void writeComplete(const std::string& path, const std::string& commandBefore, const std::string& commandAfter);

    void run(const std::string& line);   // as command(), without asking the next run for a full set-up

    LAMMPS_NS::LAMMPS* lmp_ = nullptr;
    bool fullSetup_ = true;
    DemSetup setupMode_ = DemSetup::minimal;
    LAMMPS_NS::FixDragDense* drag_ = nullptr;
};

}  // namespace denseBed::liggghts
