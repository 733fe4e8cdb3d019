#pragma once
// HDF5 output of the analysis toolkit (docs/analysis.md "Outputs"), through the HDF5 C library:
//  * a series file: one dataset per table column under /series (double, or strings for text columns),
//    the column order in the attribute /series@columns;
//  * snapshot fields on a rectilinear grid: one HDF5 file per snapshot, with an XDMF sidecar that
//    ParaView opens as a time series of cell fields.
// Integrity (issue #10 item 4): every file is written under a temporary name and renamed, after each
// record, so a run killed at any moment leaves every earlier record readable.
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace denseBed::analysis::output {

// The table of a command as an HDF5 series, rewritten after every row (the series are small: a row per
// snapshot). A column whose cells all parse as numbers is stored as doubles, otherwise as strings.
class Hdf5SeriesWriter {
public:
    // Throws AnalysisError when the directory of `path` is not writable.
    Hdf5SeriesWriter(std::string path, std::vector<std::string> header);
    void row(const std::vector<std::string>& cells);
    // Many rows, one rewrite (a table that is complete at once, e.g. a spectrum).
    void rows(const std::vector<std::vector<std::string>>& table);
    std::size_t rowCount() const { return rows_; }

private:
    void write() const;
    std::string path_;
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> columns_;
    std::size_t rows_ = 0;
};

// The numeric columns of a series file (text columns are skipped), in the file's column order.
struct Hdf5Series {
    std::vector<std::string> header;
    std::vector<std::vector<double>> columns;
};
// Throws AnalysisError naming the file and what is missing for truncated, corrupt or foreign files.
Hdf5Series readHdf5Series(const std::string& path);

// A rectilinear grid of nx x ny x nz cells given by its node coordinates (pseudo-2D beds: nz = 1).
struct RectilinearGrid {
    std::vector<double> x, y, z;  // node coordinates, sizes nx+1, ny+1, nz+1, increasing [m]
    std::size_t cells() const;
};

// Cell fields of successive snapshots: <stem>.fields/<k>.h5 per snapshot (/grid/x|y|z node coordinates,
// /fields/<name> as nz x ny x nx doubles, the time in the attribute /fields@time), and <stem>.xmf: an
// XDMF 2 temporal collection of 3DRectMesh grids referring to those files (ParaView: File > Open).
class Hdf5FieldSeriesWriter {
public:
    explicit Hdf5FieldSeriesWriter(std::string stem);
    // Fields in cell order i + nx*(j + ny*k); each must have grid.cells() values.
    void snapshot(double time, const RectilinearGrid& grid,
                  const std::vector<std::pair<std::string, std::vector<double>>>& fields);
    std::size_t snapshots() const { return written_.size(); }
    std::string xdmfPath() const { return stem_ + ".xmf"; }

private:
    struct Written {
        double time;
        std::string file;  // relative to the directory of the .xmf
        std::array<std::size_t, 3> cells;
        std::vector<std::string> fields;
    };
    void writeXdmf() const;
    std::string stem_;
    std::vector<Written> written_;
};

// One snapshot file of Hdf5FieldSeriesWriter, read back (tests, and users checking a run).
struct Hdf5FieldSnapshot {
    double time = 0.0;
    RectilinearGrid grid;
    std::vector<std::pair<std::string, std::vector<double>>> fields;
};
Hdf5FieldSnapshot readHdf5FieldSnapshot(const std::string& path);

}  // namespace denseBed::analysis::output
