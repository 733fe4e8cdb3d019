// OpenFOAM field and mesh readers: ASCII and binary, uniform and nonuniform, corrupt files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TestFoam.h"
#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/analysis/readers/FoamField.h"

using namespace denseBed::analysis;
using namespace denseBed::analysis::readers;
using ::testing::HasSubstr;

namespace {

void expectFieldError(const std::string& name, const std::string& text, std::vector<std::string> parts, bool vector = false) {
    const std::string path = test::writeFile("foam/" + name, text);
    try {
        if (vector) readFoamVectorField(path);
        else readFoamScalarField(path);
        FAIL() << "no error for " << name;
    } catch (const AnalysisError& e) {
        EXPECT_THAT(e.what(), HasSubstr(path)) << name;
        for (const auto& p : parts) EXPECT_THAT(e.what(), HasSubstr(p)) << name;
    }
}

}  // namespace

TEST(FoamField, AsciiNonuniformScalar) {
    auto f = readFoamScalarField(test::writeFile("foam/0.1/alpha.air", test::scalarFieldText({0.4, 0.5, 1.0}, false)));
    EXPECT_FALSE(f.uniform);
    EXPECT_EQ(f.name, "alpha.air");
    EXPECT_THAT(f.values, ::testing::ElementsAre(0.4, 0.5, 1.0));
}

TEST(FoamField, BinaryNonuniformScalarIsBitExact) {
    std::vector<double> v{0.1, 1.0 / 3.0, 2.5e-7, 0.99999999999};
    auto f = readFoamScalarField(test::writeFile("foam/bin/alpha.air", test::scalarFieldText(v, true)));
    EXPECT_EQ(f.values, v);
}

TEST(FoamField, UniformScalarExpandsToTheCells) {
    auto f = readFoamScalarField(test::writeFile(
        "foam/u/p", test::foamHeader("volScalarField", "p", false) + "dimensions [1 -1 -2 0 0 0 0];\ninternalField   uniform 1e5;\n"));
    EXPECT_TRUE(f.uniform);
    EXPECT_EQ(f.forCells(4, "p"), std::vector<double>(4, 1e5));
}

TEST(FoamField, VectorAsciiBinaryUniformAndCompactForm) {
    auto a = readFoamVectorField(test::writeFile(
        "foam/U.ascii", test::foamHeader("volVectorField", "U", false) +
                            "dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> 2((1 2 3) (4 5 6.5));\n"));
    ASSERT_EQ(a.values.size(), 2u);
    EXPECT_DOUBLE_EQ(a.values[1][2], 6.5);
    std::vector<double> raw{1, 2, 3, -4, -5, -6};
    auto b = readFoamVectorField(test::writeFile("foam/U.bin", test::foamHeader("volVectorField", "U", true) +
                                                                  "dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> 2(" +
                                                                  test::rawBytes(raw) + ");\n"));
    ASSERT_EQ(b.values.size(), 2u);
    EXPECT_DOUBLE_EQ(b.values[1][1], -5);
    auto c = readFoamVectorField(
        test::writeFile("foam/U.uniform", test::foamHeader("volVectorField", "U", false) + "internalField uniform (0 0 0.1);\n"));
    EXPECT_TRUE(c.uniform);
    EXPECT_DOUBLE_EQ(c.forCells(3, "U")[2][2], 0.1);
    auto d = readFoamScalarField(test::writeFile(
        "foam/compact", test::foamHeader("volScalarField", "alpha", false) + "internalField nonuniform List<scalar> 3{0.7};\n"));
    EXPECT_EQ(d.values, std::vector<double>(3, 0.7));
}

TEST(FoamMesh, AsciiAndBinaryBoxMeshGiveTheGrid) {
    for (bool binary : {false, true}) {
        std::vector<double> yEdges{0.0, 0.1, 0.3, 0.6};  // graded in y
        const std::string dir = test::writeBoxMesh(binary ? "meshBin" : "meshAscii", 4, 3, 0.2, 0.6, 0.01, binary, &yEdges);
        FoamMesh m = readFoamMesh(dir);
        EXPECT_EQ(m.nCells(), 12u);
        auto c = m.cellCentres();
        EXPECT_NEAR(c[5][0], 0.075, 1e-12);  // cell (1,1)
        EXPECT_NEAR(c[5][1], 0.2, 1e-12);
        EXPECT_NEAR(c[5][2], 0.005, 1e-12);
        MeshGrid2D g = pseudo2DGrid(m, 0, 1, dir);
        EXPECT_EQ(g.grid.nx(), 4);
        EXPECT_EQ(g.grid.ny(), 3);
        EXPECT_DOUBLE_EQ(g.grid.dy(2), 0.3);
        for (std::size_t k = 0; k < 12; ++k) EXPECT_EQ(g.meshCellOfGridCell[k], k);
    }
}

TEST(FoamMesh, RejectsAMeshThatIsNotOneCellDeep) {
    // The same box mesh seen with z as the vertical axis: depth axis y has 4 distinct values.
    const std::string dir = test::writeBoxMesh("meshDeep", 2, 3, 0.2, 0.3, 0.01, false);
    FoamMesh m = readFoamMesh(dir);
    try {
        pseudo2DGrid(m, 0, 2, dir);
        FAIL();
    } catch (const AnalysisError& e) {
        EXPECT_THAT(e.what(), HasSubstr("not a one-cell-deep mesh"));
        EXPECT_THAT(e.what(), HasSubstr("distinct y values, expected 2"));
    }
}

TEST(FoamTime, FromTheDirectoryName) {
    EXPECT_DOUBLE_EQ(foamTimeOfField("case/0.125/alpha.air"), 0.125);
    EXPECT_THROW(foamTimeOfField("case/constant/alpha.air"), AnalysisError);
}

// ---- corrupt and truncated files ---------------------------------------------------------------

TEST(FoamFieldCorrupt, BinaryBlockTruncated) {
    std::string t = test::scalarFieldText({1, 2, 3, 4, 5, 6, 7, 8}, true);
    t = t.substr(0, t.find("internalField") + 60);  // cut inside the raw block
    expectFieldError("truncBin", t, {"binary list of internalField truncated", "expected 8 scalars (64 bytes)"});
}

TEST(FoamFieldCorrupt, BinaryCountDisagreesWithData) {
    std::string t = test::foamHeader("volScalarField", "alpha", true) + "internalField nonuniform List<scalar> 2(" +
                    test::rawBytes(std::vector<double>{1, 2, 3}) + ");\n";
    expectFieldError("countBin", t, {"expected ')' after 16 bytes"});
}

TEST(FoamFieldCorrupt, AsciiListEndsEarly) {
    std::string t = test::foamHeader("volScalarField", "alpha", false) + "internalField nonuniform List<scalar>\n4\n(\n0.1\n0.2\n)\n;\n";
    expectFieldError("shortAscii", t, {":20:", "ends after 2 entries, expected 4"});
}

TEST(FoamFieldCorrupt, AsciiFileTruncated) {
    std::string t = test::foamHeader("volScalarField", "alpha", false) + "internalField nonuniform List<scalar>\n4\n(\n0.1\n0.2\n";
    expectFieldError("truncAscii", t, {"expected a number", "entry 2 of 4", "end of file"});
}

TEST(FoamFieldCorrupt, BadNumber) {
    std::string t = test::foamHeader("volScalarField", "alpha", false) + "internalField nonuniform List<scalar>\n2\n(\n0.1\n0.x2\n)\n;\n";
    expectFieldError("badNumber", t, {":19:", "expected a number (entry 1 of 2 in internalField), got '0.x2'"});
}

TEST(FoamFieldCorrupt, WrongClass) {
    expectFieldError("wrongClass", test::scalarFieldText({1}, false), {"class 'volScalarField': expected volVectorField"}, true);
}

TEST(FoamFieldCorrupt, NoInternalField) {
    expectFieldError("noInternal", test::foamHeader("volScalarField", "alpha", false) + "dimensions [0 0 0 0 0 0 0];\n",
                     {"no 'internalField' entry"});
}

TEST(FoamFieldCorrupt, NoHeader) {
    expectFieldError("noHeader", "internalField uniform 1;\n", {":1:", "expected the 'FoamFile' header"});
}

TEST(FoamFieldCorrupt, CountDiffersFromMesh) {
    auto f = readFoamScalarField(test::writeFile("foam/count/alpha", test::scalarFieldText({1, 2, 3}, false)));
    try {
        f.forCells(4, "foam/count/alpha");
        FAIL();
    } catch (const AnalysisError& e) {
        EXPECT_THAT(e.what(), HasSubstr("internalField has 3 values, the mesh has 4 cells"));
    }
}

TEST(FoamMeshCorrupt, FaceUsesAMissingPoint) {
    const std::string dir = test::writeBoxMesh("meshBad", 2, 2, 0.2, 0.2, 0.01, false);
    test::writeFile("meshBad/constant/polyMesh/faces", test::foamHeader("faceList", "faces", false) + "1\n(\n4(0 1 2 999)\n)\n");
    try {
        readFoamMesh(dir);
        FAIL();
    } catch (const AnalysisError& e) {
        EXPECT_THAT(e.what(), HasSubstr("faces: face 0 uses point 999"));
    }
}

TEST(FoamFieldCorrupt, EveryTruncationIsACleanError) {
    for (bool binary : {false, true}) {
        const std::string full = test::scalarFieldText({0.4, 0.5, 0.6, 0.7}, binary);
        // Up to the ';' closing internalField (")\n;\n\nboundaryField"); boundaryField is not read.
        const std::size_t end = full.find("boundaryField") - 2;
        for (std::size_t n = 0; n < end; ++n) {
            const std::string path = test::writeFile("foam/cut", full.substr(0, n));
            try {
                readFoamScalarField(path);
                ADD_FAILURE() << "no error for a cut at byte " << n << (binary ? " (binary)" : " (ascii)");
            } catch (const AnalysisError&) {
            } catch (const std::exception& e) {
                ADD_FAILURE() << "cut at byte " << n << ": " << e.what();
            }
        }
    }
}
