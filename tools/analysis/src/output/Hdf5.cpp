#include "denseBed/analysis/output/Hdf5.h"

#include <hdf5.h>
#include <sys/stat.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "denseBed/analysis/AnalysisError.h"

namespace denseBed::analysis::output {

namespace {

// HDF5 prints its error stack by default; the toolkit reports one message of its own instead.
void quietHdf5() {
    static const bool done = [] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
    (void)done;
}

// Closes an HDF5 handle with the matching call at scope exit.
class Handle {
public:
    Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    ~Handle() {
        if (id_ >= 0) close_(id_);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    operator hid_t() const { return id_; }
    bool ok() const { return id_ >= 0; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

void check(bool ok, const std::string& path, const std::string& what) {
    if (!ok) throw AnalysisError(path + ": HDF5: cannot " + what);
}

// '/' separates HDF5 path components: a column such as theta[m2/s2] is stored as theta[m2_s2].
std::string datasetName(const std::string& column) {
    std::string n = column.empty() ? std::string("unnamed") : column;
    for (char& c : n)
        if (c == '/') c = '_';
    if (n == "." ) n = "_";
    return n;
}

bool parseNumber(const std::string& s, double& v) {
    if (s.empty()) return false;
    if (s == "nan" || s == "NaN") {
        v = std::nan("");
        return true;
    }
    char* end = nullptr;
    errno = 0;
    v = std::strtod(s.c_str(), &end);
    return end && *end == '\0' && errno == 0;
}

void writeDoubles(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                  const std::string& path) {
    Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
    check(space.ok(), path, "create a dataspace for " + name);
    Handle ds(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    check(ds.ok(), path, "create dataset " + name);
    hsize_t n = 1;
    for (hsize_t d : dims) n *= d;
    if (n > 0) check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0, path, "write dataset " + name);
}

void writeStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values, bool attribute,
                  const std::string& path) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    hsize_t n = values.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    std::vector<const char*> ptr;
    for (const auto& v : values) ptr.push_back(v.c_str());
    if (attribute) {
        Handle a(H5Acreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        check(a.ok() && (n == 0 || H5Awrite(a, type, ptr.data()) >= 0), path, "write attribute " + name);
    } else {
        Handle ds(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        check(ds.ok() && (n == 0 || H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptr.data()) >= 0), path,
              "write dataset " + name);
    }
}

void writeScalarAttribute(hid_t parent, const std::string& name, double v, const std::string& path) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(parent, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    check(a.ok() && H5Awrite(a, H5T_NATIVE_DOUBLE, &v) >= 0, path, "write attribute " + name);
}

// Opens a file for reading with a message that says what is wrong with it.
hid_t openForReading(const std::string& path) {
    quietHdf5();
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw AnalysisError(path + ": cannot open the file");
    const htri_t is = H5Fis_hdf5(path.c_str());
    if (is <= 0) throw AnalysisError(path + ": not an HDF5 file (no HDF5 signature), expected a denseBed analyse --h5 file");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) throw AnalysisError(path + ": HDF5 file is corrupt or truncated (the library cannot open it)");
    return f;
}

std::vector<std::string> readStringAttribute(hid_t parent, const std::string& name, const std::string& path,
                                             const std::string& where) {
    if (H5Aexists(parent, name.c_str()) <= 0)
        throw AnalysisError(path + ": " + where + " has no attribute '" + name + "' (not a denseBed series file?)");
    Handle a(H5Aopen(parent, name.c_str(), H5P_DEFAULT), H5Aclose);
    Handle space(H5Aget_space(a), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);  // as written; HDF5 does not convert between character sets
    std::vector<char*> raw(static_cast<std::size_t>(n > 0 ? n : 0), nullptr);
    if (n > 0 && H5Aread(a, type, raw.data()) < 0) throw AnalysisError(path + ": cannot read attribute " + where + "@" + name);
    std::vector<std::string> out;
    for (char* s : raw) out.emplace_back(s ? s : "");
    if (n > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
    return out;
}

// A double dataset of any rank, with its dimensions.
std::vector<double> readDoubles(hid_t parent, const std::string& name, const std::string& path, std::vector<hsize_t>* dims = nullptr) {
    if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) <= 0) throw AnalysisError(path + ": dataset '" + name + "' is missing");
    Handle ds(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose);
    check(ds.ok(), path, "open dataset " + name);
    Handle type(H5Dget_type(ds), H5Tclose);
    if (H5Tget_class(type) != H5T_FLOAT && H5Tget_class(type) != H5T_INTEGER)
        throw AnalysisError(path + ": dataset '" + name + "' is not numeric");
    Handle space(H5Dget_space(ds), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> d(static_cast<std::size_t>(rank > 0 ? rank : 0));
    if (rank > 0) H5Sget_simple_extent_dims(space, d.data(), nullptr);
    if (dims) *dims = d;
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    std::vector<double> v(static_cast<std::size_t>(n));
    if (n > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
        throw AnalysisError(path + ": dataset '" + name + "' cannot be read (corrupt or truncated file)");
    return v;
}

// Writes through `fill(file)` into path.tmp, then renames it over path.
template <class Fill>
void writeAtomically(const std::string& path, Fill fill) {
    quietHdf5();
    const std::string tmp = path + ".tmp";
    {
        Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
        if (!f.ok()) throw AnalysisError(path + ": cannot create the HDF5 file (is the directory writable?)");
        fill(static_cast<hid_t>(f));
        check(H5Fflush(f, H5F_SCOPE_GLOBAL) >= 0, path, "flush");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        throw AnalysisError(path + ": cannot rename " + tmp + " to it: " + std::strerror(errno));
}

std::string xmlEscape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}

// Shortest text that reads back as the same double (time values in XDMF).
std::string exact(double v) {
    char b[32];
    const auto r = std::to_chars(b, b + sizeof b, v);
    return std::string(b, r.ptr);
}

std::string baseName(const std::string& p) {
    const auto s = p.find_last_of('/');
    return s == std::string::npos ? p : p.substr(s + 1);
}

}  // namespace

// ---------------------------------------------------------------------------------------------- series

Hdf5SeriesWriter::Hdf5SeriesWriter(std::string path, std::vector<std::string> header)
    : path_(std::move(path)), header_(std::move(header)), columns_(header_.size()) {
    write();  // an empty series at once: an unwritable place fails before any work is done
}

void Hdf5SeriesWriter::row(const std::vector<std::string>& cells) { rows({cells}); }

void Hdf5SeriesWriter::rows(const std::vector<std::vector<std::string>>& table) {
    for (const auto& cells : table) {
        if (cells.size() != header_.size())
            throw AnalysisError(path_ + ": a row of " + std::to_string(cells.size()) + " cells for " + std::to_string(header_.size()) +
                                " columns");
        for (std::size_t c = 0; c < cells.size(); ++c) columns_[c].push_back(cells[c]);
        ++rows_;
    }
    write();
}

void Hdf5SeriesWriter::write() const {
    writeAtomically(path_, [&](hid_t file) {
        Handle g(H5Gcreate2(file, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        check(g.ok(), path_, "create group /series");
        writeStrings(g, "columns", header_, true, path_);
        for (std::size_t c = 0; c < header_.size(); ++c) {
            std::vector<double> v(columns_[c].size());
            bool numeric = true;
            for (std::size_t r = 0; r < v.size() && numeric; ++r) numeric = parseNumber(columns_[c][r], v[r]);
            if (numeric) writeDoubles(g, datasetName(header_[c]), {static_cast<hsize_t>(v.size())}, v.data(), path_);
            else writeStrings(g, datasetName(header_[c]), columns_[c], false, path_);
        }
    });
}

Hdf5Series readHdf5Series(const std::string& path) {
    Handle f(openForReading(path), H5Fclose);
    if (H5Lexists(f, "series", H5P_DEFAULT) <= 0) throw AnalysisError(path + ": no group /series (not a denseBed series file)");
    Handle g(H5Gopen2(f, "series", H5P_DEFAULT), H5Gclose);
    check(g.ok(), path, "open /series");
    Hdf5Series s;
    std::size_t length = 0;
    for (const std::string& name : readStringAttribute(g, "columns", path, "/series")) {
        const std::string ds = datasetName(name);
        if (H5Lexists(g, ds.c_str(), H5P_DEFAULT) <= 0) throw AnalysisError(path + ": column '" + name + "' has no dataset /series/" + ds);
        Handle d(H5Dopen2(g, ds.c_str(), H5P_DEFAULT), H5Dclose);
        Handle type(H5Dget_type(d), H5Tclose);
        if (H5Tget_class(type) == H5T_STRING) continue;
        auto v = readDoubles(g, ds, path);
        if (!s.columns.empty() && v.size() != length)
            throw AnalysisError(path + ": column '" + name + "' has " + std::to_string(v.size()) + " rows, expected " + std::to_string(length));
        length = v.size();
        s.header.push_back(name);
        s.columns.push_back(std::move(v));
    }
    if (s.columns.empty()) throw AnalysisError(path + ": /series has no numeric column");
    return s;
}

// ---------------------------------------------------------------------------------------------- fields

std::size_t RectilinearGrid::cells() const {
    if (x.size() < 2 || y.size() < 2 || z.size() < 2) return 0;
    return (x.size() - 1) * (y.size() - 1) * (z.size() - 1);
}

Hdf5FieldSeriesWriter::Hdf5FieldSeriesWriter(std::string stem) : stem_(std::move(stem)) {
    const std::string dir = stem_ + ".fields";
    if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
        throw AnalysisError(dir + ": cannot create the directory of the snapshot files: " + std::strerror(errno));
}

void Hdf5FieldSeriesWriter::snapshot(double time, const RectilinearGrid& grid,
                                     const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
    const std::size_t n = grid.cells();
    if (n == 0) throw AnalysisError(stem_ + ".xmf: a snapshot grid needs at least 2 nodes per axis");
    for (const auto& [name, v] : fields)
        if (v.size() != n)
            throw AnalysisError(stem_ + ".xmf: field '" + name + "' has " + std::to_string(v.size()) + " values for " + std::to_string(n) + " cells");
    char number[32];
    std::snprintf(number, sizeof number, "%06zu.h5", written_.size());
    const std::string rel = baseName(stem_) + ".fields/" + number;
    const std::string file = stem_ + ".fields/" + number;
    const std::array<std::size_t, 3> cells{grid.x.size() - 1, grid.y.size() - 1, grid.z.size() - 1};
    writeAtomically(file, [&](hid_t f) {
        Handle g(H5Gcreate2(f, "grid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        writeDoubles(g, "x", {grid.x.size()}, grid.x.data(), file);
        writeDoubles(g, "y", {grid.y.size()}, grid.y.data(), file);
        writeDoubles(g, "z", {grid.z.size()}, grid.z.data(), file);
        Handle fg(H5Gcreate2(f, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        writeScalarAttribute(fg, "time", time, file);
        std::vector<std::string> names;
        for (const auto& fld : fields) names.push_back(fld.first);
        writeStrings(fg, "names", names, true, file);
        for (const auto& [name, v] : fields) writeDoubles(fg, datasetName(name), {cells[2], cells[1], cells[0]}, v.data(), file);
    });
    Written w{time, rel, cells, {}};
    for (const auto& fld : fields) w.fields.push_back(fld.first);
    written_.push_back(std::move(w));
    writeXdmf();
}

void Hdf5FieldSeriesWriter::writeXdmf() const {
    std::ostringstream x;
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n <Domain>\n"
      << "  <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& w : written_) {
        const auto [nx, ny, nz] = w.cells;
        auto item = [&](const std::string& dims, const std::string& dataset) {
            return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + xmlEscape(w.file) + ":" +
                   xmlEscape(dataset) + "</DataItem>";
        };
        x << "   <Grid Name=\"t=" << exact(w.time) << "\" GridType=\"Uniform\">\n    <Time Value=\"" << exact(w.time) << "\"/>\n"
          << "    <Topology TopologyType=\"3DRectMesh\" Dimensions=\"" << nz + 1 << ' ' << ny + 1 << ' ' << nx + 1 << "\"/>\n"
          << "    <Geometry GeometryType=\"VXVYVZ\">\n"
          << "     " << item(std::to_string(nx + 1), "/grid/x") << "\n"
          << "     " << item(std::to_string(ny + 1), "/grid/y") << "\n"
          << "     " << item(std::to_string(nz + 1), "/grid/z") << "\n    </Geometry>\n";
        const std::string dims = std::to_string(nz) + ' ' + std::to_string(ny) + ' ' + std::to_string(nx);
        for (const auto& f : w.fields)
            x << "    <Attribute Name=\"" << xmlEscape(f) << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n     "
              << item(dims, "/fields/" + datasetName(f)) << "\n    </Attribute>\n";
        x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    const std::string path = xdmfPath(), tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << x.str();
        out.flush();
        if (!out) throw AnalysisError(path + ": cannot write the XDMF file");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw AnalysisError(path + ": cannot rename " + tmp + ": " + std::strerror(errno));
}

Hdf5FieldSnapshot readHdf5FieldSnapshot(const std::string& path) {
    Handle f(openForReading(path), H5Fclose);
    for (const char* g : {"grid", "fields"})
        if (H5Lexists(f, g, H5P_DEFAULT) <= 0) throw AnalysisError(path + ": no group /" + std::string(g) + " (not a denseBed snapshot file)");
    Hdf5FieldSnapshot s;
    {
        Handle g(H5Gopen2(f, "grid", H5P_DEFAULT), H5Gclose);
        s.grid.x = readDoubles(g, "x", path);
        s.grid.y = readDoubles(g, "y", path);
        s.grid.z = readDoubles(g, "z", path);
    }
    Handle g(H5Gopen2(f, "fields", H5P_DEFAULT), H5Gclose);
    if (H5Aexists(g, "time") <= 0) throw AnalysisError(path + ": /fields has no attribute 'time'");
    {
        Handle a(H5Aopen(g, "time", H5P_DEFAULT), H5Aclose);
        check(H5Aread(a, H5T_NATIVE_DOUBLE, &s.time) >= 0, path, "read /fields@time");
    }
    const std::size_t n = s.grid.cells();
    for (const std::string& name : readStringAttribute(g, "names", path, "/fields")) {
        std::vector<hsize_t> dims;
        auto v = readDoubles(g, datasetName(name), path, &dims);
        if (v.size() != n)
            throw AnalysisError(path + ": field '" + name + "' has " + std::to_string(v.size()) + " values, the grid " + std::to_string(n) + " cells");
        s.fields.emplace_back(name, std::move(v));
    }
    return s;
}

}  // namespace denseBed::analysis::output
