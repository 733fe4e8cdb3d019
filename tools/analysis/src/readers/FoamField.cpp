#include "denseBed/analysis/readers/FoamField.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "denseBed/analysis/AnalysisError.h"

namespace denseBed::analysis::readers {

namespace {

enum class ListKind { Scalar, Vector, Label, Face };

const char* kindName(ListKind k) {
    switch (k) {
        case ListKind::Scalar: return "scalar";
        case ListKind::Vector: return "vector";
        case ListKind::Label: return "label";
        case ListKind::Face: return "face";
    }
    return "?";
}

// A minimal tokenizer for OpenFOAM dictionary files (header, entries, lists), binary-block aware.
class FoamParser {
public:
    explicit FoamParser(const std::string& path) : path_(path) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throwInputError(path, 0, "cannot open the OpenFOAM file (" + std::string(std::strerror(errno)) + ")");
        std::ostringstream ss;
        ss << in.rdbuf();
        text_ = ss.str();
    }

    [[noreturn]] void fail(const std::string& what) const { throwInputError(path_, lineAt(pos_), what); }

    long lineAt(std::size_t p) const {
        return 1 + static_cast<long>(std::count(text_.begin(), text_.begin() + static_cast<long>(std::min(p, text_.size())), '\n'));
    }

    void skipWs() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                ++pos_;
            } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
            } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
                std::size_t e = text_.find("*/", pos_ + 2);
                if (e == std::string::npos) fail("unterminated /* comment");
                pos_ = e + 2;
            } else {
                break;
            }
        }
    }

    bool atEnd() {
        skipWs();
        return pos_ >= text_.size();
    }

    char peek() {
        skipWs();
        return pos_ < text_.size() ? text_[pos_] : '\0';
    }

    static bool isPunct(char c) { return c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']'; }

    // A word, a quoted string, or one punctuation character; empty at end of file.
    std::string token() {
        skipWs();
        if (pos_ >= text_.size()) return {};
        char c = text_[pos_];
        if (isPunct(c)) {
            ++pos_;
            return std::string(1, c);
        }
        if (c == '"') {
            std::size_t e = text_.find('"', pos_ + 1);
            if (e == std::string::npos) fail("unterminated string");
            std::string s = text_.substr(pos_ + 1, e - pos_ - 1);
            pos_ = e + 1;
            return s;
        }
        std::size_t b = pos_;
        while (pos_ < text_.size()) {
            char d = text_[pos_];
            if (d == ' ' || d == '\t' || d == '\n' || d == '\r' || isPunct(d)) break;
            // "List<scalar>" is one word; a '(' directly after a number ("100(") ends it (handled above).
            ++pos_;
        }
        return text_.substr(b, pos_ - b);
    }

    void expect(char c, const std::string& context) {
        std::string t = token();
        if (t.size() != 1 || t[0] != c)
            fail("expected '" + std::string(1, c) + "' " + context + ", got " + (t.empty() ? "end of file" : "'" + t + "'"));
    }

    double number(const std::string& context) {
        std::string t = token();
        double v = 0.0;
        auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
            fail("expected a number " + context + ", got " + (t.empty() ? "end of file" : "'" + t.substr(0, 40) + "'"));
        // OpenFOAM writes nan/inf for a diverged field: never let them into the analysis.
        if (!std::isfinite(v)) fail("expected a finite number " + context + ", got '" + t.substr(0, 40) + "'");
        return v;
    }

    long long integer(const std::string& context) {
        std::string t = token();
        long long v = 0;
        auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
            fail("expected an integer " + context + ", got " + (t.empty() ? "end of file" : "'" + t.substr(0, 40) + "'"));
        return v;
    }

    // FoamFile { ... } into header_.
    void readHeader() {
        std::string t = token();
        if (t != "FoamFile") {
            bool binary = false;
            std::string shown;
            for (unsigned char c : t.substr(0, 40)) {
                if (c < 0x20 || c >= 0x7f) {
                    binary = true;
                    char hex[5];
                    std::snprintf(hex, sizeof hex, "\\x%02x", c);
                    shown += hex;
                } else {
                    shown += static_cast<char>(c);
                }
            }
            fail("expected the 'FoamFile' header, got " + (t.empty() ? "end of file" : "'" + shown + "'") +
                 (binary ? " (binary data: not an OpenFOAM field file, e.g. HDF5)" : ""));
        }
        expect('{', "after FoamFile");
        for (;;) {
            std::string key = token();
            if (key.empty()) fail("FoamFile header not closed by '}'");
            if (key == "}") break;
            std::string value;
            for (;;) {
                std::string v = token();
                if (v.empty()) fail("FoamFile entry '" + key + "' not closed by ';'");
                if (v == ";") break;
                if (!value.empty()) value += ' ';
                value += v;
            }
            header_[key] = value;
        }
        const std::string format = headerValue("format", "ascii");
        if (format == "binary") binary_ = true;
        else if (format != "ascii") fail("FoamFile format '" + format + "': expected ascii or binary");
        const std::string arch = headerValue("arch", "");
        if (arch.find("scalar=32") != std::string::npos) fail("arch '" + arch + "': only 64-bit scalars (scalar=64) are supported");
        if (arch.find("label=64") != std::string::npos) labelBytes_ = 8;
    }

    std::string headerValue(const std::string& key, const std::string& fallback) const {
        auto it = header_.find(key);
        return it == header_.end() ? fallback : it->second;
    }

    // Skips one dictionary entry after its keyword: "... ;" or "{ ... }".
    void skipEntry(const std::string& keyword) {
        if (peek() == '{') {
            skipBlock(keyword);
            return;
        }
        for (;;) {
            std::string t = token();
            if (t.empty()) fail("entry '" + keyword + "' not closed by ';'");
            if (t == ";") return;
            if (t == "{") {
                --pos_;
                skipBlock(keyword);
            }
        }
    }

    void skipBlock(const std::string& keyword) {
        expect('{', "opening " + keyword);
        int depth = 1;
        while (depth > 0) {
            std::string t = token();
            if (t.empty()) fail("'" + keyword + "' block not closed by '}'");
            if (t == "{") ++depth;
            if (t == "}") --depth;
        }
    }

    // Positions the parser after the keyword of the top-level entry `keyword`.
    void findEntry(const std::string& keyword) {
        for (;;) {
            std::string t = token();
            if (t.empty()) fail("no '" + keyword + "' entry in the file");
            if (t == keyword) return;
            skipEntry(t);
        }
    }

    // "(x y z)"
    std::array<double, 3> asciiVector(const std::string& context) {
        expect('(', "opening a vector " + context);
        std::array<double, 3> v{};
        for (int c = 0; c < 3; ++c) v[c] = number("(vector component " + std::to_string(c) + ") " + context);
        expect(')', "closing a vector (3 components) " + context);
        return v;
    }

    // After the count: the list body "( ... )" or "{value}". Values appended to out (doubles; labels
    // and face sizes as doubles are exact up to 2^53). Faces: out gets "n, v0..vn-1" per face.
    void listBody(ListKind kind, std::size_t n, std::vector<double>& out, const std::string& what) {
        const std::size_t width = kind == ListKind::Vector ? 3 : 1;
        char open = peek();
        if (open == '{') {
            ++pos_;
            if (kind == ListKind::Vector) {
                auto v = asciiVector("in the uniform list of " + what);
                for (std::size_t i = 0; i < n; ++i) out.insert(out.end(), v.begin(), v.end());
            } else {
                double v = number("in the uniform list of " + what);
                out.insert(out.end(), n, v);
            }
            expect('}', "closing the uniform list of " + what);
            return;
        }
        expect('(', "opening the list of " + std::to_string(n) + " " + kindName(kind) + "s of " + what);
        if (binary_ && kind != ListKind::Face) {
            const std::size_t elem = kind == ListKind::Label ? labelBytes_ : 8;
            const std::size_t bytes = n * width * elem;
            const std::size_t start = pos_;
            if (text_.size() - pos_ < bytes + 1)
                throwInputError(path_, lineAt(start),
                                "binary list of " + what + " truncated: expected " + std::to_string(n) + " " + kindName(kind) +
                                    "s (" + std::to_string(bytes) + " bytes) after '(' at byte " + std::to_string(start) +
                                    ", the file has " + std::to_string(text_.size() - pos_) + " bytes left");
            const char* p = text_.data() + pos_;
            out.reserve(out.size() + n * width);
            for (std::size_t i = 0; i < n * width; ++i) {
                if (elem == 8 && kind != ListKind::Label) {
                    double v;
                    std::memcpy(&v, p + i * 8, 8);
                    if (!std::isfinite(v))
                        throwInputError(path_, lineAt(start),
                                        "binary list of " + what + ": value " + std::to_string(i / width) + " of " +
                                            std::to_string(n) + " is " + (std::isnan(v) ? "nan" : "inf") +
                                            ", expected a finite number (a diverged run, or a corrupt file)");
                    out.push_back(v);
                } else if (elem == 8) {
                    std::int64_t v;
                    std::memcpy(&v, p + i * 8, 8);
                    out.push_back(static_cast<double>(v));
                } else {
                    std::int32_t v;
                    std::memcpy(&v, p + i * 4, 4);
                    out.push_back(static_cast<double>(v));
                }
            }
            pos_ += bytes;
            if (text_[pos_] != ')')
                throwInputError(path_, lineAt(pos_),
                                "binary list of " + what + ": expected ')' after " + std::to_string(bytes) + " bytes of data (byte " +
                                    std::to_string(pos_) + "), got another byte: count and data disagree or the file is corrupt");
            ++pos_;
            return;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::string at = "(entry " + std::to_string(i) + " of " + std::to_string(n) + " in " + what + ")";
            if (peek() == ')') fail("list of " + what + " ends after " + std::to_string(i) + " entries, expected " + std::to_string(n));
            switch (kind) {
                case ListKind::Scalar: out.push_back(number(at)); break;
                case ListKind::Label: out.push_back(static_cast<double>(integer(at))); break;
                case ListKind::Vector: {
                    auto v = asciiVector(at);
                    out.insert(out.end(), v.begin(), v.end());
                    break;
                }
                case ListKind::Face: {
                    long long m = integer("(face size) " + at);
                    if (m < 3) fail("face with " + std::to_string(m) + " points " + at + ", expected >= 3");
                    out.push_back(static_cast<double>(m));
                    expect('(', "opening a face " + at);
                    for (long long k = 0; k < m; ++k) out.push_back(static_cast<double>(integer("(face point) " + at)));
                    expect(')', "closing a face of " + std::to_string(m) + " points " + at);
                    break;
                }
            }
        }
        expect(')', "closing the list of " + std::to_string(n) + " entries of " + what);
    }

    std::size_t count(const std::string& what) {
        long long n = integer("(the number of entries of " + what + ")");
        if (n < 0) fail("negative list size " + std::to_string(n) + " for " + what);
        return static_cast<std::size_t>(n);
    }

    bool binary() const { return binary_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::string text_;
    std::size_t pos_ = 0;
    std::map<std::string, std::string> header_;
    bool binary_ = false;
    std::size_t labelBytes_ = 4;
};

// internalField of a vol field into values (width 1 or 3); returns true when uniform.
bool readInternalField(FoamParser& p, bool vector, std::vector<double>& values, std::string& name) {
    p.readHeader();
    const std::string cls = p.headerValue("class", "");
    const std::string want = vector ? "volVectorField" : "volScalarField";
    if (cls != want) p.fail("FoamFile class '" + cls + "': expected " + want);
    name = p.headerValue("object", "");
    p.findEntry("internalField");
    std::string kind = p.token();
    if (kind == "uniform") {
        if (vector) {
            auto v = p.asciiVector("(uniform internalField)");
            values.assign(v.begin(), v.end());
        } else {
            values.assign(1, p.number("(uniform internalField value)"));
        }
        p.expect(';', "after the uniform internalField");
        return true;
    }
    if (kind != "nonuniform") p.fail("internalField: expected 'uniform' or 'nonuniform', got '" + kind + "'");
    std::string list = p.token();
    const std::string wantList = vector ? "List<vector>" : "List<scalar>";
    if (list != wantList) p.fail("internalField: expected '" + wantList + "', got '" + list + "'");
    std::size_t n = p.count("internalField");
    values.clear();
    p.listBody(vector ? ListKind::Vector : ListKind::Scalar, n, values, "internalField");
    p.expect(';', "after the internalField list");
    return false;
}

std::vector<double> readMeshList(const std::string& path, ListKind kind, const char* what) {
    FoamParser p(path);
    p.readHeader();
    std::vector<double> out;
    if (kind == ListKind::Face && p.binary()) {
        // faceCompactList: offsets (nFaces + 1) then the flat point labels.
        std::size_t nOff = p.count("face offsets");
        std::vector<double> offsets;
        p.listBody(ListKind::Label, nOff, offsets, "face offsets");
        std::size_t nFlat = p.count("face point labels");
        std::vector<double> flat;
        p.listBody(ListKind::Label, nFlat, flat, "face point labels");
        if (nOff == 0 || static_cast<std::size_t>(offsets.back()) != nFlat)
            p.fail("faceCompactList: last offset and number of point labels disagree");
        for (std::size_t f = 0; f + 1 < nOff; ++f) {
            auto b = static_cast<std::size_t>(offsets[f]), e = static_cast<std::size_t>(offsets[f + 1]);
            if (e < b + 3 || e > nFlat) p.fail("faceCompactList: face " + std::to_string(f) + " has bad offsets");
            out.push_back(static_cast<double>(e - b));
            out.insert(out.end(), flat.begin() + static_cast<long>(b), flat.begin() + static_cast<long>(e));
        }
        return out;
    }
    std::size_t n = p.count(what);
    p.listBody(kind, n, out, what);
    return out;
}

}  // namespace

std::vector<double> FoamScalarField::forCells(std::size_t nCells, const std::string& path) const {
    if (uniform) return std::vector<double>(nCells, values.at(0));
    if (values.size() != nCells)
        throwInputError(path, 0, "internalField has " + std::to_string(values.size()) + " values, the mesh has " +
                                     std::to_string(nCells) + " cells");
    return values;
}

std::vector<std::array<double, 3>> FoamVectorField::forCells(std::size_t nCells, const std::string& path) const {
    if (uniform) return std::vector<std::array<double, 3>>(nCells, values.at(0));
    if (values.size() != nCells)
        throwInputError(path, 0, "internalField has " + std::to_string(values.size()) + " vectors, the mesh has " +
                                     std::to_string(nCells) + " cells");
    return values;
}

FoamScalarField readFoamScalarField(const std::string& path) {
    FoamParser p(path);
    FoamScalarField f;
    f.uniform = readInternalField(p, false, f.values, f.name);
    return f;
}

FoamVectorField readFoamVectorField(const std::string& path) {
    FoamParser p(path);
    FoamVectorField f;
    std::vector<double> flat;
    f.uniform = readInternalField(p, true, flat, f.name);
    f.values.resize(flat.size() / 3);
    for (std::size_t i = 0; i < f.values.size(); ++i) f.values[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    return f;
}

std::size_t FoamMesh::nCells() const {
    long long m = -1;
    for (long long o : owner) m = std::max(m, o);
    for (long long o : neighbour) m = std::max(m, o);
    return static_cast<std::size_t>(m + 1);
}

std::vector<std::array<double, 3>> FoamMesh::cellCentres() const {
    const std::size_t nc = nCells();
    std::vector<std::array<double, 3>> c(nc, {0.0, 0.0, 0.0});
    std::vector<int> nf(nc, 0);
    auto add = [&](std::size_t cell, const std::array<double, 3>& fc) {
        for (int a = 0; a < 3; ++a) c[cell][a] += fc[a];
        ++nf[cell];
    };
    for (std::size_t f = 0; f < faces.size(); ++f) {
        std::array<double, 3> fc{0.0, 0.0, 0.0};
        for (long long p : faces[f])
            for (int a = 0; a < 3; ++a) fc[a] += points[static_cast<std::size_t>(p)][a];
        for (int a = 0; a < 3; ++a) fc[a] /= static_cast<double>(faces[f].size());
        if (f < owner.size()) add(static_cast<std::size_t>(owner[f]), fc);
        if (f < neighbour.size()) add(static_cast<std::size_t>(neighbour[f]), fc);
    }
    for (std::size_t k = 0; k < nc; ++k)
        for (int a = 0; a < 3; ++a) c[k][a] /= std::max(nf[k], 1);
    return c;
}

FoamMesh readFoamMesh(const std::string& dir) {
    FoamMesh m;
    const std::string pts = dir + "/points", fcs = dir + "/faces", own = dir + "/owner", nei = dir + "/neighbour";
    std::vector<double> flat = readMeshList(pts, ListKind::Vector, "points");
    m.points.resize(flat.size() / 3);
    for (std::size_t i = 0; i < m.points.size(); ++i) m.points[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    std::vector<double> fl = readMeshList(fcs, ListKind::Face, "faces");
    for (std::size_t i = 0; i < fl.size();) {
        auto n = static_cast<std::size_t>(fl[i]);
        std::vector<long long> f(n);
        for (std::size_t k = 0; k < n; ++k) {
            auto p = static_cast<long long>(fl[i + 1 + k]);
            if (p < 0 || static_cast<std::size_t>(p) >= m.points.size())
                throwInputError(fcs, 0, "face " + std::to_string(m.faces.size()) + " uses point " + std::to_string(p) +
                                            ", expected 0.." + std::to_string(m.points.size() - 1));
            f[k] = p;
        }
        m.faces.push_back(std::move(f));
        i += n + 1;
    }
    for (double v : readMeshList(own, ListKind::Label, "owner")) m.owner.push_back(static_cast<long long>(v));
    for (double v : readMeshList(nei, ListKind::Label, "neighbour")) m.neighbour.push_back(static_cast<long long>(v));
    if (m.owner.size() != m.faces.size())
        throwInputError(own, 0, "owner has " + std::to_string(m.owner.size()) + " entries, faces has " + std::to_string(m.faces.size()));
    if (m.neighbour.size() > m.owner.size())
        throwInputError(nei, 0, "neighbour has more entries than owner");
    for (long long o : m.owner)
        if (o < 0) throwInputError(own, 0, "negative cell label " + std::to_string(o));
    for (long long o : m.neighbour)
        if (o < 0) throwInputError(nei, 0, "negative cell label " + std::to_string(o));
    return m;
}

Grid2D Grid2D::uniform(int nx, int ny, double x0, double x1, double y0, double y1) {
    if (nx < 1 || ny < 1 || !(x1 > x0) || !(y1 > y0))
        throw AnalysisError("Grid2D::uniform: expected nx, ny >= 1 and x1 > x0, y1 > y0");
    Grid2D g;
    for (int i = 0; i <= nx; ++i) g.xEdges.push_back(x0 + (x1 - x0) * i / nx);
    for (int j = 0; j <= ny; ++j) g.yEdges.push_back(y0 + (y1 - y0) * j / ny);
    return g;
}

namespace {

std::vector<double> uniqueSorted(std::vector<double> v, double tol) {
    std::sort(v.begin(), v.end());
    std::vector<double> u;
    for (double x : v)
        if (u.empty() || x - u.back() > tol) u.push_back(x);
    return u;
}

}  // namespace

MeshGrid2D pseudo2DGrid(const FoamMesh& mesh, int ha, int va, const std::string& dir) {
    if (ha == va || ha < 0 || ha > 2 || va < 0 || va > 2) throw AnalysisError("pseudo2DGrid: horizontal and vertical axes must differ");
    const int da = 3 - ha - va;
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto& p : mesh.points)
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
        }
    const double ext = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const double tol = 1e-9 * ext;
    auto coords = [&](int a) {
        std::vector<double> v;
        v.reserve(mesh.points.size());
        for (const auto& p : mesh.points) v.push_back(p[a]);
        return uniqueSorted(std::move(v), tol);
    };
    static const char* an[] = {"x", "y", "z"};
    auto depth = coords(da);
    if (depth.size() != 2)
        throwInputError(dir, 0, std::string("not a one-cell-deep mesh: the points have ") + std::to_string(depth.size()) +
                                    " distinct " + an[da] + " values, expected 2 (pseudo-2D meshes only; see docs/analysis.md)");
    MeshGrid2D out;
    out.grid.xEdges = coords(ha);
    out.grid.yEdges = coords(va);
    const std::size_t n = out.grid.size();
    const std::size_t nc = mesh.nCells();
    if (n != nc)
        throwInputError(dir, 0, "not a rectilinear mesh: " + std::to_string(nc) + " cells but the point coordinates make a " +
                                    std::to_string(out.grid.nx()) + " x " + std::to_string(out.grid.ny()) + " grid");
    const auto centres = mesh.cellCentres();
    out.meshCellOfGridCell.assign(n, static_cast<std::size_t>(-1));
    for (std::size_t c = 0; c < nc; ++c) {
        auto locate = [&](const std::vector<double>& e, double v) {
            auto it = std::upper_bound(e.begin(), e.end(), v);
            return static_cast<int>(it - e.begin()) - 1;
        };
        int i = locate(out.grid.xEdges, centres[c][ha]);
        int j = locate(out.grid.yEdges, centres[c][va]);
        bool ok = i >= 0 && j >= 0 && i < out.grid.nx() && j < out.grid.ny() &&
                  std::abs(centres[c][ha] - out.grid.xc(i)) < 1e-6 * ext && std::abs(centres[c][va] - out.grid.yc(j)) < 1e-6 * ext;
        std::size_t g = ok ? static_cast<std::size_t>(i) + static_cast<std::size_t>(out.grid.nx()) * static_cast<std::size_t>(j) : 0;
        if (!ok || out.meshCellOfGridCell[g] != static_cast<std::size_t>(-1))
            throwInputError(dir, 0, "not a rectilinear mesh: cell " + std::to_string(c) + " is not alone at the centre of a grid cell");
        out.meshCellOfGridCell[g] = c;
    }
    return out;
}

std::vector<double> MeshGrid2D::toGrid(const std::vector<double>& v) const {
    std::vector<double> out(meshCellOfGridCell.size());
    for (std::size_t g = 0; g < out.size(); ++g) out[g] = v.at(meshCellOfGridCell[g]);
    return out;
}

std::vector<std::array<double, 3>> MeshGrid2D::toGrid(const std::vector<std::array<double, 3>>& v) const {
    std::vector<std::array<double, 3>> out(meshCellOfGridCell.size());
    for (std::size_t g = 0; g < out.size(); ++g) out[g] = v.at(meshCellOfGridCell[g]);
    return out;
}

double foamTimeOfField(const std::string& fieldPath) {
    std::string p = fieldPath;
    auto slash = p.find_last_of('/');
    if (slash == std::string::npos) throw AnalysisError(fieldPath + ": expected <time>/<field>, the time directory is missing");
    std::string dir = p.substr(0, slash);
    auto s2 = dir.find_last_of('/');
    std::string t = s2 == std::string::npos ? dir : dir.substr(s2 + 1);
    double v = 0.0;
    auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
        throw AnalysisError(fieldPath + ": the directory '" + t + "' is not an OpenFOAM time (a number)");
    return v;
}

}  // namespace denseBed::analysis::readers
