#pragma once
// Readers for OpenFOAM time-directory fields and the polyMesh, enough for the pseudo-2D analysis.
//
// Fields: volScalarField and volVectorField, `format ascii;` or `format binary;`; the internalField
// either `uniform <value>` or `nonuniform List<scalar|vector> N ( ... )` (ASCII values, or in binary
// files the raw block of N (or 3N) little-endian doubles between '(' and ')'; `N{value}` is accepted
// too). Only 64-bit scalars (arch "...;scalar=64"). boundaryField is not read.
//
// Mesh: constant/polyMesh points, faces, owner, neighbour, ASCII or binary (faceCompactList);
// labels 32 or 64 bit. Cell centres are the mean of the cell's face centres (exact for boxes).
//
// Restriction (documented in docs/analysis.md): the 2D analysis needs a rectilinear, one-cell-deep
// mesh (blockMesh boxes, simple grading allowed): every cell is an axis-aligned box and the cells form
// an nx x ny tensor grid in the plane. Anything else is rejected with a message.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace denseBed::analysis::readers {

struct FoamScalarField {
    std::string name;                 // FoamFile object
    bool uniform = false;             // internalField uniform: values has one entry
    std::vector<double> values;
    // Values for n cells (expands a uniform field; checks the count otherwise).
    std::vector<double> forCells(std::size_t nCells, const std::string& path) const;
};

struct FoamVectorField {
    std::string name;
    bool uniform = false;
    std::vector<std::array<double, 3>> values;
    std::vector<std::array<double, 3>> forCells(std::size_t nCells, const std::string& path) const;
};

// Throw AnalysisError naming the file and the line (ASCII) or byte offset (binary) on any problem.
FoamScalarField readFoamScalarField(const std::string& path);
FoamVectorField readFoamVectorField(const std::string& path);

struct FoamMesh {
    std::vector<std::array<double, 3>> points;
    std::vector<std::vector<long long>> faces;
    std::vector<long long> owner, neighbour;
    std::size_t nCells() const;
    // Mean of the face centres of each cell (face centre = mean of its points).
    std::vector<std::array<double, 3>> cellCentres() const;
};

// Reads <dir>/points, faces, owner, neighbour (dir = constant/polyMesh).
FoamMesh readFoamMesh(const std::string& polyMeshDir);

// A rectilinear 2D grid in the plane of a pseudo-2D bed: horizontal edges xEdges (nx + 1) and
// vertical edges yEdges (ny + 1), cells numbered i + nx*j (j = 0 at the bottom; blockMesh order).
struct Grid2D {
    std::vector<double> xEdges, yEdges;
    int nx() const { return static_cast<int>(xEdges.size()) - 1; }
    int ny() const { return static_cast<int>(yEdges.size()) - 1; }
    std::size_t size() const { return static_cast<std::size_t>(nx()) * static_cast<std::size_t>(ny()); }
    double xc(int i) const { return 0.5 * (xEdges[i] + xEdges[i + 1]); }
    double yc(int j) const { return 0.5 * (yEdges[j] + yEdges[j + 1]); }
    double dx(int i) const { return xEdges[i + 1] - xEdges[i]; }
    double dy(int j) const { return yEdges[j + 1] - yEdges[j]; }
    static Grid2D uniform(int nx, int ny, double x0, double x1, double y0, double y1);
};

// The 2D grid of a one-cell-deep rectilinear mesh and, for each grid cell, the mesh cell it is.
// horizontalAxis/verticalAxis: 0, 1, 2 for x, y, z; the third axis must be one cell deep.
struct MeshGrid2D {
    Grid2D grid;
    std::vector<std::size_t> meshCellOfGridCell;
    // Field values in grid order.
    std::vector<double> toGrid(const std::vector<double>& cellValues) const;
    std::vector<std::array<double, 3>> toGrid(const std::vector<std::array<double, 3>>& cellValues) const;
};
MeshGrid2D pseudo2DGrid(const FoamMesh& mesh, int horizontalAxis, int verticalAxis, const std::string& meshDir);

// Time of an OpenFOAM time directory from a field path ".../0.125/alpha.air" -> 0.125; throws when
// the parent directory name is not a number.
double foamTimeOfField(const std::string& fieldPath);

}  // namespace denseBed::analysis::readers
