// Drag-kernel throughput: evaluations per second of each law on one core, over 4096 varied states
// (phi 0.01-0.62, Re 0.1-500, y 0.6-1.6), so branches and pow/exp costs are those of a real bed.
// Run: build/bin/benchDragLaws --benchmark_min_time=0.5   (results in docs/benchmarks.md)
#include <benchmark/benchmark.h>

#include <vector>

#include "denseBed/closures/drag/DragLaws.h"

using namespace denseBed::closures::drag;

namespace {

std::vector<DragState> makeStates() {
    std::vector<DragState> states;
    unsigned seed = 12345;
    auto uniform = [&seed]() {  // LCG: reproducible without <random> distribution differences
        seed = 1664525u * seed + 1013904223u;
        return (seed >> 8) * (1.0 / 16777216.0);
    };
    for (int i = 0; i < 4096; ++i) {
        const double phi = 0.01 + 0.61 * uniform();
        const double d = 1.5e-3 + 1e-3 * uniform();
        const double y = 0.6 + uniform();
        const double Re = 0.1 + 500.0 * uniform();
        const double slip = Re * 1.8e-5 / ((1 - phi) * 1.2 * d);
        states.push_back(DragState::polydisperse(phi, phi * 0.5, slip, d, d / y));
    }
    return states;
}

const std::vector<DragState>& states() {
    static const std::vector<DragState> s = makeStates();
    return s;
}

// A law called directly: what a wrapper does after selecting the law once, outside its loop.
template <class Law>
void direct(benchmark::State& st) {
    const auto& s = states();
    double sum = 0.0;
    for (auto _ : st) {
        for (const auto& x : s) sum += Law::evaluate(x).beta;
        benchmark::DoNotOptimize(sum);
    }
    st.SetItemsProcessed(st.iterations() * static_cast<long>(s.size()));
}

// The same law through the run-time name table (a function pointer per call).
void byName(benchmark::State& st, const char* name) {
    const auto law = findDragLaw(name).evaluate;
    const auto& s = states();
    double sum = 0.0;
    for (auto _ : st) {
        for (const auto& x : s) sum += law(x).beta;
        benchmark::DoNotOptimize(sum);
    }
    st.SetItemsProcessed(st.iterations() * static_cast<long>(s.size()));
}

}  // namespace

BENCHMARK_TEMPLATE(direct, BeetstraPolydisperse);
BENCHMARK_CAPTURE(byName, BeetstraPolydisperse, "BeetstraPolydisperse");
BENCHMARK_TEMPLATE(direct, BeetstraPolydisperseCubic);
BENCHMARK_TEMPLATE(direct, Beetstra);
BENCHMARK_TEMPLATE(direct, ErgunWenYu);
BENCHMARK_TEMPLATE(direct, ErgunModified);
BENCHMARK_TEMPLATE(direct, KochHill);
BENCHMARK_TEMPLATE(direct, Foscolo);
BENCHMARK_TEMPLATE(direct, Garside);

BENCHMARK_MAIN();
