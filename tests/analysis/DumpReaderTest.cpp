// LIGGGHTS dump custom reader: column order, scaled coordinates, several snapshots, corrupt files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "TestFiles.h"
#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/analysis/readers/LiggghtsDump.h"

using namespace denseBed::analysis;
using namespace denseBed::analysis::readers;
using ::testing::HasSubstr;

namespace {

const char* twoSnapshots =
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n0 0.15\n0 0.015\n0 1.0\n"
    "ITEM: ATOMS type z id diameter x y vz vx vy extra\n"
    "1 0.10 7 0.0015 0.01 0.005 0.3 0.1 0.2 9\n"
    "2 0.20 8 0.0025 0.02 0.006 0.6 0.4 0.5 9\n"
    "1 0.30 9 0.0015 0.03 0.007 0.9 0.7 0.8 9\n"
    "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp ff\n0 2\n0 1\n0 4\n"
    "ITEM: ATOMS id type xs ys zs\n"
    "1 3 0.5 0.5 0.25\n";

// Expects AnalysisError whose message contains all of `parts`.
void expectError(const std::string& name, const std::string& text, std::vector<std::string> parts) {
    const std::string path = test::writeFile("dumps/" + name, text);
    try {
        LiggghtsDumpReader r(path);
        ParticleSnapshot s;
        while (r.next(s)) {
        }
        FAIL() << "no error for " << name;
    } catch (const AnalysisError& e) {
        EXPECT_THAT(e.what(), HasSubstr(path)) << name;
        for (const auto& p : parts) EXPECT_THAT(e.what(), HasSubstr(p)) << name;
    }
}

const char* header3 = "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n";

}  // namespace

TEST(LiggghtsDump, ReadsAnyColumnOrderAndSeveralSnapshots) {
    LiggghtsDumpReader r(test::writeFile("dumps/good.dump", twoSnapshots));
    ParticleSnapshot s;
    ASSERT_TRUE(r.next(s));
    EXPECT_EQ(s.timestep, 100);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s.id[1], 8);
    EXPECT_EQ(s.type[1], 2);
    EXPECT_DOUBLE_EQ(s.x[2], 0.03);
    EXPECT_DOUBLE_EQ(s.y[0], 0.005);
    EXPECT_DOUBLE_EQ(s.z[1], 0.20);
    EXPECT_DOUBLE_EQ(s.vx[0], 0.1);
    EXPECT_DOUBLE_EQ(s.vy[0], 0.2);
    EXPECT_DOUBLE_EQ(s.vz[0], 0.3);
    EXPECT_DOUBLE_EQ(s.radius[1], 0.00125);  // diameter / 2
    EXPECT_DOUBLE_EQ(s.box[2][1], 1.0);
    ASSERT_TRUE(r.next(s));
    EXPECT_EQ(s.timestep, 200);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_DOUBLE_EQ(s.x[0], 1.0);  // scaled: 0 + 0.5 * 2
    EXPECT_DOUBLE_EQ(s.z[0], 1.0);  // 0.25 * 4
    EXPECT_FALSE(s.hasVelocity());
    EXPECT_FALSE(s.hasRadius());
    EXPECT_FALSE(r.next(s));
    EXPECT_EQ(r.count(), 2u);
}

TEST(LiggghtsDump, SkipsColumnsNotAskedFor) {
    DumpColumns cols;
    cols.velocities = false;
    cols.ids = false;
    LiggghtsDumpReader r(test::writeFile("dumps/good2.dump", twoSnapshots), cols);
    ParticleSnapshot s;
    ASSERT_TRUE(r.next(s));
    EXPECT_FALSE(s.hasVelocity());
    EXPECT_TRUE(s.id.empty());
    EXPECT_DOUBLE_EQ(s.z[2], 0.30);
}

TEST(LiggghtsDump, WriterRoundTrip) {
    ParticleSnapshot s;
    s.timestep = 42;
    s.box = {{{0, 1}, {0, 0.1}, {0, 2}}};
    s.id = {1, 2};
    s.type = {1, 2};
    s.x = {0.1, 0.2};
    s.y = {0.05, 0.06};
    s.z = {0.3, 1.7};
    s.vx = {1, 2};
    s.vy = {3, 4};
    s.vz = {5, 6};
    s.radius = {0.001, 0.002};
    std::ostringstream out;
    writeLiggghtsDump(out, s);
    writeLiggghtsDump(out, s);
    LiggghtsDumpReader r(test::writeFile("dumps/roundtrip.dump", out.str()));
    ParticleSnapshot t;
    ASSERT_TRUE(r.next(t));
    ASSERT_TRUE(r.next(t));
    EXPECT_FALSE(r.next(t));
    EXPECT_EQ(t.timestep, 42);
    EXPECT_DOUBLE_EQ(t.z[1], 1.7);
    EXPECT_DOUBLE_EQ(t.vz[1], 6);
    EXPECT_DOUBLE_EQ(t.radius[0], 0.001);
}

// ---- corrupt and truncated files: a clear error, never a crash ------------------------------------

TEST(LiggghtsDumpCorrupt, TruncatedAtomSection) {
    expectError("truncated.dump", std::string(header3) + "ITEM: ATOMS id type x y z\n1 1 0 0 0\n2 1 0 0 0\n",
                {":12:", "file ends early", "expected 3 atom lines", "got 2"});
    // Cut inside a line.
    expectError("truncated2.dump", std::string(header3) + "ITEM: ATOMS id type x y z\n1 1 0 0 0\n2 1 0 0",
                {":11:", "atom line has 4 columns, expected 5"});
}

TEST(LiggghtsDumpCorrupt, NotANumber) {
    expectError("nan.dump", std::string(header3) + "ITEM: ATOMS id type x y z\n1 1 0 0 0\n2 1 0 0 abc\n3 1 0 0 0\n",
                {":11:", "column 'z'", "expected a number, got 'abc'"});
}

TEST(LiggghtsDumpCorrupt, MissingTypeColumn) {
    expectError("notype.dump", std::string(header3) + "ITEM: ATOMS id x y z\n1 0 0 0\n2 0 0 0\n3 0 0 0\n",
                {":9:", "lacks the column 'type'"});
}

TEST(LiggghtsDumpCorrupt, ShortAtomLine) {
    expectError("short.dump", std::string(header3) + "ITEM: ATOMS id type x y z radius\n1 1 0 0 0 0\n2 1 0 0\n3 1 0 0 0 0\n",
                {":11:", "atom line has 4 columns, expected 6"});
}

TEST(LiggghtsDumpCorrupt, ShortLineInSkippedColumns) {
    expectError("shortskip.dump", std::string(header3) + "ITEM: ATOMS type x y z foo bar\n1 0 0 0 1 2\n1 0 0 0 1\n1 0 0 0 1 2\n",
                {":11:", "atom line has 5 columns, expected 6"});
}

TEST(LiggghtsDumpCorrupt, FewerAtomsThanAnnounced) {
    expectError("fewer.dump", std::string(header3) + "ITEM: ATOMS id type x y z\n1 1 0 0 0\nITEM: TIMESTEP\n6\n",
                {":11:", "got 1 before the next ITEM"});
}

TEST(LiggghtsDumpCorrupt, WrongItem) {
    expectError("item.dump", "ITEM: TIMESTEPS\n5\n", {":1:", "expected 'ITEM: TIMESTEP'"});
}

TEST(LiggghtsDumpCorrupt, NegativeAtomCount) {
    expectError("negative.dump", "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n-4\n", {":4:", "number of atoms is -4"});
}

TEST(LiggghtsDumpCorrupt, BadBoxBounds) {
    expectError("box.dump", "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0\n",
                {":7:", "box bounds of y: expected 'lo hi'"});
}

TEST(LiggghtsDumpCorrupt, HalfVelocity) {
    expectError("halfvel.dump", std::string(header3) + "ITEM: ATOMS type x y z vx vy\n",
                {":9:", "some but not all of vx, vy, vz"});
}

TEST(LiggghtsDumpCorrupt, MissingFile) {
    try {
        LiggghtsDumpReader r(test::tempPath("dumps/does-not-exist.dump"));
        FAIL();
    } catch (const AnalysisError& e) {
        EXPECT_THAT(e.what(), HasSubstr("does-not-exist.dump: cannot open"));
    }
}

TEST(LiggghtsDumpCorrupt, EveryTruncationIsACleanErrorOrAShorterRead) {
    const std::string full = twoSnapshots;
    for (std::size_t n = 0; n < full.size(); ++n) {
        const std::string path = test::writeFile("dumps/cut.dump", full.substr(0, n));
        try {
            LiggghtsDumpReader r(path);
            ParticleSnapshot s;
            while (r.next(s)) {
            }
        } catch (const AnalysisError&) {
            // expected for most cuts
        } catch (const std::exception& e) {
            ADD_FAILURE() << "cut at byte " << n << ": " << e.what();
        }
    }
}
