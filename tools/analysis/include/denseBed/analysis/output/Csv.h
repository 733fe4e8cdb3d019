#pragma once
// CSV time series: a header line, then one row per snapshot; numbers with 10 significant digits.
#include <fstream>
#include <string>
#include <vector>

namespace denseBed::analysis::output {

class CsvWriter {
public:
    // Throws AnalysisError when the file cannot be written.
    CsvWriter(const std::string& path, const std::vector<std::string>& header);
    void row(const std::vector<double>& values);
    void row(const std::vector<std::string>& cells);

private:
    std::string path_;
    std::ofstream out_;
    std::size_t columns_;
};

// Reads a numeric CSV (or blank-separated) table with a header line: the column names and the columns.
struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> columns;
    // Column by name or 0-based index given as text; throws AnalysisError listing the names.
    const std::vector<double>& column(const std::string& nameOrIndex) const;
};
CsvTable readCsv(const std::string& path);

}  // namespace denseBed::analysis::output
