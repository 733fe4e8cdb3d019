#include "denseBed/analysis/output/Csv.h"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "denseBed/analysis/AnalysisError.h"

namespace denseBed::analysis::output {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : path_(path), out_(path), columns_(header.size()) {
    if (!out_) throwInputError(path, 0, "cannot write the CSV file");
    row(header);
}

void CsvWriter::row(const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out_ << (i ? "," : "") << cells[i];
    out_ << '\n';
    if (!out_) throwInputError(path_, 0, "write failed");
}

void CsvWriter::row(const std::vector<double>& values) {
    std::vector<std::string> cells;
    char buf[32];
    for (double v : values) {
        std::snprintf(buf, sizeof buf, "%.10g", v);
        cells.emplace_back(buf);
    }
    row(cells);
}

const std::vector<double>& CsvTable::column(const std::string& key) const {
    for (std::size_t c = 0; c < header.size(); ++c)
        if (header[c] == key) return columns[c];
    std::size_t idx = 0;
    auto r = std::from_chars(key.data(), key.data() + key.size(), idx);
    if (!key.empty() && r.ec == std::errc() && r.ptr == key.data() + key.size() && idx < columns.size()) return columns[idx];
    std::string names;
    for (std::size_t c = 0; c < header.size(); ++c) names += (c ? ", " : "") + header[c];
    throw AnalysisError("no column '" + key + "' (columns: " + names + ")");
}

CsvTable readCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throwInputError(path, 0, "cannot open the CSV file");
    CsvTable t;
    std::string line;
    long n = 0;
    auto split = [](std::string s) {
        for (char& ch : s)
            if (ch == ',' || ch == '\t' || ch == ';') ch = ' ';
        std::stringstream ss(s);
        std::vector<std::string> f;
        std::string w;
        while (ss >> w) f.push_back(w);
        return f;
    };
    while (std::getline(in, line)) {
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        auto f = split(line);
        if (f.empty()) continue;
        if (t.header.empty()) {
            t.header = f;
            t.columns.assign(f.size(), {});
            continue;
        }
        if (f.size() != t.header.size())
            throwInputError(path, n, "row has " + std::to_string(f.size()) + " fields, the header has " + std::to_string(t.header.size()));
        for (std::size_t c = 0; c < f.size(); ++c) {
            double v = 0.0;
            auto r = std::from_chars(f[c].data(), f[c].data() + f[c].size(), v);
            if (r.ec != std::errc() || r.ptr != f[c].data() + f[c].size())
                throwInputError(path, n, "column '" + t.header[c] + "': expected a number, got '" + f[c] + "'");
            t.columns[c].push_back(v);
        }
    }
    if (t.header.empty()) throwInputError(path, 0, "empty CSV file (expected a header line)");
    return t;
}

}  // namespace denseBed::analysis::output
