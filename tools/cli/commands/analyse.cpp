// denseBed analyse: the analysis toolkit (tools/analysis, docs/analysis.md) on LIGGGHTS dumps,
// OpenFOAM time directories, CSV series and images. The work is in libdenseAnalysis; this file only
// parses options and prints tables.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "CliArgs.h"
#include "commands/Commands.h"
#include "denseBed/analysis/AnalysisError.h"
#include "denseBed/analysis/dia/Dia.h"
#include "denseBed/analysis/dia/Render.h"
#include "denseBed/analysis/output/Csv.h"
#include "denseBed/analysis/output/Hdf5.h"
#include "denseBed/analysis/quantities/Bubbles.h"
#include "denseBed/analysis/quantities/GranularTemperature.h"
#include "denseBed/analysis/quantities/Heights.h"
#include "denseBed/analysis/quantities/Spectrum.h"
#include "denseBed/analysis/readers/FoamField.h"
#include "denseBed/analysis/readers/Image.h"
#include "denseBed/analysis/readers/LiggghtsDump.h"
#include "denseBed/closures/segregation/SegregationIndex.h"

namespace denseBed::cli {

namespace {

namespace an = analysis;
namespace q = analysis::quantities;
namespace rd = analysis::readers;

const char* usage =
    "usage: denseBed analyse <what> <files...> [options]     (docs/analysis.md)\n"
    "\n"
    "what:\n"
    "  heights       average particle height per species and overall (Eq. 2.38), LIGGGHTS dumps\n"
    "  segregation   binary s (Eq. 2.40) or ternary s_A, s_B and eta (Eqs. 6.9-6.15), and the rate\n"
    "  temperature   local and global granular temperature per species (Eqs. 2.41-2.44)\n"
    "  bubbles       bubbles at the eps_b contour of OpenFOAM void-fraction fields, detachment time\n"
    "  spectrum      FFT of a pressure-drop (or any) column of a CSV series, dominant frequency\n"
    "  dia           digital image analysis of PNG/JPEG images: compositions and s (Ch3)\n"
    "  render        front-view image of a DEM snapshot, particles coloured by species\n"
    "\n"
    "Each takes --help. Tables for people by default, CSV with --csv, and --out file.csv writes CSV.\n"
    "Every quantity also takes --h5 file.h5 (the table as an HDF5 series; bubbles, temperature and dia\n"
    "add their cell fields per snapshot, file.xmf for ParaView) and, except dia and render, --plot f.png.\n";

const char* heightsHelp =
    "usage: denseBed analyse heights <dump...> [options]\n"
    "Average height per species and overall (models.md §6.1, Eq. 2.38) of every snapshot.\n"
    "  --axis a       vertical axis x, y or z (default z)\n"
    "  --bottom b     height origin [m] (default: the box bottom of each snapshot)\n"
    "  --dt h         DEM time step [s]: time = timestep * h (default: time column = timestep)\n"
    "  --out f.csv    also write the table as CSV\n"
    "  --csv          CSV instead of an aligned table\n";

const char* segregationHelp =
    "usage: denseBed analyse segregation <dump...> --small t[,t] --large t[,t] [options]\n"
    "Binary index s of Goldschmidt et al. (Eq. 2.40) per snapshot, or with --medium the ternary\n"
    "s_A, s_B (Eqs. 6.9-6.14) and height indices eta (Eq. 6.15, the first snapshot is t = 0), and the\n"
    "segregation rate (slope of s, or s_A, over --window) from the closures library.\n"
    "  --small t      LIGGGHTS type(s) of the small species (lumped by volume when several)\n"
    "  --medium t     type of the medium species (ternary)\n"
    "  --large t      type(s) of the large species\n"
    "  --xsmall x     prescribed small volume fraction (default: from the first snapshot's volumes)\n"
    "  --x s,m,l      prescribed ternary fractions (default: from the first snapshot)\n"
    "  --window a,b   time window of the rate fit [s] (default: all)\n"
    "  --axis, --bottom, --dt, --out, --csv as for heights\n";

const char* temperatureHelp =
    "usage: denseBed analyse temperature <dump...> [options]\n"
    "Granular temperature per species (models.md §6.5): local per cell of a user grid, the cell's\n"
    "mass-weighted mean velocity from all particles (Eqs. 2.42-2.44), bed-averaged with Eq. 2.41, and\n"
    "global (the whole grid one cell). Both in J and in m^2/s^2. Needs vx vy vz and radius or mass.\n"
    "  --grid nx,ny,nz  cells of the grid over the box (default 1,1,1)\n"
    "  --bounds xlo,xhi,ylo,yhi,zlo,zhi  grid bounds [m] (default: the box)\n"
    "  --density rho    particle density [kg/m^3] when the dump has no mass (default 2526)\n"
    "  --dt, --out, --csv as for heights\n";

const char* bubblesHelp =
    "usage: denseBed analyse bubbles <time>/<alpha> ... (--mesh dir | --grid nx,ny,x0,x1,y0,y1) [options]\n"
    "Bubbles of a pseudo-2D bed (models.md §5.4): connected cells with eps > contour, area inside the\n"
    "interpolated contour, D_eq = sqrt(4A/pi), centroid, mean dP/dn on the contour, and the detachment\n"
    "time (the contour of the bubble stops touching the orifice cells). The time is the directory name.\n"
    "  --mesh dir       constant/polyMesh of a one-cell-deep rectilinear mesh\n"
    "  --grid g         or a blockMesh-ordered uniform grid: nx,ny,x0,x1,y0,y1\n"
    "  --axes h,v       horizontal and vertical axes of the mesh (default x,y)\n"
    "  --contour e      eps_b (default 0.8)\n"
    "  --solids-fraction  the fields are solids fractions (alpha.solids): eps = 1 - value\n"
    "  --orifice a,b    orifice: bottom-row cells with centre x in [a, b] [m] (detachment)\n"
    "  --p name         pressure field in the same time directory (for dP/dn), e.g. p\n"
    "  --min-area A     drop bubbles smaller than A [m^2] from the table (default 0)\n"
    "  --out, --csv as for heights\n";

const char* spectrumHelp =
    "usage: denseBed analyse spectrum <series.csv> [options]\n"
    "Amplitude spectrum (FFT of the detrended signal) of a uniformly sampled column and its dominant\n"
    "frequency (models.md §6.6). The CSV has a header line; comma, tab or blank separated.\n"
    "  --time c       time column, name or 0-based index (default 0)\n"
    "  --column c     signal column (default 1)\n"
    "  --from t       use samples with time >= t [s] (default: all; the thesis uses t >= 3 s)\n"
    "  --detrend d    none | mean | linear: what is removed before the FFT (default mean); linear removes\n"
    "                 the least-squares line, for a signal with a trend (a segregating s(t))\n"
    "  --out f.csv    write the whole spectrum (frequency, amplitude)\n"
    "  --csv          CSV instead of an aligned table\n";

const char* diaHelp =
    "usage: denseBed analyse dia <image...> [options]\n"
    "Digital image analysis (models.md §6.8): HSV (Eqs. 3.4-3.14), Table 3.2 classes, cells of\n"
    "GP_H x GP_V pixels, apparent fractions (Eq. 3.21), the binary calibration (Eq. 3.15), species mean\n"
    "heights (Eq. 3.19) and s. Heights from the bottom of the crop.\n"
    "  --small c         colour class of the small species (default green)\n"
    "  --large c         colour class of the large species (default blue)\n"
    "  --medium c        colour class of a medium species: ternary s_A, s_B\n"
    "  --cell w,h        cell size in pixels (default 120,120: 30 mm at 4000 px/m)\n"
    "  --scale m         metres per pixel (default 1: heights in pixels)\n"
    "  --crop l,t,r,b    crop in pixels, right/bottom exclusive (default: whole image)\n"
    "  --xsmall x        prescribed small fraction for S_max (default: from the image)\n"
    "  --calibration k   none (default), text: (1-a)x + a(1-e^(b x^c)), alternative: a x + (1-a)(...);\n"
    "                    with --medium: ternary (per-species fits below, docs/analysis.md)\n"
    "  --abc a,b,c       binary calibration parameters (default 0.45,-5.97,0.8: 1.5/2.5 mm)\n"
    "  --ternary-small f a,b,c[,c3][,complement|direct] (default 0.45,-5.97,0.8,0,complement)\n"
    "  --ternary-large f the same for the large species (default 0.45,-5.97,0.8,0,direct)\n"
    "  --classes s;s     replace Table 3.2: name:hlo-hhi[+hlo-hhi]:smin-smax[:vmin-vmax];...\n"
    "  --bubbles         remove bubbles first (thesis 3.3.3): large voids are blanked, their pixels not counted\n"
    "  --bubble-window p smoothing box [px] (default 30: 3 diameters of 2.5 mm at 4000 px/m)\n"
    "  --bubble-seed f   smoothed void fraction inside a bubble (default 0.9)\n"
    "  --bubble-edge f   smoothed void fraction at its boundary (default 0.5)\n"
    "  --bubble-void v   V below which a particle-coloured pixel is void (default 0.2)\n"
    "  --bubble-min n    bubbles of fewer pixels are kept as bed (default 0)\n"
    "  --bubble-image f  write the crop with the bubbles painted black (PNG; with several images: f_<k>.png)\n"
    "  --h5 f.h5         the table as an HDF5 series, and per image the cell fields (V, bubble pixels,\n"
    "                    apparent fraction per class) in f.fields/ with f.xmf for ParaView\n"
    "  --out, --csv as for heights\n";

const char* renderHelp =
    "usage: denseBed analyse render <dump> --image out.png [options]\n"
    "Front view of one snapshot: discs coloured by type, painter's order by depth, shading.\n"
    "  --image f.png     output PNG (required; .jpg writes JPEG)\n"
    "  --snapshot k      0-based snapshot in the file (default 0)\n"
    "  --ppm p           pixels per metre (default 4000: 6 px across 1.5 mm)\n"
    "  --axes h,v        horizontal and vertical axes (default x,z; the third is the depth)\n"
    "  --colours t=c,..  colours by type, c = green, blue, red (default 1=green,2=blue,3=red)\n"
    "  --no-shading      flat discs\n";

struct Parsed {
    std::vector<std::string> files;
    std::unique_ptr<CliArgs> args;
};

// Positionals are the files; "--name value" and flags go to CliArgs.
Parsed parse(const std::string& command, int argc, char** argv, const std::set<std::string>& flags) {
    Parsed p;
    std::vector<char*> opts;
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("--", 0) == 0) {
            opts.push_back(argv[i]);
            if (!flags.count(a.substr(2)) && i + 1 < argc) opts.push_back(argv[++i]);
        } else {
            p.files.push_back(a);
        }
    }
    p.args = std::make_unique<CliArgs>(command, static_cast<int>(opts.size()), opts.data(), flags);
    return p;
}

void requireFiles(const std::string& command, const Parsed& p, std::size_t atLeast = 1) {
    if (p.files.size() < atLeast)
        throw UsageError("denseBed " + command + ": expected " + (atLeast == 1 ? "at least one input file" : "input files") +
                         " (see --help)");
}

std::vector<int> types(const CliArgs& a, const std::string& name, const std::string& command) {
    std::vector<int> out;
    for (double v : a.numbers(name)) {
        if (v != std::floor(v) || v < 1) throw UsageError("denseBed " + command + ": --" + name + " expects particle types >= 1");
        out.push_back(static_cast<int>(v));
    }
    return out;
}

// What --plot draws from a table (tools/plot/plot_series.py).
struct PlotSpec {
    PlotSpec(std::string xColumn, std::vector<std::string> yColumns, std::string groupColumn = "")
        : x(std::move(xColumn)), y(std::move(yColumns)), group(std::move(groupColumn)) {}
    std::string x;
    std::vector<std::string> y;
    std::string group;          // one curve per value of this column
    std::string style = "line"; // or "points"
    std::string xlabel, ylabel, title;
    bool logy = false;
};

// Runs tools/plot/plot_series.py on the table (DENSEBED_PLOT_DIR and DENSEBED_PYTHON override where the
// script and the interpreter are; matplotlib is on Debian's /usr/bin/python3).
void plotTable(const std::string& png, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
               const PlotSpec& spec) {
    char tmpl[] = "/tmp/denseBed-plot-XXXXXX";
    const int fd = ::mkstemp(tmpl);
    if (fd < 0) throw an::AnalysisError("--plot: cannot create a temporary file in /tmp");
    ::close(fd);
    const std::string csv = tmpl;
    {
        an::output::CsvWriter w(csv, header);
        for (const auto& r : rows) w.row(r);
    }
    const char* dirEnv = std::getenv("DENSEBED_PLOT_DIR");
    const std::string script = std::string(dirEnv ? dirEnv : DENSEBED_PLOT_DIR) + "/plot_series.py";
    const char* pyEnv = std::getenv("DENSEBED_PYTHON");
    const std::string python = pyEnv ? pyEnv : (::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3");
    std::string ys;
    for (const auto& y : spec.y) ys += (ys.empty() ? "" : ",") + y;
    std::vector<std::string> args{python, script, "--csv", csv, "--x", spec.x, "--y", ys, "--out", png, "--style", spec.style,
                                  "--title", spec.title};
    if (!spec.group.empty()) args.insert(args.end(), {"--group", spec.group});
    if (!spec.xlabel.empty()) args.insert(args.end(), {"--xlabel", spec.xlabel});
    if (!spec.ylabel.empty()) args.insert(args.end(), {"--ylabel", spec.ylabel});
    if (spec.logy) args.push_back("--logy");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    int status = 0;
    const int spawned = ::posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
    if (spawned == 0) ::waitpid(pid, &status, 0);
    std::remove(csv.c_str());
    if (spawned != 0) throw an::AnalysisError("--plot " + png + ": cannot run " + python + " (set DENSEBED_PYTHON to a python3 with matplotlib)");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw an::AnalysisError("--plot " + png + ": " + script + " failed" +
                                (WIFEXITED(status) && WEXITSTATUS(status) == 3
                                     ? " (matplotlib missing for " + python + ": install python3-matplotlib, or set DENSEBED_PYTHON)"
                                     : " (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")") +
                                "; the tables and other outputs are complete");
}

// The table on stdout, as CSV in --out, as an HDF5 series in --h5, and as a plot in --plot.
class Output {
public:
    Output(const CliArgs& a, std::vector<std::string> header) : header_(header), table_(header), csv_(a.flag("csv")) {
        if (a.has("out")) file_ = std::make_unique<an::output::CsvWriter>(a.word("out", ""), header);
        if (a.has("h5")) h5_ = std::make_unique<an::output::Hdf5SeriesWriter>(a.word("h5", ""), header);
        if (a.has("plot")) plot_ = a.word("plot", "");
    }
    void row(std::vector<std::string> r) {
        if (file_) file_->row(r);
        if (h5_) h5_->row(r);
        if (!plot_.empty()) rows_.push_back(r);
        table_.addRow(std::move(r));
    }
    void print() const { table_.print(csv_); }
    // After print(): the plot, when --plot was given.
    void plot(const PlotSpec& spec) const {
        if (!plot_.empty()) plotTable(plot_, header_, rows_, spec);
    }

private:
    std::vector<std::string> header_;
    Table table_;
    bool csv_;
    std::unique_ptr<an::output::CsvWriter> file_;
    std::unique_ptr<an::output::Hdf5SeriesWriter> h5_;
    std::string plot_;
    std::vector<std::vector<std::string>> rows_;
};

// --h5 out.h5: the cell fields go to out.xmf and out.fields/ next to it.
std::unique_ptr<an::output::Hdf5FieldSeriesWriter> fieldWriter(const CliArgs& a) {
    if (!a.has("h5")) return nullptr;
    std::string stem = a.word("h5", "");
    if (stem.size() > 3 && stem.substr(stem.size() - 3) == ".h5") stem.resize(stem.size() - 3);
    return std::make_unique<an::output::Hdf5FieldSeriesWriter>(stem);
}

const char* outputOptionsHelp =
    "  --h5 f.h5      also write the table as an HDF5 series (/series/<column>), rewritten per row\n"
    "  --plot f.png   plot the series (matplotlib, tools/plot/plot_series.py)\n";

// Progress on a terminal only (stderr), for jobs over a few seconds.
class Progress {
public:
    explicit Progress(const std::string& what) : what_(what), tty_(::isatty(2)) {}
    void tick(std::size_t done, std::size_t files, std::size_t file) {
        if (tty_ && done % 20 == 0) std::fprintf(stderr, "\r%s: %zu snapshots (file %zu/%zu)", what_.c_str(), done, file, files);
    }
    // One file per snapshot (fields, images).
    void tick(std::size_t done, std::size_t files) {
        if (tty_ && (done % 5 == 0 || done == files)) std::fprintf(stderr, "\r%s: %zu/%zu files", what_.c_str(), done, files);
    }
    ~Progress() {
        if (tty_) std::fprintf(stderr, "\r\033[K");
    }

private:
    std::string what_;
    bool tty_;
};

q::HeightOptions heightOptions(const CliArgs& a) {
    q::HeightOptions o;
    o.verticalAxis = rd::axisFromName(a.word("axis", "z"), "--axis");
    if (a.has("bottom")) {
        o.bottomFromBox = false;
        o.bottom = a.number("bottom");
    }
    return o;
}

std::string timeOf(const CliArgs& a, long long timestep) {
    return a.has("dt") ? fmt(static_cast<double>(timestep) * a.number("dt")) : std::to_string(timestep);
}

// Calls f(snapshot) for every snapshot of every file, streaming.
template <class F>
void forEachSnapshot(const std::vector<std::string>& files, rd::DumpColumns cols, const std::string& what, F f) {
    Progress progress(what);
    rd::ParticleSnapshot s;
    std::size_t n = 0;
    for (std::size_t k = 0; k < files.size(); ++k) {
        rd::LiggghtsDumpReader r(files[k], cols);
        while (r.next(s)) {
            f(s);
            progress.tick(++n, files.size(), k + 1);
        }
    }
    if (n == 0) throw an::AnalysisError("no snapshot in " + files.front() + (files.size() > 1 ? " ..." : ""));
}

int heights(int argc, char** argv) {
    auto p = parse("analyse heights", argc, argv, {"csv", "help"});
    if (p.args->flag("help")) return std::cout << heightsHelp << outputOptionsHelp, 0;
    const CliArgs& a = *p.args;
    a.rejectUnknown({"axis", "bottom", "dt", "out", "h5", "plot"});
    requireFiles("analyse heights", p);
    q::HeightCalculator calc(heightOptions(a));
    std::unique_ptr<Output> out;
    std::vector<int> typeList;
    rd::DumpColumns cols{false, false, true, false};
    forEachSnapshot(p.files, cols, "heights", [&](const rd::ParticleSnapshot& s) {
        auto h = calc.compute(s);
        if (!out) {
            std::vector<std::string> header{a.has("dt") ? "time[s]" : "timestep", "N", "<h>[m]"};
            for (const auto& kv : h.species) {
                typeList.push_back(kv.first);
                header.push_back("<h_" + std::to_string(kv.first) + ">[m]");
            }
            out = std::make_unique<Output>(a, header);
        }
        std::vector<std::string> row{timeOf(a, s.timestep), std::to_string(h.count), fmt(h.meanHeight)};
        for (int t : typeList) row.push_back(h.species.count(t) ? fmt(h.species.at(t).meanHeight) : "nan");
        out->row(row);
    });
    out->print();
    PlotSpec plot{a.has("dt") ? "time[s]" : "timestep", {"<h>[m]"}};
    for (int t : typeList) plot.y.push_back("<h_" + std::to_string(t) + ">[m]");
    plot.ylabel = "average height [m]";
    plot.title = "average particle height (Eq. 2.38)";
    out->plot(plot);
    return 0;
}

int segregation(int argc, char** argv) {
    const std::string cmd = "analyse segregation";
    auto p = parse(cmd, argc, argv, {"csv", "help"});
    if (p.args->flag("help")) return std::cout << segregationHelp << outputOptionsHelp, 0;
    const CliArgs& a = *p.args;
    a.rejectUnknown({"axis", "bottom", "dt", "out", "h5", "plot", "small", "medium", "large", "xsmall", "x", "window"});
    requireFiles(cmd, p);
    const std::vector<int> small = types(a, "small", cmd), large = types(a, "large", cmd);
    const bool ternary = a.has("medium");
    std::vector<int> medium = ternary ? types(a, "medium", cmd) : std::vector<int>{};
    if (ternary && (small.size() != 1 || medium.size() != 1 || large.size() != 1))
        throw UsageError("denseBed " + cmd + ": ternary (--medium) takes one type each for --small, --medium, --large");
    q::HeightCalculator calc(heightOptions(a));
    std::optional<q::SnapshotHeights> first;
    double xSmall = a.number("xsmall", -1.0);
    closures::segregation::TernaryComposition x;
    if (a.has("x")) {
        auto v = a.numbers("x");
        if (v.size() != 3) throw UsageError("denseBed " + cmd + ": --x expects s,m,l");
        x = {v[0], v[1], v[2]};
    }
    std::vector<std::string> header = ternary ? std::vector<std::string>{a.has("dt") ? "time[s]" : "timestep", "<h_s>[m]", "<h_m>[m]", "<h_l>[m]",
                                                                          "s_A", "s_B", "eta_s", "eta_m", "eta_l"}
                                              : std::vector<std::string>{a.has("dt") ? "time[s]" : "timestep", "<h_small>[m]",
                                                                         "<h_large>[m]", "x_small", "s"};
    Output out(a, header);
    std::vector<double> times, index;
    rd::DumpColumns cols{false, false, true, false};
    forEachSnapshot(p.files, cols, "segregation", [&](const rd::ParticleSnapshot& s) {
        auto h = calc.compute(s);
        if (!first) {
            first = h;
            if (!ternary && xSmall <= 0.0) xSmall = q::binarySegregation(h, small, large).xSmall;
            if (ternary && !(x.small > 0.0)) x = q::ternarySegregation(h, h, small[0], medium[0], large[0]).x;
        }
        const double t = a.has("dt") ? static_cast<double>(s.timestep) * a.number("dt") : static_cast<double>(s.timestep);
        times.push_back(t);
        if (ternary) {
            auto r = q::ternarySegregation(h, *first, small[0], medium[0], large[0], x);
            index.push_back(r.sA);
            out.row({timeOf(a, s.timestep), fmt(h.of(small[0]).meanHeight), fmt(h.of(medium[0]).meanHeight),
                     fmt(h.of(large[0]).meanHeight), fmt(r.sA), fmt(r.sB), fmt(r.etaSmall), fmt(r.etaMedium), fmt(r.etaLarge)});
        } else {
            auto r = q::binarySegregation(h, small, large, xSmall);
            index.push_back(r.s);
            out.row({timeOf(a, s.timestep), fmt(r.meanHeightSmall), fmt(r.meanHeightLarge), fmt(r.xSmall), fmt(r.s)});
        }
    });
    out.print();
    if (times.size() >= 2) {
        auto w = a.numbers("window", {times.front(), times.back()});
        if (w.size() != 2) throw UsageError("denseBed " + cmd + ": --window expects a,b");
        const double rate = closures::segregation::segregationRate(times, index, w[0], w[1]);
        std::cout << "# segregation rate d" << (ternary ? "s_A" : "s") << "/dt = " << fmt(rate) << (a.has("dt") ? " 1/s" : " 1/timestep")
                  << " over [" << fmt(w[0]) << ", " << fmt(w[1]) << "]\n";
    }
    PlotSpec plot{header[0], ternary ? std::vector<std::string>{"s_A", "s_B"} : std::vector<std::string>{"s"}};
    plot.ylabel = "segregation index";
    plot.title = ternary ? "ternary segregation (Eqs. 6.9-6.14)" : "binary segregation index (Eq. 2.40)";
    out.plot(plot);
    return 0;
}

int temperature(int argc, char** argv) {
    const std::string cmd = "analyse temperature";
    auto p = parse(cmd, argc, argv, {"csv", "help"});
    if (p.args->flag("help")) return std::cout << temperatureHelp << outputOptionsHelp, 0;
    const CliArgs& a = *p.args;
    a.rejectUnknown({"grid", "bounds", "density", "dt", "out", "h5", "plot"});
    requireFiles(cmd, p);
    q::TemperatureOptions o;
    auto g = a.numbers("grid", {1, 1, 1});
    if (g.size() != 3) throw UsageError("denseBed " + cmd + ": --grid expects nx,ny,nz");
    for (int k = 0; k < 3; ++k) o.cells[k] = static_cast<int>(g[k]);
    if (a.has("bounds")) {
        auto b = a.numbers("bounds");
        if (b.size() != 6) throw UsageError("denseBed " + cmd + ": --bounds expects xlo,xhi,ylo,yhi,zlo,zhi");
        o.boundsFromBox = false;
        for (int k = 0; k < 3; ++k) o.bounds[k] = {b[2 * k], b[2 * k + 1]};
    }
    o.density = a.number("density", 2526.0);
    Output out(a, {a.has("dt") ? "time[s]" : "timestep", "type", "N", "theta_local[J]", "theta_local[m2/s2]", "theta_global[J]",
                   "theta_global[m2/s2]"});
    auto fields = fieldWriter(a);
    forEachSnapshot(p.files, rd::DumpColumns{false, true, true, true}, "temperature", [&](const rd::ParticleSnapshot& s) {
        auto T = q::granularTemperature(s, o);
        for (const auto& kv : T.species)
            out.row({timeOf(a, s.timestep), std::to_string(kv.first), std::to_string(kv.second.count), fmt(kv.second.localJ),
                     fmt(kv.second.localM2s2), fmt(kv.second.globalJ), fmt(kv.second.globalM2s2)});
        if (fields) {
            // The local temperature per cell of the user grid (NaN where a species is absent).
            an::output::RectilinearGrid g;
            std::vector<double>* edges[3] = {&g.x, &g.y, &g.z};
            for (int k = 0; k < 3; ++k) {
                const auto b = o.boundsFromBox ? s.box[k] : o.bounds[k];
                for (int c = 0; c <= o.cells[k]; ++c) edges[k]->push_back(b[0] + (b[1] - b[0]) * c / o.cells[k]);
            }
            std::vector<std::pair<std::string, std::vector<double>>> f;
            for (const auto& kv : T.species) {
                f.emplace_back("theta_" + std::to_string(kv.first) + "[J]", kv.second.cellJ);
                f.emplace_back("theta_" + std::to_string(kv.first) + "[m2/s2]", kv.second.cellM2s2);
            }
            fields->snapshot(a.has("dt") ? static_cast<double>(s.timestep) * a.number("dt") : static_cast<double>(s.timestep), g, f);
        }
    });
    out.print();
    PlotSpec plot{a.has("dt") ? "time[s]" : "timestep", {"theta_local[m2/s2]", "theta_global[m2/s2]"}, "type"};
    plot.ylabel = "granular temperature [m2/s2]";
    plot.title = "granular temperature, local and global (Eqs. 2.41-2.44)";
    plot.logy = true;
    out.plot(plot);
    return 0;
}

int bubbles(int argc, char** argv) {
    const std::string cmd = "analyse bubbles";
    auto p = parse(cmd, argc, argv, {"csv", "help", "solids-fraction"});
    if (p.args->flag("help")) return std::cout << bubblesHelp << outputOptionsHelp, 0;
    const CliArgs& a = *p.args;
    a.rejectUnknown({"mesh", "grid", "axes", "contour", "orifice", "p", "min-area", "out", "h5", "plot"});
    requireFiles(cmd, p);
    if (a.has("mesh") == a.has("grid")) throw UsageError("denseBed " + cmd + ": give one of --mesh dir or --grid nx,ny,x0,x1,y0,y1");
    std::optional<rd::MeshGrid2D> meshGrid;
    rd::Grid2D grid;
    std::size_t nCells = 0;
    if (a.has("mesh")) {
        const std::string dir = a.word("mesh", "");
        std::stringstream ax(a.word("axes", "x,y"));
        std::string h, v;
        std::getline(ax, h, ',');
        std::getline(ax, v, ',');
        auto mesh = rd::readFoamMesh(dir);
        meshGrid = rd::pseudo2DGrid(mesh, rd::axisFromName(h, "--axes"), rd::axisFromName(v, "--axes"), dir);
        grid = meshGrid->grid;
        nCells = mesh.nCells();
    } else {
        auto g = a.numbers("grid");
        if (g.size() != 6) throw UsageError("denseBed " + cmd + ": --grid expects nx,ny,x0,x1,y0,y1");
        grid = rd::Grid2D::uniform(static_cast<int>(g[0]), static_cast<int>(g[1]), g[2], g[3], g[4], g[5]);
        nCells = grid.size();
    }
    q::BubbleOptions o;
    o.contour = a.number("contour", 0.8);
    if (a.has("orifice")) {
        auto v = a.numbers("orifice");
        if (v.size() != 2) throw UsageError("denseBed " + cmd + ": --orifice expects a,b");
        o.orificeCells = q::orificeCells(grid, v[0], v[1]);
    }
    const double minArea = a.number("min-area", 0.0);
    Output out(a, {"time[s]", "bubble", "cells", "area[m2]", "D_eq[m]", "x_c[m]", "y_c[m]", "<dP/dn>[Pa/m]", "orifice"});
    q::DetachmentTracker tracker;
    auto fields = fieldWriter(a);
    an::output::RectilinearGrid fieldGrid;
    if (fields) {
        // The plane axes become x, y of the XDMF grid; the depth is nominal (one cell as thick as the
        // smallest in-plane cell).
        fieldGrid.x = grid.xEdges;
        fieldGrid.y = grid.yEdges;
        double d = 1e300;
        for (int i = 0; i < grid.nx(); ++i) d = std::min(d, grid.dx(i));
        for (int j = 0; j < grid.ny(); ++j) d = std::min(d, grid.dy(j));
        fieldGrid.z = {-0.5 * d, 0.5 * d};
    }
    Progress progress("bubbles");
    for (const std::string& file : p.files) {
        progress.tick(static_cast<std::size_t>(&file - p.files.data()) + 1, p.files.size());
        const double t = rd::foamTimeOfField(file);
        auto toGrid = [&](const std::string& path) {
            auto v = rd::readFoamScalarField(path).forCells(nCells, path);
            return meshGrid ? meshGrid->toGrid(v) : v;
        };
        auto eps = toGrid(file);
        if (a.flag("solids-fraction"))
            for (double& e : eps) e = 1.0 - e;
        std::vector<double> pressure;
        if (a.has("p")) pressure = toGrid(file.substr(0, file.find_last_of('/') + 1) + a.word("p", "p"));
        auto f = q::detectBubbles(grid, eps, o, a.has("p") ? &pressure : nullptr);
        int shown = 0;
        for (const auto& b : f.bubbles) {
            if (b.area < minArea) continue;
            out.row({fmt(t), std::to_string(shown++), std::to_string(b.cells), fmt(b.area), fmt(b.equivalentDiameter), fmt(b.centroidX),
                     fmt(b.centroidY), fmt(b.meanNormalPressureGradient), b.touchesOrifice ? "yes" : "no"});
        }
        if (!o.orificeCells.empty()) tracker.add(t, f);
        if (fields) {
            std::vector<double> label(f.label.begin(), f.label.end());
            std::vector<std::pair<std::string, std::vector<double>>> fl{{file.substr(file.find_last_of('/') + 1), eps}, {"bubble", label}};
            if (a.has("p")) fl.emplace_back(a.word("p", "p"), pressure);
            fields->snapshot(t, fieldGrid, fl);
        }
    }
    out.print();
    for (const auto& d : tracker.detachments())
        std::cout << "# detachment at t = " << fmt(d.time) << " s (attached at " << fmt(d.previousTime) << " s), D_eq = "
                  << fmt(d.bubble.equivalentDiameter) << " m\n";
    if (!o.orificeCells.empty() && tracker.detachments().empty()) std::cout << "# no detachment in these frames\n";
    PlotSpec plot{"time[s]", {"D_eq[m]"}};
    plot.style = "points";
    plot.ylabel = "bubble equivalent diameter [m]";
    plot.title = "bubbles at eps = " + fmt(o.contour) + " (D_eq = sqrt(4A/pi))";
    out.plot(plot);
    return 0;
}

int spectrum(int argc, char** argv) {
    const std::string cmd = "analyse spectrum";
    auto p = parse(cmd, argc, argv, {"csv", "help"});
    if (p.args->flag("help")) return std::cout << spectrumHelp << outputOptionsHelp, 0;
    const CliArgs& a = *p.args;
    a.rejectUnknown({"time", "column", "from", "detrend", "out", "h5", "plot"});
    requireFiles(cmd, p);
    if (p.files.size() != 1) throw UsageError("denseBed " + cmd + ": expected one CSV file");
    const q::Detrend detrend = q::parseDetrend(a.word("detrend", "mean"));  // names the valid words
    // A CSV table, or an HDF5 series written by --h5.
    const std::string& in = p.files[0];
    an::output::CsvTable table;
    if (in.size() > 3 && in.substr(in.size() - 3) == ".h5") {
        auto h = an::output::readHdf5Series(in);
        table.header = h.header;
        table.columns = h.columns;
    } else {
        table = an::output::readCsv(in);
    }
    const auto& tAll = table.column(a.word("time", "0"));
    const auto& xAll = table.column(a.word("column", "1"));
    const double from = a.number("from", -1e300);
    std::vector<double> t, x;
    for (std::size_t i = 0; i < tAll.size(); ++i)
        if (tAll[i] >= from) {
            t.push_back(tAll[i]);
            x.push_back(xAll[i]);
        }
    const double dt = q::uniformInterval(t);
    auto s = q::amplitudeSpectrum(x, dt, detrend);
    std::vector<std::vector<std::string>> spectrumRows;
    for (std::size_t k = 0; k < s.frequency.size(); ++k) spectrumRows.push_back({fmt(s.frequency[k], 10), fmt(s.amplitude[k], 10)});
    const std::vector<std::string> spectrumHeader{"frequency[Hz]", "amplitude"};
    if (a.has("out")) {
        an::output::CsvWriter w(a.word("out", ""), spectrumHeader);
        for (std::size_t k = 0; k < s.frequency.size(); ++k) w.row(std::vector<double>{s.frequency[k], s.amplitude[k]});
    }
    if (a.has("h5")) an::output::Hdf5SeriesWriter(a.word("h5", ""), spectrumHeader).rows(spectrumRows);
    Table tab({"samples", "dt[s]", "df[Hz]", "f_dominant[Hz]", "f_refined[Hz]", "amplitude"});
    tab.addRow({std::to_string(x.size()), fmt(dt), fmt(s.frequency[1]), fmt(s.dominantFrequency), fmt(s.refinedFrequency),
                fmt(s.dominantAmplitude)});
    tab.print(a.flag("csv"));
    if (a.has("plot")) {
        PlotSpec plot{"frequency[Hz]", {"amplitude"}};
        plot.title = "amplitude spectrum, dominant " + fmt(s.refinedFrequency) + " Hz" +
                     (detrend == q::Detrend::Mean ? "" : std::string(" (detrend ") + q::detrendName(detrend) + ")");
        plotTable(a.word("plot", ""), spectrumHeader, spectrumRows, plot);
    }
    return 0;
}

int diaCommand(int argc, char** argv) {
    const std::string cmd = "analyse dia";
    auto p = parse(cmd, argc, argv, {"csv", "help", "bubbles"});
    if (p.args->flag("help")) return std::cout << diaHelp, 0;
    const CliArgs& a = *p.args;
    a.rejectUnknown({"small", "large", "medium", "cell", "scale", "crop", "xsmall", "calibration", "abc", "classes", "out", "h5",
                     "bubble-window", "bubble-seed", "bubble-edge", "bubble-void", "bubble-min", "bubble-image", "ternary-small",
                     "ternary-large"});
    requireFiles(cmd, p);
    std::vector<an::dia::ColourClass> classes = an::dia::table32Classes();
    if (a.has("classes")) {
        classes.clear();
        std::stringstream ss(a.word("classes", ""));
        std::string item;
        while (std::getline(ss, item, ';'))
            if (!item.empty()) classes.push_back(an::dia::parseColourClass(item));
    }
    an::dia::DiaGridOptions o;
    auto cell = a.numbers("cell", {120, 120});
    if (cell.size() != 2) throw UsageError("denseBed " + cmd + ": --cell expects w,h");
    o.cellWidth = static_cast<int>(cell[0]);
    o.cellHeight = static_cast<int>(cell[1]);
    o.metresPerPixel = a.number("scale", 1.0);
    if (a.has("crop")) {
        auto c = a.numbers("crop");
        if (c.size() != 4) throw UsageError("denseBed " + cmd + ": --crop expects l,t,r,b");
        o.cropLeft = static_cast<int>(c[0]);
        o.cropTop = static_cast<int>(c[1]);
        o.cropRight = static_cast<int>(c[2]);
        o.cropBottom = static_cast<int>(c[3]);
    }
    std::optional<an::dia::BinaryCalibration> cal;
    std::optional<an::dia::TernaryCalibration> ternaryCal;
    const std::string kind = a.word("calibration", "none");
    if (kind == "ternary") {
        if (!a.has("medium")) throw UsageError("denseBed " + cmd + ": --calibration ternary needs --medium");
        ternaryCal.emplace();
        if (a.has("ternary-small")) ternaryCal->small = an::dia::parseSpeciesFit(a.word("ternary-small", ""), true);
        if (a.has("ternary-large")) ternaryCal->large = an::dia::parseSpeciesFit(a.word("ternary-large", ""), false);
    } else if (kind != "none") {
        if (kind != "text" && kind != "alternative")
            throw UsageError("denseBed " + cmd + ": --calibration expects none, text, alternative or ternary, got '" + kind + "'");
        if (a.has("medium")) throw UsageError("denseBed " + cmd + ": with --medium the calibration is 'ternary', got '" + kind + "'");
        cal.emplace();
        cal->form = kind == "text" ? an::dia::BinaryCalibration::Form::Text : an::dia::BinaryCalibration::Form::Alternative;
        auto abc = a.numbers("abc", {0.45, -5.97, 0.8});
        if (abc.size() != 3) throw UsageError("denseBed " + cmd + ": --abc expects a,b,c");
        cal->a = abc[0];
        cal->b = abc[1];
        cal->c = abc[2];
    }
    const int small = an::dia::classIndex(classes, a.word("small", "green"));
    const int large = an::dia::classIndex(classes, a.word("large", "blue"));
    const bool ternary = a.has("medium");
    const int medium = ternary ? an::dia::classIndex(classes, a.word("medium", "")) : -1;
    const bool removeBubbles = a.flag("bubbles");
    an::dia::BubbleRemovalOptions bo;
    bo.window = static_cast<int>(a.number("bubble-window", bo.window));
    bo.seedFraction = a.number("bubble-seed", bo.seedFraction);
    bo.edgeFraction = a.number("bubble-edge", bo.edgeFraction);
    bo.voidValue = a.number("bubble-void", bo.voidValue);
    bo.minPixels = static_cast<std::size_t>(std::max(0.0, a.number("bubble-min", 0.0)));
    for (const char* k : {"bubble-window", "bubble-seed", "bubble-edge", "bubble-void", "bubble-min", "bubble-image"})
        if (a.has(k) && !removeBubbles) throw UsageError("denseBed " + cmd + ": --" + k + " needs --bubbles");
    std::vector<std::string> header = ternary ? std::vector<std::string>{"image", "<h_s>", "<h_m>", "<h_l>", "x_s", "x_m", "x_l", "s_A", "s_B"}
                                              : std::vector<std::string>{"image", "cells", "<h_small>", "<h_large>", "x_large", "s"};
    if (removeBubbles) header.insert(header.end(), {"bubbles", "bubble_area[px]"});
    Output out(a, header);
    auto fields = fieldWriter(a);
    Progress progress("dia");
    for (std::size_t n = 0; n < p.files.size(); ++n) {
        progress.tick(n + 1, p.files.size());
        const std::string& file = p.files[n];
        const auto image = rd::readImage(file);
        std::optional<an::dia::BubbleMask> mask;
        if (removeBubbles) {
            mask = an::dia::detectImageBubbles(image, classes, o, bo);
            if (a.has("bubble-image")) {
                std::string path = a.word("bubble-image", "");
                if (p.files.size() > 1) {
                    const auto dot = path.find_last_of('.');
                    path = path.substr(0, dot) + "_" + std::to_string(n) + (dot == std::string::npos ? "" : path.substr(dot));
                }
                rd::Image shown(mask->width, mask->height);
                for (int y = 0; y < mask->height; ++y)
                    for (int x = 0; x < mask->width; ++x)
                        if (!mask->at(mask->left + x, mask->top + y))
                            std::copy_n(image.pixel(mask->left + x, mask->top + y), 3, shown.pixel(x, y));
                rd::writePng(path, shown);
            }
        }
        auto g = an::dia::analyseImage(image, classes, o, mask ? &*mask : nullptr);
        std::vector<std::string> row;
        if (ternary) {
            auto r = an::dia::diaTernarySegregation(g, small, medium, large, -1.0, -1.0, -1.0, ternaryCal);
            row = {file, fmt(r.meanHeightSmall), fmt(r.meanHeightMedium), fmt(r.meanHeightLarge), fmt(r.xSmall), fmt(r.xMedium),
                   fmt(r.xLarge), fmt(r.sA), fmt(r.sB)};
            if (r.clippedCells)
                std::cerr << "denseBed " << cmd << ": " << file << ": " << r.clippedCells
                          << " cells with calibrated x_s + x_l > 1 were scaled to sum to 1 (check the ternary fits)\n";
        } else {
            auto r = an::dia::diaBinarySegregation(g, small, large, cal, a.number("xsmall", -1.0));
            row = {file, std::to_string(g.columns) + "x" + std::to_string(g.rows), fmt(r.meanHeightSmall), fmt(r.meanHeightLarge),
                   fmt(r.overallLargeFraction), fmt(r.s)};
        }
        if (mask) row.insert(row.end(), {std::to_string(mask->areas.size()), std::to_string(mask->pixels)});
        out.row(row);
        if (fields) {
            // Cells in metres from the bottom-left of the crop (heights as in the table).
            an::output::RectilinearGrid fg;
            for (int i = 0; i <= g.columns; ++i)
                fg.x.push_back((i < g.columns ? g.cells[static_cast<std::size_t>(i)].left : g.cells[static_cast<std::size_t>(g.columns - 1)].right) -
                               o.cropLeft);
            const int bottom = o.cropBottom < 0 ? image.height : o.cropBottom;
            for (int j = 0; j <= g.rows; ++j)
                fg.y.push_back(bottom - (j < g.rows ? g.cells[static_cast<std::size_t>(j * g.columns)].bottom
                                                    : g.cells[static_cast<std::size_t>((g.rows - 1) * g.columns)].top));
            for (auto* v : {&fg.x, &fg.y})
                for (double& e : *v) e *= o.metresPerPixel;
            fg.z = {0.0, o.cellWidth * o.metresPerPixel};
            std::vector<double> V, B;
            std::vector<std::vector<double>> xApp(g.classNames.size());
            for (const auto& c : g.cells) {
                V.push_back(static_cast<double>(c.particlePixels));
                B.push_back(static_cast<double>(c.bubblePixels));
                for (std::size_t k = 0; k < xApp.size(); ++k) xApp[k].push_back(c.apparentFraction(k));
            }
            std::vector<std::pair<std::string, std::vector<double>>> fl{{"particlePixels", V}, {"bubblePixels", B}};
            for (std::size_t k = 0; k < xApp.size(); ++k) fl.emplace_back("x_app_" + g.classNames[k], xApp[k]);
            fields->snapshot(static_cast<double>(n), fg, fl);
        }
    }
    out.print();
    return 0;
}

int render(int argc, char** argv) {
    const std::string cmd = "analyse render";
    auto p = parse(cmd, argc, argv, {"help", "no-shading"});
    if (p.args->flag("help")) return std::cout << renderHelp, 0;
    const CliArgs& a = *p.args;
    a.rejectUnknown({"image", "snapshot", "ppm", "axes", "colours"});
    requireFiles(cmd, p);
    if (!a.has("image")) throw UsageError("denseBed " + cmd + ": option --image is required");
    an::dia::RenderOptions o;
    o.pixelsPerMetre = a.number("ppm", 4000.0);
    o.shading = !a.flag("no-shading");
    std::stringstream ax(a.word("axes", "x,z"));
    std::string h, v;
    std::getline(ax, h, ',');
    std::getline(ax, v, ',');
    o.horizontalAxis = rd::axisFromName(h, "--axes");
    o.verticalAxis = rd::axisFromName(v, "--axes");
    if (o.horizontalAxis == o.verticalAxis) throw UsageError("denseBed " + cmd + ": --axes must name two different axes");
    if (a.has("colours")) {
        // "1=green,2=blue" or "1=0,200,0,2=blue": a token without '=' continues an r,g,b triple.
        std::stringstream ss(a.word("colours", ""));
        std::string tok;
        std::vector<std::string> entries;
        while (std::getline(ss, tok, ',')) {
            if (tok.find('=') != std::string::npos || entries.empty()) entries.push_back(tok);
            else entries.back() += "," + tok;
        }
        for (const auto& e : entries) {
            auto eq = e.find('=');
            int type = 0;
            try {
                type = eq == std::string::npos ? 0 : std::stoi(e.substr(0, eq));
            } catch (const std::exception&) {
                type = 0;
            }
            if (type < 1) throw UsageError("denseBed " + cmd + ": --colours expects type=colour with type >= 1, got '" + e + "'");
            o.colours[type] = an::dia::colourFromName(e.substr(eq + 1));
        }
    }
    const auto k = static_cast<std::size_t>(a.number("snapshot", 0));
    rd::LiggghtsDumpReader r(p.files[0], rd::DumpColumns{false, false, true, false});
    rd::ParticleSnapshot s;
    for (std::size_t i = 0; i <= k; ++i)
        if (!r.next(s)) throw an::AnalysisError(p.files[0] + ": has " + std::to_string(i) + " snapshots, --snapshot " + std::to_string(k) + " asked");
    auto img = an::dia::renderSnapshot(s, o);
    const std::string path = a.word("image", "");
    if (path.size() > 4 && (path.substr(path.size() - 4) == ".jpg" || path.substr(path.size() - 5) == ".jpeg")) rd::writeJpeg(path, img);
    else rd::writePng(path, img);
    std::cout << "wrote " << path << " (" << img.width << " x " << img.height << " px, timestep " << s.timestep << ", " << s.size()
              << " particles)\n";
    return 0;
}

}  // namespace

int analyseCommand(int argc, char** argv) {
    if (argc < 1 || std::string(argv[0]) == "--help" || std::string(argv[0]) == "-h") {
        std::cout << usage;
        return argc < 1 ? 2 : 0;
    }
    const std::string what = argv[0];
    try {
        if (what == "heights") return heights(argc - 1, argv + 1);
        if (what == "segregation") return segregation(argc - 1, argv + 1);
        if (what == "temperature") return temperature(argc - 1, argv + 1);
        if (what == "bubbles") return bubbles(argc - 1, argv + 1);
        if (what == "spectrum") return spectrum(argc - 1, argv + 1);
        if (what == "dia") return diaCommand(argc - 1, argv + 1);
        if (what == "render") return render(argc - 1, argv + 1);
    } catch (const an::AnalysisError& e) {
        std::cerr << "denseBed analyse " << what << ": " << e.what() << '\n';
        return 1;
    }
    throw UsageError("denseBed analyse: unknown quantity '" + what +
                     "' (valid: heights, segregation, temperature, bubbles, spectrum, dia, render)");
}

}  // namespace denseBed::cli
