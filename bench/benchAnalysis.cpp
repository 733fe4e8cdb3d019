// Analysis toolkit benchmark (issue 7): average heights per species + the binary segregation index
// for 1000 snapshots of 100,000 particles, target < 60 s on one core.
//   BM_HeightsAndIndexInMemory: the computation alone on one snapshot held in memory.
//   BM_StreamDumpHeightsAndIndex: reading a generated LIGGGHTS dump (id type x y z vx vy vz radius,
//   10 snapshots, ~90 MB in $TMPDIR) snapshot by snapshot, plus the computation.
// Per-snapshot times are reported; x1000 gives the figure for the target.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "denseBed/analysis/quantities/Heights.h"
#include "denseBed/analysis/readers/LiggghtsDump.h"

namespace {

namespace rd = denseBed::analysis::readers;
namespace q = denseBed::analysis::quantities;

constexpr std::size_t kParticles = 100000;
constexpr int kSnapshotsInFile = 10;

rd::ParticleSnapshot makeSnapshot(long long timestep, unsigned seed) {
    rd::ParticleSnapshot s;
    s.timestep = timestep;
    s.box = {{{0.0, 0.3}, {0.0, 0.015}, {0.0, 0.8}}};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0.0, 0.3), uy(0.0, 0.015), uz(0.0, 0.3), uv(-0.5, 0.5);
    for (std::size_t i = 0; i < kParticles; ++i) {
        const bool small = i % 2 == 0;
        s.id.push_back(static_cast<long long>(i + 1));
        s.type.push_back(small ? 1 : 2);
        s.x.push_back(ux(rng));
        s.y.push_back(uy(rng));
        s.z.push_back(uz(rng));
        s.vx.push_back(uv(rng));
        s.vy.push_back(uv(rng));
        s.vz.push_back(uv(rng));
        s.radius.push_back(small ? 0.75e-3 : 1.25e-3);
    }
    return s;
}

void BM_HeightsAndIndexInMemory(benchmark::State& state) {
    const rd::ParticleSnapshot s = makeSnapshot(0, 1);
    q::HeightCalculator calc;
    for (auto _ : state) {
        auto h = calc.compute(s);
        auto b = q::binarySegregation(h, {1}, {2}, 0.18);
        benchmark::DoNotOptimize(b.s);
    }
    state.counters["particles/s"] = benchmark::Counter(static_cast<double>(kParticles), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_HeightsAndIndexInMemory)->Unit(benchmark::kMillisecond);

std::string dumpFile() {
    static const std::string path = [] {
        const std::string p = (std::filesystem::temp_directory_path() / "denseBed-benchAnalysis.dump").string();
        std::ofstream out(p);
        for (int k = 0; k < kSnapshotsInFile; ++k) rd::writeLiggghtsDump(out, makeSnapshot(1000LL * k, 10u + k));
        return p;
    }();
    return path;
}

void BM_StreamDumpHeightsAndIndex(benchmark::State& state) {
    const std::string path = dumpFile();
    q::HeightCalculator calc;
    rd::ParticleSnapshot s;
    std::size_t snapshots = 0;
    for (auto _ : state) {
        rd::LiggghtsDumpReader r(path, rd::DumpColumns{false, false, true, false});  // type, x, y, z, radius
        while (r.next(s)) {
            auto b = q::binarySegregation(calc.compute(s), {1}, {2});
            benchmark::DoNotOptimize(b.s);
            ++snapshots;
        }
    }
    state.counters["s/snapshot"] =
        benchmark::Counter(static_cast<double>(snapshots), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(BM_StreamDumpHeightsAndIndex)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
