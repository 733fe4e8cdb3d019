#!/usr/bin/python3
"""Post-processing of the ch3-dia-verification run (called by Allrun; run with /usr/bin/python3).

    analyse.py <run dir> <results dir> <t_min [s]> <variant>

From run/<variant>/bed/post/bed.dump (type 1 = 1.5 mm, type 2 = 2.5 mm), every snapshot:
  1. exact s(t) from the particles: `denseBed analyse segregation` (Eq. 2.40, x_small = the bed's own
     volume fraction) -> the s_exact column;
  2. a front-view image: `denseBed analyse render` (1.5 mm green, 2.5 mm blue, 4000 px/m: 6 px across
     a 1.5 mm particle as the thesis camera, Table 3.1) of the snapshot alone (the dump is split into one
     file per snapshot first, so each render reads only its own);
  3. DIA on the images: `denseBed analyse dia` (HSV, Table 3.2 classes, cells, Eq. 3.21 apparent
     fraction, the binary calibration Eq. 3.15 with the thesis' 1.5/2.5 mm coefficients, Eq. 3.19
     heights, s with the known x_small), in the settings listed in SETTINGS; the first is the headline;
  4. spectra of s_DIA and s_exact from t_min (`denseBed analyse spectrum --detrend linear`: the
     least-squares line is removed first, since s rises over the window and its trend would otherwise
     fill the lowest bins): dominant frequencies; the mean-only ones as *_meanonly for comparison.
Writes summary.csv, segregation.csv (t, s_exact, s_DIA of every setting, x_large), spectrum_*.csv,
segregation.png (s(t) of both) and snapshots.png (four of the renders).
"""
import csv
import io
import json
import math
import os
import re
import subprocess
import sys

run, out, tmin, variant = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
case = os.path.join(run, "bed")
frames_dir = os.path.join(run, "frames")
os.makedirs(out, exist_ok=True)
PPM = 4000.0                         # pixels per metre of the renders
X_SMALL = None                       # set from the case (volume fraction of the 1.5 mm species)
# name -> (cell [mm], calibration, bubble removal); the first is the headline (dia_mean_abs_dev)
SETTINGS = [("text", 15, "text", True), ("none", 15, "none", True), ("alternative", 15, "alternative", True),
            ("text_nobubbles", 15, "text", False), ("text_30mm", 30, "text", True)]


def cli(args):
    r = subprocess.run(["denseBed", "analyse", *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("analyse.py: denseBed analyse %s failed:\n%s" % (args[0], r.stderr))
    return r.stdout


def table(text):
    return list(csv.DictReader(io.StringIO("\n".join(l for l in text.splitlines() if l and not l.startswith("#")))))


def mean(v):
    v = [x for x in v if x == x]
    return sum(v) / len(v) if v else float("nan")


def finished():
    log = os.path.join(case, "log.denseDemFoam")
    return os.path.exists(log) and any(line.startswith("End") for line in open(log))


par = json.load(open(os.path.join(case, "caseParameters.json")))
X_SMALL = par["volumeFractions"][0]
dt = par["demDt"]

# 0. split the dump into one file per snapshot, streaming (the full variant's dump is gigabytes); a run
#    still going: without its last, maybe partial, snapshot
os.makedirs(frames_dir, exist_ok=True)
steps, dumps = [], []


def split(path):
    current, lines, expect = None, [], None
    with open(path) as fh:
        for line in fh:
            if line.startswith("ITEM: TIMESTEP"):
                if current is not None:
                    yield current, lines
                current, lines = None, [line]
                expect = "step"
                continue
            lines.append(line)
            if expect == "step":
                current, expect = int(line), None
    if current is not None and finished():
        yield current, lines


for step, lines in split(os.path.join(case, "post", "bed.dump")):
    if step in steps:                # a resumed run repeats the snapshot of its restart step
        continue
    path = os.path.join(frames_dir, "snap_%09d.dump" % step)
    if not os.path.exists(path):
        with open(path, "w") as f:
            f.writelines(lines)
    steps.append(step)
    dumps.append(path)
if not dumps:
    raise SystemExit("analyse.py: %s has no complete particle snapshot yet" % case)
times = [s * dt for s in steps]

# 1. exact s from the particles (the bed's own small-volume fraction, that of the first snapshot)
exact = table(cli(["segregation", *dumps, "--small", "1", "--large", "2", "--axis", "y", "--bottom", "0",
                   "--dt", repr(dt), "--csv"]))
s_exact = [float(r["s"]) for r in exact]

# 2. renders (front view: the viewer at z = 0; heights from the box bottom = the image bottom)
images = []
for step, path in zip(steps, dumps):
    png = os.path.join(frames_dir, "frame_%09d.png" % step)
    if not os.path.exists(png):
        cli(["render", path, "--axes", "x,y", "--ppm", repr(PPM), "--colours", "1=green,2=blue", "--image", png])
    images.append(png)

# 3. DIA on every image, per setting
dia = {}
for name, cell_mm, calibration, bubbles in SETTINGS:
    cell = round(cell_mm * 1e-3 * PPM)
    args = ["dia", *images, "--small", "green", "--large", "blue", "--cell", "%d,%d" % (cell, cell),
            "--scale", repr(1 / PPM), "--xsmall", repr(X_SMALL), "--calibration", calibration, "--csv"]
    if bubbles:
        args.append("--bubbles")
    rows = {os.path.basename(r["image"]): r for r in table(cli(args))}
    dia[name] = [(float(rows[os.path.basename(p)]["s"]), float(rows[os.path.basename(p)]["x_large"])) for p in images]

# segregation.csv: the time series
with open(os.path.join(out, "segregation.csv"), "w") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["time[s]", "s_exact"] + ["s_dia_%s" % n for n, *_ in SETTINGS] + ["x_large_dia_%s" % n for n, *_ in SETTINGS])
    for k, t in enumerate(times):
        w.writerow(["%.6g" % t, "%.6g" % s_exact[k]] + ["%.6g" % dia[n][k][0] for n, *_ in SETTINGS] +
                   ["%.6g" % dia[n][k][1] for n, *_ in SETTINGS])

# 4. spectra from t_min (the CLI: n-point FFT of the detrended signal, dominant bin refined); the linear
#    trend is removed (--detrend linear): s(t) of a segregating bed climbs over the window
def spectrum(column, tag, detrend="linear"):
    """(dominant bin [Hz], parabolic refinement [Hz]) of a column of segregation.csv from t_min."""
    args = ["spectrum", os.path.join(out, "segregation.csv"), "--time", "time[s]", "--column", column,
            "--from", repr(tmin), "--detrend", detrend, "--csv"]
    if detrend == "linear":
        args += ["--out", os.path.join(out, "spectrum_%s.csv" % tag)]
    rows = table(cli(args))
    return float(rows[0]["f_dominant[Hz]"]), float(rows[0]["f_refined[Hz]"])


window = [k for k, t in enumerate(times) if t >= tmin - 1e-9]
summary = [("quantity", "value", "unit")]
row = lambda q, v, u: summary.append((q, v if isinstance(v, str) else ("%.6g" % v), u))
for n, *_ in SETTINGS:
    dev = [abs(dia[n][k][0] - s_exact[k]) for k in window]
    suffix = "" if n == SETTINGS[0][0] else "_" + n
    row("dia_mean_abs_dev" + suffix, mean(dev), "-")
nan2 = (float("nan"), float("nan"))
f_dia = spectrum("s_dia_%s" % SETTINGS[0][0], "dia") if len(window) > 2 else nan2
f_exact = spectrum("s_exact", "exact") if len(window) > 2 else nan2
row("dominant_freq_dia", f_dia[0], "Hz")
row("dominant_freq_exact", f_exact[0], "Hz")
row("dominant_freq_dia_refined", f_dia[1], "Hz")
row("dominant_freq_exact_refined", f_exact[1], "Hz")
# the same with only the mean removed (what this tutorial reported before --detrend existed)
row("dominant_freq_dia_meanonly", (spectrum("s_dia_%s" % SETTINGS[0][0], "dia", "mean") if len(window) > 2 else nan2)[0], "Hz")
row("dominant_freq_exact_meanonly", (spectrum("s_exact", "exact", "mean") if len(window) > 2 else nan2)[0], "Hz")
tw = times[window[-1]] - times[window[0]] + par["dump"] if window else float("nan")
row("frequency_resolution", 1 / tw if tw > 0 else float("nan"), "Hz")
row("dia_mean_bias", mean([dia[SETTINGS[0][0]][k][0] - s_exact[k] for k in window]), "-")
row("s_mean_exact", mean([s_exact[k] for k in window]), "-")
row("s_mean_dia", mean([dia[SETTINGS[0][0]][k][0] for k in window]), "-")
for n, *_ in SETTINGS[:3]:
    row("x_large_dia_mean_%s" % n, mean([dia[n][k][1] for k in window]), "-")
row("x_large_actual", par["volumeFractions"][1], "-")
if len(window) > 2:
    se, sd = [s_exact[k] for k in window], [dia[SETTINGS[0][0]][k][0] for k in window]
    me, md = mean(se), mean(sd)
    cov = sum((a - me) * (b - md) for a, b in zip(se, sd))
    var = math.sqrt(sum((a - me) ** 2 for a in se) * sum((b - md) ** 2 for b in sd))
    row("dia_exact_correlation", cov / var if var > 0 else float("nan"), "-")
row("frames", len(images), "-")
row("snapshots", len(dumps), "-")
row("frames_analysed_from_t_min", len(window), "-")
row("t_min", tmin, "s")
row("t_reached", times[-1], "s")
row("snapshot_interval", par["dump"], "s")
row("N_1.5mm", par["counts"][0], "-")
row("N_2.5mm", par["counts"][1], "-")
row("x_small", X_SMALL, "-")
row("width", par["width"], "m")
row("depth", par["depth"], "m")
row("h0", par["h0"], "m")
row("U", par["U"], "m/s")
row("k_n", par["kn"], "N/m")
row("dt_DEM", par["demDt"], "s")
row("dt_flow", par["flowDt"], "s")
row("render_ppm", PPM, "1/m")
row("dia_cell", SETTINGS[0][1] * 1e-3, "m")
timing = os.path.join(run, "timing.csv")
if os.path.exists(timing):
    wall = sum(float(l.split(",")[1]) for l in open(timing) if l.strip())
    row("wall_time_total", "%.0f" % wall, "s")
log = open(os.path.join(case, "log.denseDemFoam")).read()
total, last = 0.0, 0.0
for m in re.finditer(r"^ExecutionTime = ([0-9.e+-]+) s", log, re.M):
    x = float(m.group(1))
    total, last = (total + last, x) if x < last else (total, x)
cpu = total + last
row("cpu_solver", "%.1f" % cpu, "s")
if cpu > 0 and variant != "smoke":
    rate = sum(par["counts"]) * times[-1] / dt / cpu
    row("particle_steps_per_cpu_s", rate, "1/s")
    # projected from this run's throughput: thesis S3.4 Case A, 45,660 particles, 50 s, DEM step 2.5e-6 s
    row("projected_full_cpu", 45660 * 50.0 / 2.5e-6 / rate / 3600, "h")
with open(os.path.join(out, "summary.csv"), "w") as f:
    csv.writer(f, lineterminator="\n").writerows(summary)
for q, v, u in summary[1:]:
    print("  %-32s %14s %s" % (q, v, u))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.image as mpimg
except ImportError:
    print("analyse.py: no matplotlib for %s: the CSV results are complete, no figure" % sys.executable)
    sys.exit(0)
values = {q: v for q, v, _ in summary[1:]}
fig, ax = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [2, 1]})
ax[0].plot(times, s_exact, "k-", lw=1.5, label="exact (particles)")
for (n, cell_mm, calibration, bubbles), style in zip(SETTINGS, ["-", ":", ":", "--", "-."]):
    ax[0].plot(times, [x[0] for x in dia[n]], style, lw=1,
               label="DIA %d mm cells, calibration %s%s" % (cell_mm, calibration, ", bubbles removed" if bubbles else ""))
ax[0].axvline(tmin, color="grey", lw=0.8, ls=":")
ax[0].set_xlabel("time [s]")
ax[0].set_ylabel("segregation index s")
ax[0].set_title("mean |s_DIA - s_exact| from %g s: %s (headline setting)" % (tmin, values.get("dia_mean_abs_dev")), fontsize=9)
ax[0].grid(True, alpha=0.3)
ax[0].legend(fontsize=7)
for tag, style in (("exact", "k-"), ("dia", "C0-")):
    p = os.path.join(out, "spectrum_%s.csv" % tag)
    if os.path.exists(p):
        rows = [r for r in csv.reader(open(p))][1:]
        ax[1].plot([float(r[0]) for r in rows], [float(r[1]) for r in rows], style, lw=1,
                   label="%s, dominant %s Hz" % (tag, values.get("dominant_freq_%s" % tag)))
ax[1].set_xlabel("frequency [Hz]")
ax[1].set_ylabel("amplitude of s")
ax[1].set_title("spectra from %g s, linear trend removed" % tmin, fontsize=9)
ax[1].grid(True, alpha=0.3)
ax[1].legend(fontsize=7)
fig.suptitle("%d x 1.5 mm + %d x 2.5 mm glass, %g m wide, U = %g m/s, %s variant" %
             (par["counts"][0], par["counts"][1], par["width"], par["U"], variant), fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(out, "segregation.png"), dpi=110)
# four renders: the first frame and three from t_min on, cropped to twice the settled bed height
pick = sorted(set([0] + [window[int(i * (len(window) - 1) / 2)] for i in range(3)] if window else [0]))
fig, ax = plt.subplots(1, len(pick), figsize=(2.6 * len(pick), 4.5))
ax = ax if len(pick) > 1 else [ax]
for a_, k in zip(ax, pick):
    img = mpimg.imread(images[k])
    rows_px = min(img.shape[0], int(3 * par["h0"] * PPM))
    a_.imshow(img[img.shape[0] - rows_px:], extent=[0, par["width"], 0, rows_px / PPM])
    a_.set_title("t = %.2f s\ns = %.3f, DIA %.3f" % (times[k], s_exact[k], dia[SETTINGS[0][0]][k][0]), fontsize=8)
    a_.set_xlabel("x [m]")
ax[0].set_ylabel("y [m]")
fig.tight_layout()
fig.savefig(os.path.join(out, "snapshots.png"), dpi=110)
print("wrote", os.path.join(out, "segregation.png"), "and", os.path.join(out, "snapshots.png"))
