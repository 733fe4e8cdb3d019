#include "denseBed/analysis/readers/LiggghtsDump.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string_view>

#include "denseBed/analysis/AnalysisError.h"

namespace denseBed::analysis::readers {

namespace {

// Line-buffered file reader: 1 MiB chunks, lines as string_views, the line number for messages.
class LineSource {
public:
    explicit LineSource(const std::string& path) : path_(path) {
        file_ = std::fopen(path.c_str(), "rb");
        if (!file_) throwInputError(path, 0, "cannot open the LIGGGHTS dump file (" + std::string(std::strerror(errno)) + ")");
        buffer_.resize(1 << 20);
    }
    ~LineSource() {
        if (file_) std::fclose(file_);
    }
    // False at end of file.
    bool next(std::string_view& line) {
        for (;;) {
            const char* begin = buffer_.data() + pos_;
            const char* nl = static_cast<const char*>(std::memchr(begin, '\n', end_ - pos_));
            if (nl) {
                std::size_t len = static_cast<std::size_t>(nl - begin);
                line = std::string_view(begin, len);
                if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
                pos_ += len + 1;
                ++line_;
                return true;
            }
            if (eof_) {
                if (pos_ == end_) return false;
                line = std::string_view(begin, end_ - pos_);  // last line without '\n'
                if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
                pos_ = end_;
                ++line_;
                unterminated_ = true;
                return true;
            }
            // Move the partial line to the front and refill (grow when one line fills the buffer).
            std::size_t rest = end_ - pos_;
            std::memmove(buffer_.data(), buffer_.data() + pos_, rest);
            pos_ = 0;
            end_ = rest;
            if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);
            std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
            if (got == 0) eof_ = true;
            end_ += got;
        }
    }
    long line() const { return line_; }
    const std::string& path() const { return path_; }
    // The last line returned ended the file without a newline (LIGGGHTS ends every line with one).
    bool unterminated() const { return unterminated_; }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    std::vector<char> buffer_;
    std::size_t pos_ = 0, end_ = 0;
    bool eof_ = false;
    bool unterminated_ = false;
    long line_ = 0;
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

// Splits on blanks into at most `max` fields; returns the number found (more than max: max + 1).
std::size_t splitFields(std::string_view s, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t i = 0, n = s.size();
    while (i < n) {
        while (i < n && (s[i] == ' ' || s[i] == '\t')) ++i;
        if (i >= n) break;
        std::size_t j = i;
        while (j < n && s[j] != ' ' && s[j] != '\t') ++j;
        out.emplace_back(s.substr(i, j - i));
        i = j;
    }
    return out.size();
}

bool isBinary(std::string_view s) {
    for (unsigned char c : s)
        if ((c < 0x20 && c != '\t') || c >= 0x7f) return true;
    return false;
}

// At most 60 characters, bytes outside printable ASCII as \xNN (a binary file stays readable).
std::string shown(std::string_view s) {
    std::string t;
    for (unsigned char c : s.substr(0, 60)) {
        if ((c < 0x20 && c != '\t') || c >= 0x7f) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            t += hex;
        } else {
            t += static_cast<char>(c);
        }
    }
    return s.size() > 60 ? t + "..." : t;
}

double toDouble(const LineSource& src, std::string_view field, const std::string& what) {
    double v = 0.0;
    auto r = std::from_chars(field.data(), field.data() + field.size(), v);
    if (r.ec != std::errc() || r.ptr != field.data() + field.size())
        throwInputError(src.path(), src.line(), what + ": expected a number, got '" + shown(field) + "'");
    if (!std::isfinite(v))
        throwInputError(src.path(), src.line(), what + ": expected a finite number, got '" + shown(field) + "'");
    return v;
}

long long toInteger(const LineSource& src, std::string_view field, const std::string& what) {
    long long v = 0;
    auto r = std::from_chars(field.data(), field.data() + field.size(), v);
    if (r.ec != std::errc() || r.ptr != field.data() + field.size()) {
        // LIGGGHTS may write integer columns as floating point ("1.0"), accept exact integers.
        double d = toDouble(src, field, what);
        if (d != static_cast<double>(static_cast<long long>(d)))
            throwInputError(src.path(), src.line(), what + ": expected an integer, got '" + shown(field) + "'");
        return static_cast<long long>(d);
    }
    return v;
}

enum Column { kSkip, kId, kType, kX, kY, kZ, kXs, kYs, kZs, kVx, kVy, kVz, kRadius, kDiameter, kMass };

}  // namespace

struct LiggghtsDumpReader::Impl {
    explicit Impl(const std::string& path) : src(path) {}
    LineSource src;
    std::vector<std::string_view> fields;
};

void ParticleSnapshot::clear() {
    id.clear();
    type.clear();
    x.clear();
    y.clear();
    z.clear();
    vx.clear();
    vy.clear();
    vz.clear();
    radius.clear();
    mass.clear();
}

LiggghtsDumpReader::LiggghtsDumpReader(const std::string& path, DumpColumns columns)
    : impl_(std::make_unique<Impl>(path)), path_(path), columns_(columns) {}

LiggghtsDumpReader::~LiggghtsDumpReader() = default;

bool LiggghtsDumpReader::next(ParticleSnapshot& s) {
    LineSource& src = impl_->src;
    std::string_view line;
    auto nextLine = [&](const char* expected) {
        if (!src.next(line))
            throwInputError(path_, src.line() + 1, std::string("file ends early: expected ") + expected);
        return trim(line);
    };

    // ITEM: TIMESTEP (skipping blank lines between snapshots).
    std::string_view head;
    do {
        if (!src.next(line)) return false;
        head = trim(line);
    } while (head.empty());
    if (head != "ITEM: TIMESTEP")
        throwInputError(path_, src.line(), "expected 'ITEM: TIMESTEP', got '" + shown(head) + "'" +
                                               (isBinary(head) ? " (binary data: not a LIGGGHTS text dump, e.g. HDF5 or a restart file)" : ""));
    s.clear();
    s.timestep = toInteger(src, nextLine("the timestep number"), "timestep");

    std::string_view l = nextLine("'ITEM: NUMBER OF ATOMS'");
    if (l != "ITEM: NUMBER OF ATOMS")
        throwInputError(path_, src.line(), "expected 'ITEM: NUMBER OF ATOMS', got '" + shown(l) + "'");
    long long n = toInteger(src, nextLine("the number of atoms"), "number of atoms");
    if (n < 0) throwInputError(path_, src.line(), "number of atoms is " + std::to_string(n) + ", expected >= 0");

    l = nextLine("'ITEM: BOX BOUNDS'");
    if (l.rfind("ITEM: BOX BOUNDS", 0) != 0)
        throwInputError(path_, src.line(), "expected 'ITEM: BOX BOUNDS ...', got '" + shown(l) + "'");
    static const char* axisName[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        l = nextLine("box bounds (lo hi)");
        if (splitFields(l, impl_->fields) < 2)
            throwInputError(path_, src.line(), std::string("box bounds of ") + axisName[a] + ": expected 'lo hi', got '" + shown(l) + "'");
        s.box[a][0] = toDouble(src, impl_->fields[0], std::string("box ") + axisName[a] + " lo");
        s.box[a][1] = toDouble(src, impl_->fields[1], std::string("box ") + axisName[a] + " hi");
        if (!(s.box[a][1] >= s.box[a][0]))
            throwInputError(path_, src.line(), std::string("box bounds of ") + axisName[a] + ": expected lo <= hi");
    }

    l = nextLine("'ITEM: ATOMS <columns>'");
    if (l.rfind("ITEM: ATOMS", 0) != 0)
        throwInputError(path_, src.line(), "expected 'ITEM: ATOMS <columns>', got '" + shown(l) + "'");
    const long headerLine = src.line();
    std::size_t ncol = splitFields(l.substr(11), impl_->fields);
    std::vector<Column> col(ncol, kSkip);
    std::vector<std::string> names(ncol);
    bool seen[15] = {};
    for (std::size_t c = 0; c < ncol; ++c) {
        std::string_view f = impl_->fields[c];
        names[c] = std::string(f);
        Column k = kSkip;
        if (f == "id") k = columns_.ids ? kId : kSkip;
        else if (f == "type") k = kType;
        else if (f == "x" || f == "xu") k = kX;
        else if (f == "y" || f == "yu") k = kY;
        else if (f == "z" || f == "zu") k = kZ;
        else if (f == "xs") k = kXs;
        else if (f == "ys") k = kYs;
        else if (f == "zs") k = kZs;
        else if (f == "vx") k = columns_.velocities ? kVx : kSkip;
        else if (f == "vy") k = columns_.velocities ? kVy : kSkip;
        else if (f == "vz") k = columns_.velocities ? kVz : kSkip;
        else if (f == "radius") k = columns_.radius ? kRadius : kSkip;
        else if (f == "diameter") k = columns_.radius ? kDiameter : kSkip;
        else if (f == "mass") k = columns_.mass ? kMass : kSkip;
        if (k != kSkip && seen[k])
            throwInputError(path_, headerLine, "column '" + names[c] + "' appears twice in the ATOMS header");
        // A coordinate given both scaled and unscaled is ambiguous.
        if ((k == kX && seen[kXs]) || (k == kXs && seen[kX]) || (k == kY && seen[kYs]) ||
            (k == kYs && seen[kY]) || (k == kZ && seen[kZs]) || (k == kZs && seen[kZ]))
            throwInputError(path_, headerLine, "coordinate given both scaled and unscaled in the ATOMS header");
        seen[k] = true;
        col[c] = k;
    }
    if (!seen[kType]) throwInputError(path_, headerLine, "ATOMS header lacks the column 'type'");
    if (!(seen[kX] || seen[kXs])) throwInputError(path_, headerLine, "ATOMS header lacks the column 'x' (or xu, xs)");
    if (!(seen[kY] || seen[kYs])) throwInputError(path_, headerLine, "ATOMS header lacks the column 'y' (or yu, ys)");
    if (!(seen[kZ] || seen[kZs])) throwInputError(path_, headerLine, "ATOMS header lacks the column 'z' (or zu, zs)");
    const bool vel = seen[kVx] || seen[kVy] || seen[kVz];
    if (vel && !(seen[kVx] && seen[kVy] && seen[kVz]))
        throwInputError(path_, headerLine, "ATOMS header has some but not all of vx, vy, vz");
    const bool hasR = seen[kRadius] || seen[kDiameter];
    if (seen[kRadius] && seen[kDiameter])
        throwInputError(path_, headerLine, "ATOMS header has both radius and diameter");

    const std::size_t N = static_cast<std::size_t>(n);
    if (seen[kId]) s.id.resize(N);
    s.type.resize(N);
    s.x.resize(N);
    s.y.resize(N);
    s.z.resize(N);
    if (vel) {
        s.vx.resize(N);
        s.vy.resize(N);
        s.vz.resize(N);
    }
    if (hasR) s.radius.resize(N);
    if (seen[kMass]) s.mass.resize(N);

    // Index of the last column that must be parsed: the rest of a line is not looked at.
    std::size_t lastNeeded = 0;
    for (std::size_t c = 0; c < ncol; ++c)
        if (col[c] != kSkip) lastNeeded = c;

    for (std::size_t i = 0; i < N; ++i) {
        if (!src.next(line))
            throwInputError(path_, src.line() + 1,
                            "file ends early: expected " + std::to_string(N) + " atom lines after 'ITEM: ATOMS' (line " +
                                std::to_string(headerLine) + "), got " + std::to_string(i));
        if (line.size() >= 5 && line[0] == 'I' && line.substr(0, 5) == "ITEM:")
            throwInputError(path_, src.line(),
                            "expected " + std::to_string(N) + " atom lines after 'ITEM: ATOMS' (line " +
                                std::to_string(headerLine) + "), got " + std::to_string(i) + " before the next ITEM");
        const char* p = line.data();
        const char* e = p + line.size();
        for (std::size_t c = 0; c <= lastNeeded; ++c) {
            while (p < e && (*p == ' ' || *p == '\t')) ++p;
            if (p == e) {
                throwInputError(path_, src.line(),
                                "atom line has " + std::to_string(c) + " columns, expected " + std::to_string(ncol) +
                                    " (" + std::string(l.substr(12)) + ")");
            }
            const char* q = p;
            while (q < e && *q != ' ' && *q != '\t') ++q;
            const Column k = col[c];
            if (k != kSkip) {
                std::string_view f(p, static_cast<std::size_t>(q - p));
                if (k == kId || k == kType) {
                    long long v = 0;
                    auto r = std::from_chars(p, q, v);
                    if (r.ec != std::errc() || r.ptr != q) v = toInteger(src, f, "column '" + names[c] + "'");
                    if (k == kId) s.id[i] = v;
                    else s.type[i] = static_cast<int>(v);
                } else {
                    double v = 0.0;
                    auto r = std::from_chars(p, q, v);
                    // nan or inf (a diverged run) would spread silently into every average.
                    if (r.ec != std::errc() || r.ptr != q || !std::isfinite(v)) v = toDouble(src, f, "column '" + names[c] + "'");
                    switch (k) {
                        case kX: s.x[i] = v; break;
                        case kY: s.y[i] = v; break;
                        case kZ: s.z[i] = v; break;
                        case kXs: s.x[i] = s.box[0][0] + v * (s.box[0][1] - s.box[0][0]); break;
                        case kYs: s.y[i] = s.box[1][0] + v * (s.box[1][1] - s.box[1][0]); break;
                        case kZs: s.z[i] = s.box[2][0] + v * (s.box[2][1] - s.box[2][0]); break;
                        case kVx: s.vx[i] = v; break;
                        case kVy: s.vy[i] = v; break;
                        case kVz: s.vz[i] = v; break;
                        case kRadius: s.radius[i] = v; break;
                        case kDiameter: s.radius[i] = 0.5 * v; break;
                        case kMass: s.mass[i] = v; break;
                        default: break;
                    }
                }
            }
            p = q;
        }
        // The line must have all the header's columns (checks truncated lines past lastNeeded).
        if (lastNeeded + 1 < ncol) {
            std::size_t extra = 0;
            while (p < e) {
                while (p < e && (*p == ' ' || *p == '\t')) ++p;
                if (p == e) break;
                ++extra;
                while (p < e && *p != ' ' && *p != '\t') ++p;
            }
            if (lastNeeded + 1 + extra != ncol)
                throwInputError(path_, src.line(),
                                "atom line has " + std::to_string(lastNeeded + 1 + extra) + " columns, expected " +
                                    std::to_string(ncol) + " (" + std::string(l.substr(12)) + ")");
        }
        // A file cut inside the last atom line of a snapshot can still have every column ("0.0025" cut to
        // "0.00"). (Cut in an earlier line, the count check above reports the missing lines.)
        if (src.unterminated() && i + 1 == N)
            throwInputError(path_, src.line(),
                            "the file ends inside this atom line (no newline after it): truncated, expected " +
                                std::to_string(N) + " complete atom lines after 'ITEM: ATOMS' (line " + std::to_string(headerLine) + ")");
    }
    ++count_;
    return true;
}

void writeLiggghtsDump(std::ostream& out, const ParticleSnapshot& s) {
    const std::size_t n = s.size();
    out << "ITEM: TIMESTEP\n" << s.timestep << "\nITEM: NUMBER OF ATOMS\n" << n << "\nITEM: BOX BOUNDS ff ff ff\n";
    char buf[512];
    for (int a = 0; a < 3; ++a) {
        std::snprintf(buf, sizeof buf, "%.9g %.9g\n", s.box[a][0], s.box[a][1]);
        out << buf;
    }
    out << "ITEM: ATOMS id type x y z";
    if (s.hasVelocity()) out << " vx vy vz";
    if (s.hasRadius()) out << " radius";
    if (s.hasMass()) out << " mass";
    out << '\n';
    for (std::size_t i = 0; i < n; ++i) {
        int k = std::snprintf(buf, sizeof buf, "%lld %d %.9g %.9g %.9g", s.id.empty() ? static_cast<long long>(i + 1) : s.id[i],
                              s.type[i], s.x[i], s.y[i], s.z[i]);
        if (s.hasVelocity()) k += std::snprintf(buf + k, sizeof buf - k, " %.7g %.7g %.7g", s.vx[i], s.vy[i], s.vz[i]);
        if (s.hasRadius()) k += std::snprintf(buf + k, sizeof buf - k, " %.7g", s.radius[i]);
        if (s.hasMass()) k += std::snprintf(buf + k, sizeof buf - k, " %.7g", s.mass[i]);
        buf[k++] = '\n';
        out.write(buf, k);
    }
}

int axisFromName(const std::string& name, const std::string& what) {
    if (name == "x") return 0;
    if (name == "y") return 1;
    if (name == "z") return 2;
    throw AnalysisError(what + ": expected x, y or z, got '" + name + "'");
}

}  // namespace denseBed::analysis::readers
