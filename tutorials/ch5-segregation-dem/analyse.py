#!/usr/bin/python3
"""Post-processing of the ch5-segregation-dem runs (called by Allrun; run with /usr/bin/python3).

    analyse.py <run dir> <results dir> <velocities, e.g. 1.72,2.57> <t_min [s]> <t_end [s]> <variant>

Per velocity U (run/<variant>/U<U>/post/bed.dump; type 1 = 2.5 mm, type 2 = 3.5 mm):
  * `denseBed analyse heights`: the mean height of the whole bed and per species (Eq. 2.38) per snapshot;
  * `denseBed analyse segregation` (thesis Eq. 2.40, x_small = 0.5 prescribed: the 50/50 mixture by
    volume): <h> per species and s(t), and the segregation rate, the least-squares slope of s(t) over
    --window t_min,t_end (the closures' segregationRate) -> seg_rate_<U>; the window is cut to the last
    snapshot when the run has not reached t_end yet (a run still going, or --end);
  * `denseBed analyse spectrum --detrend linear` of s(t) from t_min: the dominant frequency of the
    fluctuation of s about its trend (with the mean only removed the trend fills the lowest bins);
  * time means over the fit window: s_mean_<U>, h_mean_<d>_<U>, h_mean_bed_<U>; the slopes of the two
    halves of the window (does s still rise at the end?).
Writes summary.csv (quantity,value,unit), segregation_<U>.csv (time, <h> per species and of the bed, s),
spectrum_<U>.csv, segregation.png (s(t) with the fitted lines, spectra) and heights.png (<h> per species).
"""
import csv
import glob
import io
import math
import json
import os
import re
import subprocess
import sys

run, out, vel, tmin, tend, variant = sys.argv[1], sys.argv[2], sys.argv[3].split(","), float(sys.argv[4]), float(sys.argv[5]), sys.argv[6]
os.makedirs(out, exist_ok=True)
X_SMALL = 0.5                                              # Case D: 50/50 by volume
FULL_PARTICLES, FULL_TIME, FULL_DEM_DT = 33773, 60.0, 5e-6   # the full variant (Case D w = 0.15, README)
EPS = 1e-7


def finished(case):
    log = os.path.join(case, "log.denseDemFoam")
    return os.path.exists(log) and any(line.startswith("End") for line in open(log, errors="replace"))


def complete_dump(case):
    """post/bed.dump, or (run still going) a copy without its last, maybe half-written, snapshot: streamed,
    the full variant's dump is gigabytes."""
    path = os.path.join(case, "post", "bed.dump")
    if finished(case):
        return path, None
    size, cut, block = os.path.getsize(path), -1, 1 << 20
    with open(path, "rb") as fh:
        pos = size
        while pos > 0 and cut < 0:
            start = max(0, pos - block - 32)
            fh.seek(start)
            k = fh.read(pos - start).rfind(b"ITEM: TIMESTEP")
            cut = start + k if k >= 0 else -1
            pos = start
        tmp = os.path.join(case, "post", "bed.complete.dump")
        with open(tmp, "wb") as to:
            fh.seek(0)
            left = max(cut, 0)
            while left > 0:
                chunk = fh.read(min(left, 1 << 24))
                to.write(chunk)
                left -= len(chunk)
    return tmp, tmp


def cli(args):
    r = subprocess.run(["denseBed", "analyse", *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("analyse.py: denseBed analyse %s failed:\n%s" % (" ".join(args[:2]), r.stderr))
    return r.stdout


def table(text):
    return list(csv.DictReader(io.StringIO("\n".join(l for l in text.splitlines() if l and not l.startswith("#")))))


def mean(v):
    return sum(v) / len(v) if v else float("nan")


def slope(t, s):
    """least-squares slope (what closures::segregation::segregationRate computes)"""
    if len(t) < 2:
        return float("nan")
    tm, sm = mean(t), mean(s)
    den = sum((a - tm) ** 2 for a in t)
    return sum((a - tm) * (b - sm) for a, b in zip(t, s)) / den if den > 0 else float("nan")


def cpu_seconds(case):
    """(sum of the solver's ExecutionTime over the chunks of the log (it restarts from 0 on a resume), the
    bed time the solver reached (its last 'Time ='), the bed time it started from)"""
    log = open(os.path.join(case, "log.denseDemFoam"), errors="replace").read()
    total, last = 0.0, 0.0
    for m in re.finditer(r"^ExecutionTime = ([0-9.e+-]+) s", log, re.M):
        x = float(m.group(1))
        if x < last:
            total += last
        last = x
    times = [float(x) for x in re.findall(r"^Time = ([0-9.e+-]+)$", log, re.M)]
    return total + last, (max(times) if times else 0.0)


def time_shares(case):
    """the solver's last 'time DEM a%, mapping b%, gas c%' (shares of the run so far)"""
    m = None
    for m in re.finditer(r"time DEM ([0-9.e+-]+)%, mapping ([0-9.e+-]+)%, gas ([0-9.e+-]+)%",
                         open(os.path.join(case, "log.denseDemFoam"), errors="replace").read()):
        pass
    return tuple(float(x) / 100 for x in m.groups()) if m else (float("nan"),) * 3


def pressure_ratio(case, par):
    """{time: bed pressure drop / bed weight per area}: the inlet pressure (postProcessing/inletPressure,
    areaAverage of p; the outlet is at p = 0) less the gas' own hydrostatic head, over the buoyant weight of
    the particles per unit cross-section. About 1 when the gas carries the bed (fluidized), below 1 when
    part of it rests on the distributor (packed)."""
    rho_g, g = 1.2, 9.81                     # gasDensity of makeCase.py's couplingProperties
    vol = [math.pi * d ** 3 / 6 for d in par["diameters"]]
    weight = sum(n * v for n, v in zip(par["counts"], vol)) * (par["density"] - rho_g) * g / (par["width"] * par["depth"])
    ratio = {}
    for f in sorted(glob.glob(os.path.join(case, "postProcessing", "inletPressure", "*", "surfaceFieldValue.dat"))):
        for line in open(f):
            v = line.split()
            if len(v) >= 2 and not line.startswith("#"):
                ratio.setdefault(round(float(v[0]), 6), (float(v[1]) - rho_g * g * par["column"]) / weight)
    return ratio


summary = [("quantity", "value", "unit")]
row = lambda q, v, u: summary.append((q, v if isinstance(v, str) else ("%.6g" % v), u))
walls, stages = {}, []
if os.path.exists(os.path.join(run, "timing.csv")):
    for line in open(os.path.join(run, "timing.csv")):
        name, _, sec = line.strip().partition(",")
        if not sec:
            continue
        if name == "stage":
            stages.append(float(sec))
        else:
            walls[name] = walls.get(name, 0.0) + float(sec)
series, throughput, par = {}, [], None
for U in vel:
    case = os.path.join(run, "U" + U)
    if not os.path.exists(os.path.join(case, "post", "bed.dump")):
        print("analyse.py: %s has no post/bed.dump (not run yet)" % case, file=sys.stderr)
        continue
    par = json.load(open(os.path.join(case, "caseParameters.json")))
    dt = par["demDt"]
    dump, tmp = complete_dump(case)
    try:
        hts = table(cli(["heights", dump, "--axis", "y", "--bottom", "0", "--dt", repr(dt), "--csv"]))
        if not hts:
            raise SystemExit("analyse.py: %s has no complete particle snapshot yet" % case)
        t_last = float(hts[-1]["time[s]"])
        a, b = tmin, min(tend, t_last)
        n_win = sum(1 for r in hts if a - EPS <= float(r["time[s]"]) <= b + EPS)
        args = ["segregation", dump, "--small", "1", "--large", "2", "--xsmall", repr(X_SMALL), "--axis", "y",
                "--bottom", "0", "--dt", repr(dt), "--csv"]
        if n_win >= 3:
            args += ["--window", "%r,%r" % (a - 1e-7, b + 1e-7)]   # a DEM step like 1/30000 s puts t = 1 at 0.9999999999
        seg_text = cli(args)
    finally:
        if tmp:
            os.unlink(tmp)
    seg = table(seg_text)
    m = re.search(r"# segregation rate ds/dt = (\S+) 1/s over \[(\S+), (\S+)\]", seg_text)
    rate = float(m.group(1)) if (m and n_win >= 3) else float("nan")
    # one row per snapshot time (a resumed run repeats the snapshot of its restart step: the first is kept)
    h_bed = {}
    for r in hts:
        h_bed.setdefault(r["time[s]"], float(r["<h>[m]"]))
    t, s, hs, hl, hb, seen = [], [], [], [], [], set()
    for r in seg:
        if r["time[s]"] in seen:
            continue
        seen.add(r["time[s]"])
        t.append(float(r["time[s]"]))
        hs.append(float(r["<h_small>[m]"]))
        hl.append(float(r["<h_large>[m]"]))
        s.append(float(r["s"]))
        hb.append(h_bed.get(r["time[s]"], float("nan")))
    pr = pressure_ratio(case, par)
    dpw = [pr.get(round(x, 6), float("nan")) for x in t]
    seg_csv = os.path.join(out, "segregation_%s.csv" % U)
    with open(seg_csv, "w") as f:
        f.write("time[s],<h_2.5mm>[m],<h_3.5mm>[m],<h_bed>[m],s,dp_over_weight\n")
        f.writelines("%.6g,%.6g,%.6g,%.6g,%.6g,%.4g\n" % x for x in zip(t, hs, hl, hb, s, dpw))
    win = [k for k, x in enumerate(t) if a - EPS <= x <= b + EPS]
    tw, sw = [t[k] for k in win], [s[k] for k in win]
    if rate == rate and abs(rate - slope(tw, sw)) > 1e-3 * abs(rate) + 1e-9:
        print("analyse.py: U = %s: CLI rate %g differs from the least-squares slope %g" % (U, rate, slope(tw, sw)), file=sys.stderr)
    half = (a + b) / 2
    row("seg_rate_" + U, rate, "1/s")
    row("s_mean_" + U, mean(sw), "-")
    row("seg_rate_first_half_" + U, slope(*zip(*[(x, y) for x, y in zip(tw, sw) if x <= half + EPS])) if len(win) >= 4 else float("nan"), "1/s")
    row("seg_rate_second_half_" + U, slope(*zip(*[(x, y) for x, y in zip(tw, sw) if x >= half - EPS])) if len(win) >= 4 else float("nan"), "1/s")
    sm = mean(sw)
    row("s_std_" + U, (sum((x - sm) ** 2 for x in sw) / len(sw)) ** 0.5 if sw else float("nan"), "-")
    row("s_initial_" + U, s[0], "-")
    row("s_at_t_min_" + U, sw[0] if sw else float("nan"), "-")
    row("s_final_" + U, s[-1], "-")
    row("s_max_" + U, max(sw) if sw else float("nan"), "-")
    row("h_mean_2.5mm_" + U, mean([hs[k] for k in win]), "m")
    row("h_mean_3.5mm_" + U, mean([hl[k] for k in win]), "m")
    row("h_mean_bed_" + U, mean([hb[k] for k in win]), "m")
    dpw_win = [dpw[k] for k in win if dpw[k] == dpw[k]]
    row("dp_over_weight_" + U, mean(dpw_win), "-")
    row("dp_over_weight_min_" + U, min(dpw_win) if dpw_win else float("nan"), "-")
    row("dp_over_weight_max_" + U, max(dpw_win) if dpw_win else float("nan"), "-")
    row("snapshots_" + U, len(t), "-")
    row("samples_in_window_" + U, len(win), "-")
    row("t_reached_" + U, t[-1], "s")
    # spectrum of s(t) about its linear trend (the CLI's --detrend linear), from t_min
    freq = (float("nan"), float("nan"))
    if len(win) > 4:
        r = table(cli(["spectrum", seg_csv, "--time", "time[s]", "--column", "s", "--from", repr(tmin),
                       "--detrend", "linear", "--out", os.path.join(out, "spectrum_%s.csv" % U), "--csv"]))
        freq = (float(r[0]["f_dominant[Hz]"]), float(r[0]["f_refined[Hz]"]))
        row("frequency_resolution_" + U, float(r[0]["df[Hz]"]), "Hz")
    row("dominant_freq_s_" + U, freq[0], "Hz")
    row("dominant_freq_s_refined_" + U, freq[1], "Hz")
    if "U" + U in walls:
        row("wall_time_" + U, "%.0f" % walls["U" + U], "s")
    cpu, t_solver = cpu_seconds(case)
    row("cpu_" + U, "%.1f" % cpu, "s")
    row("t_solver_" + U, t_solver, "s")
    dem, mapping, gas = time_shares(case)
    row("time_share_dem_" + U, dem, "-")
    row("time_share_mapping_" + U, mapping, "-")
    row("time_share_gas_" + U, gas, "-")
    if cpu > 0 and t_solver > 0:
        # a resumed run counts the whole bed time from 0 against the CPU time of all its chunks
        throughput.append(sum(par["counts"]) * t_solver / dt / cpu)
        row("particle_steps_per_cpu_s_" + U, throughput[-1], "1/s")
    series[U] = dict(t=t, s=s, hs=hs, hl=hl, hb=hb, dpw=dpw, rate=rate, win=(a, b))
if stages:
    # the velocities run concurrently: the wall time of the solver stage(s), not the sum of the runs
    row("wall_time_total", "%.0f" % sum(stages), "s")
elif walls:
    row("wall_time_total", "%.0f" % max(walls.values()), "s")
row("fit_window_start", tmin, "s")
row("fit_window_end", tend, "s")
if par:
    row("N_2.5mm", par["counts"][0], "-")
    row("N_3.5mm", par["counts"][1], "-")
    row("x_small", X_SMALL, "-")
    row("x_small_actual", par["volumeFractions"][0], "-")
    row("h0", par["h0"], "m")
    row("width", par["width"], "m")
    row("depth", par["depth"], "m")
    row("column", par["column"], "m")
    row("k_n", par["kn"], "N/m")
    row("dt_DEM", par["demDt"], "s")
    row("tc_over_dt_DEM", par["tcOverDt"], "-")
    row("dt_flow", par["flowDt"], "s")
    row("snapshot_interval", par["dump"], "s")
    row("grid_cells_x", par["cells"][0], "-")
    row("grid_cells_y", par["cells"][1], "-")
    row("drag", par["drag"], "-")
if throughput and variant != "smoke":
    r = mean(throughput)
    row("particle_steps_per_cpu_s", r, "1/s")
    # this run's throughput applied to Case D w = 0.15 (33,773 particles, 60 s, DEM step 5e-6 s); README:
    # the measured full-set-up projection, which is higher (more flow steps per DEM step)
    row("projected_full_cpu_per_U_at_this_throughput", FULL_PARTICLES * FULL_TIME / FULL_DEM_DT / r / 3600, "h")
with open(os.path.join(out, "summary.csv"), "w") as f:
    csv.writer(f, lineterminator="\n").writerows(summary)
for q, v, u in summary[1:]:
    print("  %-40s %14s %s" % (q, v, u))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("analyse.py: no matplotlib for %s: the CSV results are complete, no figure" % sys.executable)
    sys.exit(0)
if not series:
    sys.exit(0)
title = "50/50 2.5/3.5 mm glass, %d + %d particles, %g m wide, h0 %.3g m, k_n %g N/m, Beetstra drag, %s variant" % (
    par["counts"][0], par["counts"][1], par["width"], par["h0"], par["kn"], variant)
fig, ax = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [2, 1]})
for U, sr in series.items():
    line, = ax[0].plot(sr["t"], sr["s"], lw=1, label="U = %s m/s" % U)
    a, b = sr["win"]
    if sr["rate"] == sr["rate"]:
        tw = [x for x in sr["t"] if a - EPS <= x <= b + EPS]
        sw = [y for x, y in zip(sr["t"], sr["s"]) if a - EPS <= x <= b + EPS]
        tm, sm = mean(tw), mean(sw)   # the least-squares line passes through the means
        ax[0].plot([tw[0], tw[-1]], [sm + sr["rate"] * (tw[0] - tm), sm + sr["rate"] * (tw[-1] - tm)], "--",
                   color=line.get_color(), lw=1.5, label="fit over [%g, %g] s: %.3g 1/s, mean %.3f" % (a, b, sr["rate"], sm))
    sp = os.path.join(out, "spectrum_%s.csv" % U)
    if os.path.exists(sp):
        rows = [r for r in csv.reader(open(sp))][1:]
        ax[1].plot([float(r[0]) for r in rows], [float(r[1]) for r in rows], lw=1, color=line.get_color(),
                   label="U = %s m/s" % U)
ax[0].axvline(tmin, color="grey", lw=0.8, ls=":")
ax[0].set_xlabel("time [s]")
ax[0].set_ylabel("segregation index s (Eq. 2.40)")
ax[0].grid(True, alpha=0.3)
ax[0].legend(fontsize=8)
ax[1].set_xlabel("frequency [Hz]")
ax[1].set_ylabel("amplitude of s")
ax[1].set_title("spectrum of s from %g s, linear trend removed" % tmin, fontsize=9)
ax[1].grid(True, alpha=0.3)
ax[1].legend(fontsize=8)
fig.suptitle(title, fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(out, "segregation.png"), dpi=110)
fig, ax = plt.subplots(1, len(series), figsize=(5.5 * len(series), 4.2), squeeze=False)
for a_, (U, sr) in zip(ax[0], series.items()):
    a_.plot(sr["t"], [h * 1e2 for h in sr["hs"]], lw=1, label="2.5 mm")
    a_.plot(sr["t"], [h * 1e2 for h in sr["hl"]], lw=1, label="3.5 mm")
    a_.plot(sr["t"], [h * 1e2 for h in sr["hb"]], "k", lw=0.6, alpha=0.6, label="whole bed")
    a_.axvline(tmin, color="grey", lw=0.8, ls=":")
    a_.set_xlabel("time [s]")
    a_.set_ylabel("average height <h> [cm]")
    if any(x == x for x in sr["dpw"]):
        b_ = a_.twinx()
        b_.plot(sr["t"], sr["dpw"], color="C3", lw=0.6, alpha=0.7)
        b_.axhline(1, color="C3", lw=0.6, ls="--")
        b_.set_ylabel("bed pressure drop / weight (red)", color="C3")
    a_.set_title("U = %s m/s" % U, fontsize=9)
    a_.grid(True, alpha=0.3)
    a_.legend(fontsize=8)
fig.suptitle(title, fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(out, "heights.png"), dpi=110)
print("wrote", os.path.join(out, "segregation.png"), "and", os.path.join(out, "heights.png"))
