#!/usr/bin/python3
"""Run time against error for denseTfmFoam on a freely bubbling bed (issue #9 §1, "the TFM fluidised bed:
bed expansion, pressure-drop spectrum"): the peer-comparison case of bench/tfm (Debian's twoPhaseEulerFoam
tutorial laminar/fluidisedBed set up for denseTfmFoam: 0.15 x 1 m, 300 um particles, 0.25 m/s), swept over
the gas grid and the fixed time step. Every setting is run by this script, one after the other, and compared
with the finest grid at the smallest step (the reference): the time-averaged bed height and pressure drop,
the standard deviation of the pressure drop, and its dominant frequency (denseBed analyse spectrum, linear
detrend), all from t_from to the end. The recommended default is the cheapest setting within 5% of the
reference on every quantity.

  bench/tradeoff/tfm_fluidised.py [--grids 30x200,15x100] [--factors 1,2,5] [--endTime 8] [--from 1]
                                  [--out bench/tradeoff/results]

Δt = factor x 2e-4 s (the tutorial's). Writes <out>/tfm_fluidised.csv, tfm_fluidised.md (the table),
tfm_fluidised.png (Pareto plot) and tfm_fluidised_series.csv (Δp(t) of every setting).
Run with /usr/bin/python3 (matplotlib); needs the build on PATH (tools/setup/environment.sh).
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(root, "bench/tfm"))
import pareto  # noqa: E402
from analyse_peer import series  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--grids", default="30x200,15x100")
ap.add_argument("--factors", default="1,2,5")
ap.add_argument("--endTime", type=float, default=8.0)
ap.add_argument("--from", dest="t_from", type=float, default=1.0)
ap.add_argument("--out", default=os.path.join(here, "results"))
ap.add_argument("--reanalyse", action="store_true", help="no runs: the outputs again from <out>/tfm_fluidised*.csv")
a = ap.parse_args()
grids = [tuple(int(n) for n in g.split("x")) for g in a.grids.split(",")]
factors = [float(f) for f in a.factors.split(",")]
DT0 = 2e-4
os.makedirs(a.out, exist_ok=True)
work = tempfile.mkdtemp(prefix="denseBed-tradeoff-tfm-")
QUANTITIES = ("h_bed[m]", "dp[Pa]", "dp_std[Pa]", "f_dp[Hz]")


def dominant_frequency(csv_path):
    out = subprocess.run(["denseBed", "analyse", "spectrum", csv_path, "--column", "dp_Pa", "--detrend", "linear", "--csv"],
                         capture_output=True, text=True)
    table = list(csv.DictReader(out.stdout.splitlines()))
    if out.returncode != 0 or not table or "f_refined[Hz]" not in table[0]:
        sys.exit("denseBed analyse spectrum failed on %s:\n%s%s" % (csv_path, out.stdout[-800:], out.stderr[-800:]))
    return float(table[0]["f_refined[Hz]"])   # the peak refined between FFT bins (resolution 1/window)


def window_stats(series_rows, t0, t1, tag):
    """Mean and standard deviation of dp, and its dominant frequency, over t0 <= t < t1."""
    w = [(t, dp) for t, dp in series_rows if t0 <= t < t1]
    if len(w) < 10:
        return {}
    path = os.path.join(work, f"window_{tag}.csv")
    with open(path, "w") as f:
        f.write("t_s,dp_Pa\n" + "".join("%.6g,%.6g\n" % x for x in w))
    m = sum(dp for _, dp in w) / len(w)
    return {"dp": m, "std": math.sqrt(sum((dp - m) ** 2 for _, dp in w) / len(w)), "f": dominant_frequency(path)}


def add_statistics(res):
    """The four quantities over [t_from, end], and the spread of dp_std and f between the two halves of it."""
    ser = res["series"]
    end = a.endTime + 1e-9
    mid = 0.5 * (a.t_from + a.endTime)
    tag = f"{res['grid']}_x{res['factor']:g}"
    full, h1, h2 = (window_stats(ser, a.t_from, end, tag), window_stats(ser, a.t_from, mid, tag + "_h1"),
                    window_stats(ser, mid, end, tag + "_h2"))
    if not (res["ok"] and full and h1 and h2):
        for q in QUANTITIES:
            res[q] = float("nan")
        return
    res["dp[Pa]"], res["dp_std[Pa]"], res["f_dp[Hz]"] = full["dp"], full["std"], full["f"]
    res["dp_std_halves[Pa]"] = "%.4g/%.4g" % (h1["std"], h2["std"])
    res["f_dp_halves[Hz]"] = "%.4g/%.4g" % (h1["f"], h2["f"])
    res["spread_dp_std"] = abs(h1["std"] - h2["std"]) / full["std"]
    res["spread_f_dp"] = abs(h1["f"] - h2["f"]) / full["f"]


def run(nx, ny, factor):
    dt = factor * DT0
    case = os.path.join(work, f"g{nx}x{ny}_x{factor:g}".replace(".", "p"))
    subprocess.run([sys.executable, os.path.join(root, "bench/tfm/make_peer_cases.py"), "tfm", case, "--dt", f"{dt:g}",
                    "--endTime", f"{a.endTime:g}", "--write", "0.01"], check=True, stdout=subprocess.DEVNULL)
    bm = os.path.join(case, "system/blockMeshDict")
    text = open(bm).read()
    text, n = re.subn(r"\(\s*30\s+200\s+1\s*\)", f"({nx} {ny} 1)", text)
    if n != 1:
        sys.exit(f"tfm_fluidised.py: the cell counts (30 200 1) not found once in {bm}")
    open(bm, "w").write(text)
    # The initial alpha.solids is a 30 x 200 list; setFields rewrites it, so start it uniform.
    af = os.path.join(case, "0/alpha.solids")
    text = open(af).read()
    text = re.sub(r"internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\([^)]*\)\s*;", "internalField   uniform 0;", text)
    open(af, "w").write(text)
    for tool in ("blockMesh", "setFields"):
        r = subprocess.run([tool], cwd=case, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{tool} failed in {case}:\n{(r.stdout + r.stderr)[-1500:]}")
    with open(os.path.join(case, "log.denseTfmFoam"), "w") as log:
        r = subprocess.run(["denseTfmFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT)
    text = open(os.path.join(case, "log.denseTfmFoam")).read()
    cpu = [float(x) for x in re.findall(r"^ExecutionTime = ([0-9.e+-]+) s", text, re.M)]
    rows = series(case, "alpha.solids", nx, ny)
    res = {"grid": f"{nx}x{ny}", "cells": nx * ny, "factor": factor, "dt[s]": dt,
           "cpu[s]": cpu[-1] if cpu else float("nan"), "ok": r.returncode == 0 and "\nEnd" in text,
           "bounded": all(s["finite"] and s["amin"] > -1e-6 and s["amax"] <= 0.62 + 1e-6 for s in rows),
           "t_end[s]": rows[-1]["t"] if rows else 0.0}
    window = [s for s in rows if s["t"] >= a.t_from]
    res["h_bed[m]"] = sum(s["h_bed"] for s in window) / len(window) if window else float("nan")
    res["series"] = [(s["t"], s["dp"]) for s in rows]
    add_statistics(res)
    shutil.rmtree(case)
    return res


rows = []
if a.reanalyse:
    series_by = {}
    for r in csv.DictReader(open(os.path.join(a.out, "tfm_fluidised_series.csv"))):
        series_by.setdefault(r["setting"], []).append((float(r["t_s"]), float(r["dp_Pa"])))
    for r in csv.DictReader(open(os.path.join(a.out, "tfm_fluidised.csv"))):
        res = {k: r[k] for k in ("grid",)}
        res.update({k: float(r[k]) for k in ("cells", "factor", "dt[s]", "cpu[s]", "t_end[s]", "h_bed[m]")})
        res.update(ok=r["ok"] == "True", bounded=r["bounded"] == "True",
                   series=series_by[f"{res['grid']}_x{res['factor']:g}"])
        add_statistics(res)
        rows.append(res)
else:
    for nx, ny in grids:
        for f in factors:
            print(f"grid {nx}x{ny}, dt {f:g} x {DT0:g} s ...", flush=True)
            rows.append(run(nx, ny, f))
            print("   ", {k: v for k, v in rows[-1].items() if k != "series"}, flush=True)
ref = max(rows, key=lambda r: (r["cells"], -r["factor"]))
pareto.relative_errors(rows, ref, QUANTITIES)
best = pareto.recommended(rows)
# The fluctuation statistics of one run carry their own sampling scatter: the reference's two half-windows
# differ by spread_*; within that on them and within 5% on the means counts as "within the scatter".
for r in rows:
    r["within_scatter"] = (r["err_h_bed"] <= 0.05 and r["err_dp"] <= 0.05 and r["err_dp_std"] <= max(0.05, ref["spread_dp_std"])
                           and r["err_f_dp"] <= max(0.05, ref["spread_f_dp"]))
scatter_ok = [r for r in rows if r["within_scatter"]]
best_scatter = min(scatter_ok, key=lambda r: r["cpu[s]"]) if scatter_ok else None
keys = ["grid", "cells", "factor", "dt[s]", "cpu[s]", "speedup", "ok", "bounded", "t_end[s]", *QUANTITIES,
        *("err_" + q.split("[")[0] for q in QUANTITIES), "err_max", "dp_std_halves[Pa]", "f_dp_halves[Hz]",
        "spread_dp_std", "spread_f_dp", "within_scatter"]
pareto.write_csv(os.path.join(a.out, "tfm_fluidised.csv"), keys, rows)
with open(os.path.join(a.out, "tfm_fluidised_series.csv"), "w") as f:
    f.write("setting,t_s,dp_Pa\n")
    for r in rows:
        f.writelines("%s_x%g,%.6g,%.6g\n" % (r["grid"], r["factor"], t, dp) for t, dp in r["series"])
fmt = lambda v: ("%.4g" % v) if isinstance(v, float) else str(v)
md = ["| grid | Δt [s] | CPU [s] | speed-up | h_bed [m] | Δp [Pa] | σ(Δp) [Pa] (halves) | f(Δp) [Hz] (halves) | error h / Δp / σ / f [%] | within the scatter |",
      "|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    tag = " (reference)" if r is ref else (" (**recommended**)" if r is best else "")
    errs = " / ".join("%.1f" % (100 * r["err_" + q.split("[")[0]]) for q in QUANTITIES)
    md.append(f"| {r['grid']}{tag} | {r['dt[s]']:g} | {fmt(r['cpu[s]'])} | {r['speedup']:.2f}× | {fmt(r['h_bed[m]'])} | "
              f"{fmt(r['dp[Pa]'])} | {fmt(r['dp_std[Pa]'])} ({r.get('dp_std_halves[Pa]', '-')}) | {fmt(r['f_dp[Hz]'])} "
              f"({r.get('f_dp_halves[Hz]', '-')}) | {errs} | {'yes' if r['within_scatter'] else 'no'} |"
              + ("" if r["ok"] else " (did not finish)"))
md.append("")
md.append(f"Means over {a.t_from:g}–{a.endTime:g} s. Reference: {ref['grid']} at Δt {ref['dt[s]']:g} s. Recommended (cheapest "
          "within 5% of it on all four): " + (f"{best['grid']} at Δt {best['dt[s]']:g} s, {best['speedup']:.2f}× less CPU."
                                             if best else "none within 5%.")
          + f" The reference's two half-windows differ by {100 * ref['spread_dp_std']:.0f}% in σ(Δp) and {100 * ref['spread_f_dp']:.0f}%"
          " in f(Δp); cheapest within 5% on the means and within that scatter on σ and f: "
          + (f"{best_scatter['grid']} at Δt {best_scatter['dt[s]']:g} s, {best_scatter['speedup']:.2f}× less CPU."
             if best_scatter else "none."))
open(os.path.join(a.out, "tfm_fluidised.md"), "w").write("\n".join(md) + "\n")
print("\n".join(md))
pareto.plot(rows, ref, best, lambda r: f"{r['grid']}, {r['factor']:g}×Δt", os.path.join(a.out, "tfm_fluidised.png"),
            f"CPU time [s] ({a.endTime:g} s of bed time)", "largest error vs reference [%] (h_bed, Δp, σ(Δp), f)",
            f"denseTfmFoam, bubbling bed 0.25 m/s; reference {ref['grid']}, Δt {ref['dt[s]']:g} s")
shutil.rmtree(work, ignore_errors=True)
