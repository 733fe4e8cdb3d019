#pragma once
// Streaming reader for LIGGGHTS/LAMMPS `dump custom` text files: one snapshot at a time, any column
// order (given by the "ITEM: ATOMS ..." header), any number of snapshots per file.
//
// Recognised columns: id, type, x|xu|xs, y|yu|ys, z|zu|zs (scaled coordinates are unscaled with the
// box bounds), vx, vy, vz, radius or diameter, mass. Other columns are skipped. Required: type and
// x, y, z. Velocities, radius and mass are optional; the quantities that need them say so.
// Orthogonal boxes only ("ITEM: BOX BOUNDS" with two numbers per line; a triclinic tilt factor
// as a third number is ignored).
#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace denseBed::analysis::readers {

struct ParticleSnapshot {
    long long timestep = 0;
    std::array<std::array<double, 2>, 3> box{};  // [axis][lo, hi], m
    std::vector<long long> id;                   // empty when the dump has no id column
    std::vector<int> type;
    std::vector<double> x, y, z;                 // m
    std::vector<double> vx, vy, vz;              // m/s; empty when absent
    std::vector<double> radius;                  // m; empty when absent (diameter/2 when given)
    std::vector<double> mass;                    // kg; empty when absent

    std::size_t size() const { return type.size(); }
    bool hasVelocity() const { return !vx.empty(); }
    bool hasRadius() const { return !radius.empty(); }
    bool hasMass() const { return !mass.empty(); }
    const std::vector<double>& coordinate(int axis) const { return axis == 0 ? x : axis == 1 ? y : z; }
    const std::vector<double>& velocity(int axis) const { return axis == 0 ? vx : axis == 1 ? vy : vz; }
    void clear();
};

// What to keep: columns not asked for are skipped without being parsed (faster on big dumps).
struct DumpColumns {
    bool ids = true;
    bool velocities = true;
    bool radius = true;
    bool mass = true;
};

class LiggghtsDumpReader {
public:
    explicit LiggghtsDumpReader(const std::string& path, DumpColumns columns = {});
    ~LiggghtsDumpReader();
    LiggghtsDumpReader(const LiggghtsDumpReader&) = delete;
    LiggghtsDumpReader& operator=(const LiggghtsDumpReader&) = delete;

    // Reads the next snapshot into `snapshot` (its buffers are reused). False at a clean end of file;
    // throws AnalysisError (file, line, what was expected) on a truncated or corrupt snapshot.
    bool next(ParticleSnapshot& snapshot);
    const std::string& path() const { return path_; }
    // Snapshots read so far.
    std::size_t count() const { return count_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string path_;
    DumpColumns columns_;
    std::size_t count_ = 0;
};

// Writes one snapshot as `dump custom` text with the columns the snapshot has (id type x y z
// [vx vy vz] [radius] [mass]): for tests, benchmarks and conversions.
void writeLiggghtsDump(std::ostream& out, const ParticleSnapshot& snapshot);

// Axis index from a name: "x" -> 0, "y" -> 1, "z" -> 2; throws AnalysisError naming `what`.
int axisFromName(const std::string& name, const std::string& what);

}  // namespace denseBed::analysis::readers
