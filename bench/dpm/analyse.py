#!/usr/bin/python3
"""Analysis of the DPMFoam vs denseDemFoam Goldschmidt benchmark (bench/dpm/README.md).

  analyse.py RUN OUT [--window T0 T1] [--reuse-dpm DIR] [--long-window T0 T1]

--reuse-dpm DIR: where RUN has no dpm/ case (DPMFoam costs about 6 CPU-hours per 0.5 s, so it is not rerun
for every denseDemFoam change), DPMFoam's h_bed and dp series come from DIR/series_dpm.csv and its cost
from the dpm row of DIR/dpm_comparison.csv, an earlier analysis of the same DPMFoam run.

RUN: bench/dpm/run (cases dpm/, dem/ and optionally dem_dt2e-5/, and the denseDemFoam-only dem_long/ and
dem_lattice/, each averaged over the second half of its own run); OUT: bench/dpm/results.
Per solver: h_bed(t) = 2 x mean particle-centre height (equal spheres: = 2 x solids-volume-weighted
mean height, the h_bed of bench/tfm/analyse_peer.py), dp(t) = area-averaged gas pressure on the inlet
face minus the outlet value (0; both include the gas's hydrostatic head, 1.2 x 9.81 x 0.45 = 5.3 Pa),
time averages over the window (default: second half of the run), and the cost from the solver log:
CPU (ExecutionTime) and wall (ClockTime) seconds per simulated second over the window and over the run.
Writes OUT/dpm_comparison.csv, OUT/series_<case>.csv and OUT/dpm_comparison.png.
"""
import csv, glob, json, math, os, re, sys

RHO_G = 1.2


def read_fo(case, name="pInlet"):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", "surfaceFieldValue*.dat")))
    rows = {}
    for f in files:
        for l in open(f):
            if l.startswith("#") or not l.strip():
                continue
            v = l.split()
            try:
                rows[float(v[0])] = float(v[1])
            except ValueError:
                pass
    return sorted(rows.items())


def vtp_points(path):
    txt = open(path).read()
    m = re.search(r"<Points>\s*<DataArray[^>]*>(.*?)</DataArray>", txt, re.S)
    if not m:
        return []
    v = [float(x) for x in m.group(1).split()]
    return [v[i:i + 3] for i in range(0, len(v) - 2, 3)]


def dpm_heights(case):
    """(t, h_bed, n) from the vtkCloud output of the DPMFoam case."""
    d = os.path.join(case, "postProcessing", "cloudPositions")   # the vtkCloud function object
    out = []
    series = glob.glob(os.path.join(d, "*.series"))
    pairs = []
    if series:
        js = json.load(open(series[0]))
        for e in js.get("files", []):
            pairs.append((float(e["time"]), os.path.join(d, e["name"])))
    else:
        for f in glob.glob(os.path.join(d, "*.vtp")):
            m = re.search(r"_(\d+)\.vtp$", f)
            if m:
                pairs.append((int(m.group(1)) * 2e-5, f))
    for t, f in sorted(pairs):
        if not os.path.exists(f):
            continue
        p = vtp_points(f)
        if p:
            out.append((t, 2 * sum(q[2] for q in p) / len(p), len(p)))
    return out


def dem_heights(case):
    out = []
    f = os.path.join(case, "zcm.txt")
    if os.path.exists(f):
        for l in open(f):
            if l.startswith("#") or not l.strip():
                continue
            t, z = map(float, l.split()[:2])
            out.append((t, 2 * z, 24750))
    return out


def log_times(log):
    """[(t, ExecutionTime, ClockTime)] from an OpenFOAM-style log."""
    out, t = [], None
    if not os.path.exists(log):
        return out
    for l in open(log, errors="replace"):
        if l.startswith("Time = "):
            try:
                t = float(l.split()[2])
            except (IndexError, ValueError):
                t = None
        elif l.startswith("ExecutionTime") and t is not None:
            m = re.match(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", l)
            if m:
                out.append((t, float(m.group(1)), float(m.group(2))))
    return out


def chunked_log_times(case, solver):
    """log_times over log.<solver> or, for a run made in restarted chunks, log.<solver>.0, .1, ...: each
    chunk's ExecutionTime and ClockTime start again at 0, so every chunk is offset by the totals before it
    (a chunk's steps after its last write are repeated by the next one and counted once, from that one)."""
    single = os.path.join(case, "log." + solver)
    chunks = [f for f in glob.glob(single + ".[0-9]*") if f.rsplit(".", 1)[1].isdigit()]
    chunks.sort(key=lambda f: int(f.rsplit(".", 1)[1]))
    if not chunks:
        return log_times(single)
    out, cpu0, wall0 = [], 0.0, 0.0
    for f in chunks:
        tim = log_times(f)
        if not tim:
            continue
        while out and out[-1][0] >= tim[0][0] - 1e-12:   # the steps this chunk repeats
            out.pop()
        if out:
            cpu0, wall0 = out[-1][1], out[-1][2]
        out += [(t, c + cpu0, w + wall0) for t, c, w in tim]
    return out


def rate(tim, t0, t1):
    """CPU and wall seconds per simulated second between the log entries nearest t0 and t1."""
    sel = [r for r in tim if t0 - 1e-9 <= r[0] <= t1 + 1e-9]
    if len(sel) < 2 or sel[-1][0] <= sel[0][0]:
        return float("nan"), float("nan"), 0.0
    dt = sel[-1][0] - sel[0][0]
    return (sel[-1][1] - sel[0][1]) / dt, (sel[-1][2] - sel[0][2]) / dt, dt


def mean_in(series, t0, t1):
    v = [x for t, x in series if t0 - 1e-9 <= t <= t1 + 1e-9]
    return (sum(v) / len(v), len(v)) if v else (float("nan"), 0)


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    run, out = args[0], args[1]
    win = None
    if "--window" in args:
        i = args.index("--window")
        win = (float(args[i + 1]), float(args[i + 2]))
    reuse = args[args.index("--reuse-dpm") + 1] if "--reuse-dpm" in args else None
    os.makedirs(out, exist_ok=True)
    cases = []
    reused_cost = None
    if reuse and not os.path.isdir(os.path.join(run, "dpm")):
        h, dp = [], []
        with open(os.path.join(reuse, "series_dpm.csv")) as f:
            for r in csv.DictReader(f):
                h.append((float(r["t_s"]), float(r["h_bed_m"]), 24750))
                if r["dp_Pa"]:
                    dp.append((float(r["t_s"]), float(r["dp_Pa"])))
        with open(os.path.join(reuse, "dpm_comparison.csv")) as f:
            reused_cost = next(r for r in csv.DictReader(f) if r["case"] == "dpm")
        cases.append(dict(name="dpm", solver="DPMFoam", tim=[], dp=dp, h=h, tend=float(reused_cost["t_end_s"])))
    for name, solver in (("dpm", "DPMFoam"), ("dem", "denseDemFoam"), ("dem_dt2e-5", "denseDemFoam"),
                         ("dpm_long", "DPMFoam"), ("dem_long", "denseDemFoam"), ("dem_lattice", "denseDemFoam")):
        c = os.path.join(run, name)
        if not os.path.isdir(c):
            continue
        tim = chunked_log_times(c, solver)
        p = read_fo(c)
        dp = [(t, (v * RHO_G if solver == "DPMFoam" else v)) for t, v in p]   # DPMFoam p is p/rho
        h = dpm_heights(c) if solver == "DPMFoam" else dem_heights(c)
        tend = tim[-1][0] if tim else 0.0
        cases.append(dict(name=name, solver=solver, tim=tim, dp=dp, h=h, tend=tend))
    if not cases:
        sys.exit("analyse.py: no case in " + run)
    # common window: second half of the shortest run (all runs start at t = 0)
    # dem_long and dem_lattice alone: each averaged over its own second half. With dpm_long (DPMFoam's
    # long run, made in restarted chunks) dpm_long and dem_long share a window instead: --long-window T0 T1,
    # or the second half of the time both reached.
    OWN = ("dpm_long", "dem_long", "dem_lattice")
    tcommon = min(c["tend"] for c in cases if c["name"] not in OWN)
    w0, w1 = win if win else (0.5 * tcommon, tcommon)
    longs = {c["name"]: c for c in cases if c["name"] in ("dpm_long", "dem_long")}
    lwin = None
    if len(longs) == 2:
        lt = min(c["tend"] for c in longs.values())
        if "--long-window" in args:
            i = args.index("--long-window")
            lwin = (float(args[i + 1]), min(float(args[i + 2]), lt))
        else:
            lwin = (0.5 * lt, lt)
    rows = []
    for c in cases:
        if lwin and c["name"] in longs:
            cw0, cw1 = lwin
        elif c["name"] in OWN:          # its own window: the second half of its run
            cw0, cw1 = 0.5 * c["tend"], c["tend"]
        else:
            cw0, cw1 = w0, w1
        cpu_w, wall_w, span = rate(c["tim"], cw0, cw1)
        cpu_all, wall_all, span_all = rate(c["tim"], 0.0, c["tend"])
        if c["name"] == "dpm" and reused_cost is not None:   # from the earlier analysis (--reuse-dpm)
            cpu_w, wall_w = float(reused_cost["cpu_s_per_sim_s"]), float(reused_cost["wall_s_per_sim_s"])
            cpu_all = float(reused_cost["cpu_s_per_sim_s_whole_run"])
            wall_all = float(reused_cost["wall_s_per_sim_s_whole_run"])
        hb, nh = mean_in([(t, x) for t, x, _ in c["h"]], cw0, cw1)
        dpm, nd = mean_in(c["dp"], cw0, cw1)
        rows.append(dict(case=c["name"], solver=c["solver"], t_end_s=c["tend"], window_from_s=cw0,
                         window_to_s=cw1, cpu_s_per_sim_s=cpu_w, wall_s_per_sim_s=wall_w,
                         cpu_s_per_sim_s_whole_run=cpu_all, wall_s_per_sim_s_whole_run=wall_all,
                         h_bed_m=hb, h_bed_samples=nh, dp_Pa=dpm, dp_samples=nd,
                         h_bed_t0_m=(c["h"][0][1] if c["h"] else float("nan"))))
        with open(os.path.join(out, f"series_{c['name']}.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t_s", "h_bed_m", "dp_Pa"])
            dpd = dict(c["dp"])
            for t, x, _ in c["h"]:
                near = min(dpd, key=lambda s: abs(s - t)) if dpd else None
                w.writerow([f"{t:.6g}", f"{x:.6f}", f"{dpd[near]:.2f}" if near is not None else ""])
    keys = list(rows[0].keys())
    with open(os.path.join(out, "dpm_comparison.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    byname = {r["case"]: r for r in rows}
    def compare(title, a, b):
        print(title)
        for k in ("cpu_s_per_sim_s", "wall_s_per_sim_s"):
            print(f"  speed-up ({k}): {a[k] / b[k]:.2f}x")
        print(f"  h_bed: DPMFoam {a['h_bed_m']:.4f} m, denseDemFoam {b['h_bed_m']:.4f} m "
              f"({100 * (b['h_bed_m'] / a['h_bed_m'] - 1):+.1f}%)")
        print(f"  dp:    DPMFoam {a['dp_Pa']:.1f} Pa, denseDemFoam {b['dp_Pa']:.1f} Pa "
              f"({100 * (b['dp_Pa'] / a['dp_Pa'] - 1):+.1f}%)")
    if "dpm" in byname and "dem" in byname:
        compare(f"window {w0:g}-{w1:g} s", byname["dpm"], byname["dem"])
    if lwin:
        compare(f"long runs, window {lwin[0]:g}-{lwin[1]:g} s", byname["dpm_long"], byname["dem_long"])
    for r in rows:
        print(r)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("analyse.py: no matplotlib, figure skipped")
        return
    fig, ax = plt.subplots(2, 2, figsize=(12, 6), sharex="col")
    for col, sel in ((0, [c for c in cases if c["name"] not in OWN]), (1, cases)):
      for c in sel:
        lab = c["solver"] + {"dpm": "", "dem": "", "dem_dt2e-5": " (flow step 2e-5 s)",
                             "dem_long": " (long run)", "dpm_long": " (long run)",
                             "dem_lattice": " (tutorial lattice start)"}[c["name"]]
        if c["h"]:
            ax[0][col].plot([t for t, _, _ in c["h"]], [x for _, x, _ in c["h"]], label=lab)
        if c["dp"]:
            ax[1][col].plot([t for t, _ in c["dp"]], [x for _, x in c["dp"]], label=lab, lw=0.8)
    W = 24750 * math.pi / 6 * 0.0025 ** 3 * (2526 - RHO_G) * 9.81 / (0.015 * 0.15)
    for col in (0, 1):
        ax[1][col].axhline(W, color="k", ls=":", lw=0.8, label=f"bed weight / area ({W:.0f} Pa)")
        ax[0][col].set_ylabel("h_bed = 2<z_p> [m]")
        ax[1][col].set_ylabel("p(inlet) - p(outlet) [Pa]")
        ax[1][col].set_xlabel("t [s]")
        for r in (0, 1):
            ax[r][col].legend(fontsize=7)
    for r in (0, 1):
        ax[r][0].axvspan(w0, w1, color="0.9")
        if lwin:
            ax[r][1].axvspan(lwin[0], lwin[1], color="0.9")
    ax[0][0].set_title("common window (shaded: averaging window)", fontsize=9)
    ax[0][1].set_title("the long runs" + (" (shaded: the common window of the two long runs)" if lwin else ""), fontsize=9)
    fig.suptitle("Goldschmidt bed, 24,750 x 2.5 mm glass, U = 1.875 m/s (settled start at rest unless noted)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dpm_comparison.png"), dpi=120)


if __name__ == "__main__":
    main()
