// HDF5/XDMF outputs of the analysis toolkit: round trips, per-record integrity under SIGKILL, and clear
// errors for foreign, truncated and incomplete files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "TestFiles.h"
#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/analysis/output/Hdf5.h"

namespace {

using namespace denseBed::analysis;
using denseBed::analysis::test::tempPath;
using denseBed::analysis::test::writeFile;
using ::testing::HasSubstr;

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const AnalysisError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Hdf5Series, RoundTripKeepsNumbersAndSkipsText) {
    const std::string path = tempPath("series/roundtrip.h5");
    {
        output::Hdf5SeriesWriter w(path, {"time[s]", "theta[m2/s2]", "orifice"});
        w.row({"0.1", "1.25e-3", "yes"});
        w.row({"0.2", "nan", "no"});
        w.row({"0.30000000000000004", "-7", "no"});
    }
    auto s = output::readHdf5Series(path);
    ASSERT_EQ(s.header, (std::vector<std::string>{"time[s]", "theta[m2/s2]"}));  // '/' kept in the name
    ASSERT_EQ(s.columns[0].size(), 3u);
    EXPECT_EQ(s.columns[0][0], 0.1);
    EXPECT_EQ(s.columns[0][2], 0.30000000000000004);
    EXPECT_EQ(s.columns[1][0], 1.25e-3);
    EXPECT_TRUE(std::isnan(s.columns[1][1]));
    EXPECT_EQ(s.columns[1][2], -7.0);
}

TEST(Hdf5Series, EveryRowIsOnDiskAtOnce) {
    const std::string path = tempPath("series/perrow.h5");
    output::Hdf5SeriesWriter w(path, {"k", "k2"});
    EXPECT_EQ(output::readHdf5Series(path).columns.at(0).size(), 0u);  // the empty series is there at once
    for (int k = 0; k < 5; ++k) {
        w.row({std::to_string(k), std::to_string(k * k)});
        auto s = output::readHdf5Series(path);
        ASSERT_EQ(s.columns[0].size(), static_cast<std::size_t>(k + 1));
        EXPECT_EQ(s.columns[1].back(), k * k);
        EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    }
}

// A writer killed with SIGKILL at a random moment leaves a readable series holding every row it had
// finished: rows 0..n-1 with value k in row k (issue #10 item 4). Whether a kill lands inside a write
// (path.tmp left behind) is chance, about one in two here; trials go on until two have, so that the rename
// is tested on every run rather than on most (a CI run once saw six misses in a row).
TEST(Hdf5Series, KilledWriterLeavesEveryEarlierRowReadable) {
    int midWrite = 0;
    for (int trial = 0; trial < 200 && (trial < 6 || midWrite < 2); ++trial) {
        const std::string path = tempPath("series/killed" + std::to_string(trial) + ".h5");
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            output::Hdf5SeriesWriter w(path, {"k", "value"});
            for (int k = 0;; ++k) w.row({std::to_string(k), std::to_string(3 * k)});
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(trial < 6 ? 40 + 23 * trial : 20 + 7 * (trial % 11)));
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status));
        midWrite += std::filesystem::exists(path + ".tmp") ? 1 : 0;  // the kill landed inside a write
        auto s = output::readHdf5Series(path);
        ASSERT_GE(s.columns[0].size(), 1u) << "trial " << trial;
        std::cout << "  trial " << trial << ": " << s.columns[0].size() << " rows readable after SIGKILL"
                  << (std::filesystem::exists(path + ".tmp") ? " (killed inside a write)" : "") << '\n';
        for (std::size_t k = 0; k < s.columns[0].size(); ++k) {
            ASSERT_EQ(s.columns[0][k], static_cast<double>(k));
            ASSERT_EQ(s.columns[1][k], 3.0 * static_cast<double>(k));
        }
    }
    EXPECT_GE(midWrite, 2) << "in 200 trials fewer than two kills landed inside a write: the test did not test the rename";
}

TEST(Hdf5Series, ForeignTruncatedAndIncompleteFilesGiveClearErrors) {
    const std::string text = writeFile("series/text.h5", "time,dp\n0,1\n");
    EXPECT_THAT(errorOf([&] { output::readHdf5Series(text); }), HasSubstr("text.h5: not an HDF5 file"));
    EXPECT_THAT(errorOf([&] { output::readHdf5Series(tempPath("series/absent.h5")); }), HasSubstr("absent.h5: cannot open the file"));
    const std::string empty = writeFile("series/empty.h5", "");
    EXPECT_THAT(errorOf([&] { output::readHdf5Series(empty); }), HasSubstr("empty.h5: not an HDF5 file"));

    const std::string good = tempPath("series/good.h5");
    {
        output::Hdf5SeriesWriter w(good, {"t", "x"});
        for (int k = 0; k < 200; ++k) w.row({std::to_string(k), std::to_string(k)});
    }
    const std::string bytes = slurp(good);
    for (double keep : {0.9, 0.5, 0.1}) {
        const std::string cut = writeFile("series/cut" + std::to_string(static_cast<int>(keep * 10)) + ".h5",
                                          bytes.substr(0, static_cast<std::size_t>(keep * bytes.size())));
        const std::string e = errorOf([&] { output::readHdf5Series(cut); });
        EXPECT_THAT(e, HasSubstr("cut")) << e;
        EXPECT_TRUE(e.find("corrupt or truncated") != std::string::npos || e.find("not an HDF5 file") != std::string::npos) << e;
    }
    // A valid HDF5 file that is not a series (a snapshot file).
    const std::string stem = tempPath("series/fields");
    output::Hdf5FieldSeriesWriter f(stem);
    f.snapshot(0.0, {{0, 1}, {0, 1}, {0, 1}}, {{"eps", {0.5}}});
    EXPECT_THAT(errorOf([&] { output::readHdf5Series(stem + ".fields/000000.h5"); }), HasSubstr("no group /series"));
}

TEST(Hdf5Fields, SnapshotsRoundTripAndTheXdmfDescribesThem) {
    const std::string stem = tempPath("fields/bed");
    output::Hdf5FieldSeriesWriter w(stem);
    output::RectilinearGrid g{{0.0, 0.01, 0.03, 0.06, 0.1}, {0.0, 0.02, 0.04, 0.06}, {-0.005, 0.005}};  // 4 x 3 x 1
    std::vector<double> eps(12), label(12, -1.0);
    for (int k = 0; k < 12; ++k) eps[static_cast<std::size_t>(k)] = 0.4 + 0.05 * k;
    label[5] = 0.0;
    w.snapshot(0.1, g, {{"alpha.air", eps}, {"bubble", label}});
    w.snapshot(0.30000000000000004, g, {{"alpha.air", label}, {"bubble", eps}});
    EXPECT_EQ(w.snapshots(), 2u);

    auto s = output::readHdf5FieldSnapshot(stem + ".fields/000001.h5");
    EXPECT_EQ(s.time, 0.30000000000000004);
    EXPECT_EQ(s.grid.x, g.x);
    EXPECT_EQ(s.grid.y, g.y);
    ASSERT_EQ(s.fields.size(), 2u);
    EXPECT_EQ(s.fields[0].first, "alpha.air");
    EXPECT_EQ(s.fields[0].second, label);
    EXPECT_EQ(s.fields[1].second, eps);

    const std::string xmf = slurp(w.xdmfPath());
    EXPECT_THAT(xmf, HasSubstr("CollectionType=\"Temporal\""));
    EXPECT_THAT(xmf, HasSubstr("<Time Value=\"0.1\"/>"));
    EXPECT_THAT(xmf, HasSubstr("<Time Value=\"0.30000000000000004\"/>"));
    EXPECT_THAT(xmf, HasSubstr("TopologyType=\"3DRectMesh\" Dimensions=\"2 4 5\""));  // nodes, z y x
    EXPECT_THAT(xmf, HasSubstr("Dimensions=\"1 3 4\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">bed.fields/000001.h5:/fields/bubble<"));
    // Every HDF reference names a file next to the .xmf that holds that dataset's snapshot.
    const std::regex ref(R"(>([^<:]+\.h5):(/[^<]+)<)");
    int refs = 0;
    for (auto it = std::sregex_iterator(xmf.begin(), xmf.end(), ref); it != std::sregex_iterator(); ++it, ++refs)
        EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(stem).parent_path() / (*it)[1].str())) << (*it)[1];
    EXPECT_EQ(refs, 2 * (3 + 2));
    EXPECT_THAT(errorOf([&] { w.snapshot(0.5, g, {{"short", {1.0, 2.0}}}); }), HasSubstr("field 'short' has 2 values for 12 cells"));
}

}  // namespace
