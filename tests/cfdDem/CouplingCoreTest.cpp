// The OpenFOAM-free coupling core: the step ratio, the three void-fraction kernels (solid volume
// conserved to 1e-12 including particles that straddle walls), the solids-fraction limiter, and the
// consistency of scatter (particles -> cells) with gather (cells -> particles).
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "denseBed/cfdDem/CouplingClock.h"
#include "denseBed/cfdDem/ParticleCellMap.h"
#include "denseBed/closures/core/Constants.h"

using namespace denseBed::cfdDem;
using ::testing::HasSubstr;

TEST(CfdDemCouplingClock, IntegerRatioAndErrors) {
    EXPECT_EQ(CouplingClock(1e-4, 2.5e-6).demStepsPerFlowStep(), 40);
    EXPECT_EQ(CouplingClock(2.5e-5, 1e-6).demStepsPerFlowStep(), 25);
    try {
        CouplingClock(1e-4, 3e-6);
        FAIL();
    } catch (const CouplingError& e) {
        EXPECT_THAT(e.what(), HasSubstr("flow time step (0.0001 s) is not an integer multiple of the DEM time step (3e-06 s)"));
    }
    EXPECT_THROW(CouplingClock(1e-6, 1e-5), CouplingError);  // fewer than one DEM step
    EXPECT_THROW(CouplingClock(-1e-4, 1e-6), CouplingError);
}

namespace {

// A pseudo-2D bed like the thesis Ch5 grid: 3.33 mm cells, one cell deep, 2.5 mm particles.
struct Bed {
    Bed() : grid(lo, hi, 15, 30, 1) {}
    double lo[3] = {0.0, 0.0, 0.0};
    double hi[3] = {0.05, 0.10, 0.015};
    UniformGrid grid;
};

std::vector<double> randomParticles(int n, const Bed& b, double r, unsigned seed, bool touchWalls) {
    std::mt19937 gen(seed);
    std::vector<double> x(3 * n);
    for (int a = 0; a < n; ++a)
        for (int d = 0; d < 3; ++d) {
            // touchWalls: centres anywhere inside, so spheres straddle the walls; else fully inside
            const double margin = touchWalls ? 0.0 : r;
            std::uniform_real_distribution<double> u(b.lo[d] + margin, b.hi[d] - margin);
            x[3 * a + d] = u(gen);
        }
    return x;
}

}  // namespace

class CfdDemKernels : public ::testing::TestWithParam<const char*> {};

TEST_P(CfdDemKernels, SolidVolumeConservedIncludingWallStraddlers) {
    Bed bed;
    const auto kernel = makeVoidFractionKernel(GetParam());
    ParticleCellMap map(bed.grid.mesh(), bed.grid, *kernel);
    const int n = 2000;
    const double r = 1.25e-3;
    const auto x = randomParticles(n, bed, r, 42, true);
    std::vector<double> radius(n, r);
    for (int a = 0; a < n; a += 3) radius[a] = 0.75e-3;  // bidisperse
    const ParticleArrays p{static_cast<std::size_t>(n), x.data(), radius.data()};
    map.update(p);
    std::vector<double> cell(bed.grid.mesh().nCells);
    map.solidVolume(p, cell.data());
    double particles = 0.0;
    for (double rr : radius) particles += denseBed::closures::sphereVolume(2 * rr);
    const double mapped = std::accumulate(cell.begin(), cell.end(), 0.0);
    EXPECT_NEAR(mapped, particles, 1e-12 * particles) << GetParam();
    for (double v : cell) EXPECT_GE(v, 0.0);
    // Weights of every particle sum to one.
    for (std::size_t a = 0; a < p.count; ++a) {
        double s = 0.0;
        for (std::size_t i = map.offset(a); i < map.offset(a + 1); ++i) s += map.weights()[i];
        EXPECT_NEAR(s, 1.0, 1e-14);
    }
}

// Cells -> particles uses the same weights: a uniform field comes back exactly, and the transpose
// identity sum_k f_k S_k = sum_a g_a value_a holds (what the gas gets equals what the particles see).
TEST_P(CfdDemKernels, GatherIsTheTransposeOfScatter) {
    Bed bed;
    const auto kernel = makeVoidFractionKernel(GetParam());
    ParticleCellMap map(bed.grid.mesh(), bed.grid, *kernel);
    const int n = 500;
    const auto x = randomParticles(n, bed, 1.25e-3, 7, true);
    std::vector<double> radius(n, 1.25e-3), value(n);
    for (int a = 0; a < n; ++a) value[a] = 1.0 + std::sin(a);
    const ParticleArrays p{static_cast<std::size_t>(n), x.data(), radius.data()};
    map.update(p);
    const int nc = bed.grid.mesh().nCells;
    std::vector<double> field(nc), scattered(nc, 0.0), gathered(n), uniform(nc, 3.5);
    for (int c = 0; c < nc; ++c) field[c] = std::cos(0.3 * c);
    map.scatter(value.data(), 1, scattered.data());
    map.gather(field.data(), 1, 0, gathered.data(), 1);
    double lhs = 0.0, rhs = 0.0;
    for (int c = 0; c < nc; ++c) lhs += field[c] * scattered[c];
    for (int a = 0; a < n; ++a) rhs += gathered[a] * value[a];
    EXPECT_NEAR(lhs, rhs, 1e-12 * std::abs(lhs));
    map.gather(uniform.data(), 1, 0, gathered.data(), 1);
    for (double g : gathered) EXPECT_NEAR(g, 3.5, 1e-13);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, CfdDemKernels, ::testing::Values("centre", "divided", "diffused"));

// The divided kernel splits a particle on a cell face evenly; centre puts it all on one side.
TEST(CfdDemKernels, DividedSplitsAParticleOnAFace) {
    Bed bed;  // cell width 0.05/15 = 3.333 mm
    const auto divided = makeVoidFractionKernel("divided");
    ParticleCellMap map(bed.grid.mesh(), bed.grid, *divided);
    const int j = 10;
    const double x[3] = {0.05 / 15 * 3, (j + 0.5) * 0.10 / 30, 0.0075}, r = 1.25e-3;  // on the face i = 2 | 3
    map.update({1, x, &r});
    std::vector<double> cell(bed.grid.mesh().nCells);
    map.solidVolume({1, x, &r}, cell.data());
    const double v = denseBed::closures::sphereVolume(2 * r);
    EXPECT_NEAR(cell[bed.grid.index(2, j, 0)] / v, 0.5, 1e-14);
    EXPECT_NEAR(cell[bed.grid.index(3, j, 0)] / v, 0.5, 1e-14);
}

TEST(CfdDemKernels, ErrorsNameTheProblem) {
    try {
        makeVoidFractionKernel("gaussian");
        FAIL();
    } catch (const CouplingError& e) {
        EXPECT_THAT(e.what(), HasSubstr("unknown kernel 'gaussian' (valid: centre, divided, diffused)"));
    }
    Bed bed;
    const auto k = makeVoidFractionKernel("centre");
    ParticleCellMap map(bed.grid.mesh(), bed.grid, *k);
    const double x[3] = {0.2, 0.05, 0.0075}, r = 1e-3;
    try {
        map.update({1, x, &r});
        FAIL();
    } catch (const CouplingError& e) {
        EXPECT_THAT(e.what(), HasSubstr("particle 0 at (0.2, 0.05, 0.0075) is outside the gas mesh"));
    }
}

// Overfull cells give their excess to neighbours, nothing is dropped, and no cell ends above the limit.
TEST(CfdDemLimiter, RedistributesAndConserves) {
    Bed bed;
    const auto& m = bed.grid.mesh();
    std::vector<double> solid(m.nCells, 0.3 * m.cellVolumes[0]);
    solid[bed.grid.index(7, 0, 0)] = 1.4 * m.cellVolumes[0];   // a floor cell at 140% (corner case)
    solid[bed.grid.index(0, 0, 0)] = 0.95 * m.cellVolumes[0];  // a corner cell
    const double before = std::accumulate(solid.begin(), solid.end(), 0.0);
    const auto report = limitSolidsFraction(m, 0.64, solid.data());
    const double after = std::accumulate(solid.begin(), solid.end(), 0.0);
    EXPECT_NEAR(after, before, 1e-14 * before);
    EXPECT_EQ(report.overfullCells, 2);
    EXPECT_GT(report.movedVolume, 0.0);
    for (int c = 0; c < m.nCells; ++c) EXPECT_LE(solid[c], 0.64 * m.cellVolumes[c] * (1 + 1e-12));
    std::vector<double> full(m.nCells, 0.7 * m.cellVolumes[0]);
    EXPECT_THROW(limitSolidsFraction(m, 0.64, full.data()), CouplingError);
}
