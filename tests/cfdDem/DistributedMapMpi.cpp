// The rank-to-rank particle <-> cell map of parallel denseDemFoam runs (DistributedParticleMap,
// ParticleExchange, LatticeBlock), against the serial ParticleCellMap on the whole grid. Run under
// mpirun -np 1, 2 and 3 (tests/mpi/CMakeLists.txt). The gas cells are split by columns, the particles by
// rows (the two decompositions do not match), particles straddle processor boundaries and walls:
//   * solid volume: summed over the ranks, equal to the particles' volume to 1e-12 relative, and each
//     cell's volume equal to the serial map's to 1e-12 of a particle volume (each sub-volume on one rank);
//   * cells -> particles: the partial sums sent back and added on the particle's DEM rank equal the
//     serial gather to 1e-12;
//   * no global gather: each rank receives only the particles within the kernel's reach of its cells.
// Each run prints the measured errors.
#include <gtest/gtest.h>
#include <gmock/gmock.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "denseBed/cfdDem/CouplingClock.h"
#include "denseBed/cfdDem/DistributedParticleMap.h"
#include "denseBed/cfdDem/Lattice.h"
#include "denseBed/cfdDem/MeshView.h"
#include "denseBed/cfdDem/ParticleCellMap.h"
#include "denseBed/closures/core/Constants.h"

using namespace denseBed::cfdDem;

namespace {

int rank() {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}
int size() {
    int s = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &s);
    return s;
}

// The grid of CouplingCoreTest: 15 x 30 x 1 cells on 0.05 x 0.10 x 0.015 m (3.33 mm cells), so a 2.5 mm
// particle's kernel reaches up to three cells.
constexpr double lo[3] = {0.0, 0.0, 0.0};
constexpr double hi[3] = {0.05, 0.10, 0.015};
constexpr int nx = 15, ny = 30, nz = 1;

Lattice lattice() {
    Lattice l;
    const int n[3] = {nx, ny, nz};
    for (int d = 0; d < 3; ++d) {
        l.lo[d] = lo[d];
        l.n[d] = n[d];
        l.h[d] = (hi[d] - lo[d]) / n[d];
    }
    return l;
}

// Every rank draws the same particles (seeded) and keeps its rows: the DEM decomposition by y.
struct Particles {
    std::vector<double> x, r;  // all particles
    std::vector<int> mine;     // indices of this rank's
};

Particles draw(int n, unsigned seed, bool polydisperse) {
    Particles p;
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int a = 0; a < n; ++a) {
        for (int d = 0; d < 3; ++d) p.x.push_back(lo[d] + u(gen) * (hi[d] - lo[d]));  // anywhere: walls straddled
        p.r.push_back(polydisperse ? 0.75e-3 + 0.5e-3 * u(gen) : 1.25e-3);
    }
    // A few exactly on the processor cuts and cell faces (the ties the lattice arithmetic decides).
    for (int k = 0; k < 6; ++k) {
        p.x[3 * k] = lo[0] + (k + 1) * (hi[0] - lo[0]) / 7.0;
        p.x[3 * k + 1] = lo[1] + (hi[1] - lo[1]) * (k % 2 + 1) / 3.0;
    }
    p.x[3 * 6] = hi[0], p.x[3 * 6 + 1] = hi[1];  // the upper corner
    const int s = size(), me = rank();
    for (int a = 0; a < n; ++a) {
        const int owner = std::min(s - 1, static_cast<int>((p.x[3 * a + 1] - lo[1]) / (hi[1] - lo[1]) * s));
        if (owner == me) p.mine.push_back(a);
    }
    return p;
}

// Gas decomposition by x columns: cell (i, j, k) belongs to rank i * size / nx; own cells in (k, j, i) order.
std::vector<int> ownCells(std::vector<int>& globalOfOwn) {
    std::vector<int> ijk;
    const int s = size(), me = rank();
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                if (i * s / nx == me) {
                    ijk.insert(ijk.end(), {i, j, k});
                    globalOfOwn.push_back(i + nx * (j + ny * k));
                }
    return ijk;
}

double field(const double* c, int comp) { return std::sin(100.0 * c[0] + 3.0 * comp) + 40.0 * c[1] * c[1] + comp; }

}  // namespace

class DistributedMap : public ::testing::TestWithParam<const char*> {};

TEST_P(DistributedMap, ConservesVolumeAndMatchesSerialMap) {
    const bool poly = std::string(GetParam()) != "centre";
    auto kernel = makeVoidFractionKernel(GetParam(), 1.0);
    const Particles all = draw(600, 7, poly);

    // Serial reference on the whole grid.
    UniformGrid grid(lo, hi, nx, ny, nz);
    ParticleCellMap serial(grid.mesh(), grid, *kernel);
    const std::size_t nAll = all.r.size();
    serial.update({nAll, all.x.data(), all.r.data()});
    std::vector<double> serialVolume(nx * ny * nz);
    serial.solidVolume({nAll, all.x.data(), all.r.data()}, serialVolume.data());
    std::vector<double> cellField(3 * nx * ny * nz), serialGather(3 * nAll);
    for (int c = 0; c < nx * ny * nz; ++c)
        for (int comp = 0; comp < 3; ++comp) cellField[3 * c + comp] = field(grid.mesh().centre(c), comp);
    for (int comp = 0; comp < 3; ++comp) serial.gather(cellField.data(), 3, comp, serialGather.data() + comp, 3);

    // Distributed.
    std::vector<int> globalOfOwn;
    const std::vector<int> ijk = ownCells(globalOfOwn);
    const int nOwn = static_cast<int>(globalOfOwn.size());
    DistributedParticleMap dmap(MPI_COMM_WORLD, lattice(), ijk.data(), nOwn, *kernel);
    const std::size_t n = all.mine.size();
    std::vector<double> rows(5 * n);
    std::vector<int> tags(n);
    for (std::size_t a = 0; a < n; ++a) {
        const int g = all.mine[a];
        for (int d = 0; d < 3; ++d) rows[5 * a + d] = all.x[3 * g + d];
        rows[5 * a + 3] = all.r[g];
        rows[5 * a + 4] = g;  // a column that travels along
        tags[a] = g + 1;
    }
    dmap.update(n, rows.data(), 5, tags.data());
    const std::size_t m = dmap.receivedCount();
    for (std::size_t j = 0; j < m; ++j) {
        const int g = static_cast<int>(dmap.receivedRows()[5 * j + 4]);
        ASSERT_EQ(dmap.receivedRows()[5 * j + 3], all.r[g]);
    }

    // Solid volume: own cells, then the lattice-wide array for the comparison (test only).
    std::vector<double> own(nOwn), global(nx * ny * nz, 0.0);
    dmap.map().solidVolume(dmap.receivedParticles(), own.data());
    for (int c = 0; c < nOwn; ++c) global[globalOfOwn[c]] = own[c];
    MPI_Allreduce(MPI_IN_PLACE, global.data(), static_cast<int>(global.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    double total = 0.0, particles = 0.0, worstCell = 0.0;
    for (int c = 0; c < nx * ny * nz; ++c) {
        total += global[c];
        worstCell = std::max(worstCell, std::fabs(global[c] - serialVolume[c]));
    }
    for (std::size_t a = 0; a < nAll; ++a) particles += denseBed::closures::sphereVolume(2.0 * all.r[a]);
    const double vp = denseBed::closures::sphereVolume(2.5e-3);
    EXPECT_LE(std::fabs(total / particles - 1.0), 1e-12);
    EXPECT_LE(worstCell, 1e-12 * vp);

    // Cells -> particles: partial sums back to the DEM ranks.
    std::vector<double> ownField(3 * nOwn);
    for (int c = 0; c < nOwn; ++c)
        for (int comp = 0; comp < 3; ++comp) ownField[3 * c + comp] = cellField[3 * globalOfOwn[c] + comp];
    std::vector<double> partial(3 * m), summed(3 * n);
    for (int comp = 0; comp < 3; ++comp) dmap.map().gather(ownField.data(), 3, comp, partial.data() + comp, 3);
    dmap.exchange().reverseSum(partial.data(), 3, summed.data());
    double worstGather = 0.0;
    for (std::size_t a = 0; a < n; ++a)
        for (int comp = 0; comp < 3; ++comp) {
            const double ref = serialGather[3 * all.mine[a] + comp];
            worstGather = std::max(worstGather, std::fabs(summed[3 * a + comp] - ref) / std::max(1.0, std::fabs(ref)));
        }
    MPI_Allreduce(MPI_IN_PLACE, &worstGather, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    EXPECT_LE(worstGather, 1e-12);

    // Rank to rank, not a global gather: with more than one gas rank, each receives fewer than all.
    long received = static_cast<long>(m), copies = static_cast<long>(dmap.exchange().sentCount()), most = received;
    MPI_Allreduce(MPI_IN_PLACE, &copies, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
    if (size() > 1) {
        EXPECT_LT(most, static_cast<long>(nAll));
    }
    EXPECT_GE(copies, static_cast<long>(nAll));
    if (rank() == 0)
        std::printf("[ measured ] %s, %d ranks: |sum V / V_p - 1| = %.2e, worst cell %.2e V_p, worst gather %.2e; "
                    "%ld copies of %zu particles, at most %ld on one rank\n",
                    GetParam(), size(), std::fabs(total / particles - 1.0), worstCell / vp, worstGather, copies, nAll,
                    most);
}

INSTANTIATE_TEST_SUITE_P(Kernels, DistributedMap, ::testing::Values("centre", "divided", "diffused"));

TEST(DistributedMap, ParticleOutsideTheMeshIsNamedByItsId) {
    auto kernel = makeVoidFractionKernel("divided");
    std::vector<int> globalOfOwn;
    const std::vector<int> ijk = ownCells(globalOfOwn);
    DistributedParticleMap dmap(MPI_COMM_WORLD, lattice(), ijk.data(), static_cast<int>(globalOfOwn.size()), *kernel);
    // Every rank holds one particle outside (collective: all throw before any exchange).
    const double row[4] = {0.02, 0.101, 0.005, 1e-3};
    const int tag = 4711;
    try {
        dmap.update(1, row, 4, &tag);
        FAIL() << "no error for a particle outside the mesh";
    } catch (const CouplingError& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("particle 4711 at (0.02, 0.101, 0.005) is outside the gas mesh"));
    }
}

TEST(LatticeBlock, SameCellsAsTheUniformGridIncludingFacesAndTheUpperBoundary) {
    UniformGrid grid(lo, hi, nx, ny, nz);
    const int blo[3] = {3, 5, 0}, bhi[3] = {9, 17, 1};
    LatticeBlock block(lattice(), blo, bhi);
    const Lattice l = lattice();
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-0.01, 1.01);
    for (int s = 0; s < 20000; ++s) {
        double p[3];
        for (int d = 0; d < 3; ++d) p[d] = lo[d] + u(gen) * (hi[d] - lo[d]);
        if (s % 4 == 0) p[0] = lo[0] + (s % nx) * l.h[0];  // on a cell face
        const int c = grid.findCell(p, -1);
        const int b = block.findCell(p, -1);
        if (c < 0) {
            EXPECT_EQ(b, -1);
            continue;
        }
        const int gi = c % nx, gj = (c / nx) % ny;
        const bool inside = gi >= blo[0] && gi < bhi[0] && gj >= blo[1] && gj < bhi[1];
        if (!inside) {
            EXPECT_EQ(b, -1);
            continue;
        }
        ASSERT_GE(b, 0);
        int g[3];
        block.ijk(b, g);
        EXPECT_EQ(g[0], gi);
        EXPECT_EQ(g[1], gj);
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(block.mesh().centre(b)[d], grid.mesh().centre(c)[d], 1e-15);
    }
    const double corner[3] = {hi[0], hi[1], hi[2]};
    int g[3];
    ASSERT_TRUE(l.locate(corner, g));
    EXPECT_EQ(g[0], nx - 1);
    EXPECT_EQ(g[1], ny - 1);
}

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    ::testing::InitGoogleTest(&argc, argv);
    if (rank() != 0) {
        auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
        delete listeners.Release(listeners.default_result_printer());
    }
    int failed = RUN_ALL_TESTS();
    MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return failed;
}
