#!/usr/bin/python3
"""Run time against error for denseTfmFoam on the chapter-4 injection (issue #9 §1): the 2 mm small bed of
tutorials/ch4-bubble-tfm at U_o = 10 m/s, swept over the gas grid and the Courant limit of the adaptive
time step. Every setting is run by this script, one after the other, and compared with the finest one
(the reference, stated in the output): detachment time t_det and diameter D_det of the bubble
(denseBed analyse bubbles, contour 0.8), and the time-averaged pressure drop over the bed between
t = 0.05 s and the detachment. The recommended default is the fastest setting within 5% of the reference
on every quantity.

  bench/tradeoff/tfm_injection.py [--grids 15x43,30x85,60x170] [--maxCo 0.1,0.25,0.5] [--velocity 10]
                                  [--out bench/tradeoff/results]

Writes <out>/tfm_injection.csv, tfm_injection.md (the table) and tfm_injection.png (the Pareto plot).
Run with /usr/bin/python3 (matplotlib); needs the build's bin directory on PATH (tools/setup/environment.sh).
"""
import argparse
import csv
import io
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import pareto  # noqa: E402
root = os.path.dirname(os.path.dirname(here))
ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--grids", default="15x43,30x85,60x170")
ap.add_argument("--maxCo", default="0.1,0.25,0.5")
ap.add_argument("--velocity", type=float, default=10.0)
ap.add_argument("--out", default=os.path.join(here, "results"))
a = ap.parse_args()
grids = [tuple(int(n) for n in g.split("x")) for g in a.grids.split(",")]
cos = [float(c) for c in a.maxCo.split(",")]
START, W = 0.05, 0.21
os.makedirs(a.out, exist_ok=True)
work = tempfile.mkdtemp(prefix="denseBed-tradeoff-")


def run(nx, ny, co):
    case = os.path.join(work, f"g{nx}x{ny}_co{co:g}".replace(".", "p"))  # no dot: OpenFOAM reads it as a time
    subprocess.run([sys.executable, os.path.join(root, "tutorials/ch4-bubble-tfm/makeCase.py"), case, "--velocity", str(a.velocity),
                    "--nx", str(nx), "--ny", str(ny), "--endTime", "0.3", "--write", "0.0025", "--maxDeltaT", "1e-3"],
                   check=True, stdout=subprocess.DEVNULL)
    cd = os.path.join(case, "system/controlDict")
    text = open(cd).read()
    open(cd, "w").write(re.sub(r"^maxCo\s+[^;]*;", f"maxCo           {co:g};", text, flags=re.M))
    for tool in ("blockMesh", "setFields"):
        r = subprocess.run([tool], cwd=case, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{tool} failed in {case}:\n{r.stdout[-1500:]}")
    t0 = time.time()
    with open(os.path.join(case, "log.denseTfmFoam"), "w") as log:
        r = subprocess.run(["denseTfmFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT)
    wall = time.time() - t0
    text = open(os.path.join(case, "log.denseTfmFoam")).read()
    cpu = [float(x) for x in re.findall(r"^ExecutionTime = ([0-9.e+-]+) s", text, re.M)]
    steps = len(re.findall(r"^Time = ", text, re.M))
    res = {"grid": f"{nx}x{ny}", "cells": nx * ny, "maxCo": co, "steps": steps, "wall[s]": round(wall, 1),
           "cpu[s]": cpu[-1] if cpu else float("nan"), "ok": r.returncode == 0 and "\nEnd" in text}
    times = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"
                    and os.path.exists(os.path.join(case, d, "alpha.solids"))), key=float)
    out = subprocess.run(["denseBed", "analyse", "bubbles", *[f"{t}/alpha.solids" for t in times], "--solids-fraction", "--mesh",
                          "constant/polyMesh", "--orifice", f"{W / 2 - 0.007},{W / 2 + 0.007}", "--csv"],
                         cwd=case, capture_output=True, text=True).stdout
    m = re.search(r"# detachment at t = ([0-9.e+-]+) s \(attached at [0-9.e+-]+ s\), D_eq = ([0-9.e+-]+) m", out)
    res["t_det[s]"] = float(m.group(1)) - START if m else float("nan")
    res["D_det[m]"] = float(m.group(2)) if m else float("nan")
    # Pressure drop over the bed: the mean of p in the bottom cell row minus the outlet value (0), from the
    # written frames between the opening and the detachment (p is absolute minus the outlet reference).
    dps = []
    for t in times:
        if START <= float(t) <= (START + res["t_det[s]"] if m else 0.3):
            dps.append(bottom_row_mean(os.path.join(case, t, "p"), nx))
    res["dp_bed[Pa]"] = sum(dps) / len(dps) if dps else float("nan")
    shutil.rmtree(case)
    return res


def bottom_row_mean(path, nx):
    data = open(path, "rb").read()
    head = data[: data.index(b"internalField")]
    m = re.search(rb"internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\(", data)
    if b"binary" in head:
        vals = struct.unpack("<%dd" % nx, data[m.end(): m.end() + 8 * nx])
    else:
        vals = [float(x) for x in data[m.end():].split(b")")[0].split()[:nx]]
    return sum(vals) / nx


rows = []
for nx, ny in grids:
    for co in cos:
        print(f"grid {nx}x{ny}, maxCo {co:g} ...", flush=True)
        rows.append(run(nx, ny, co))
        print("   ", rows[-1], flush=True)
ref = max(rows, key=lambda r: (r["cells"], -r["maxCo"]))
pareto.relative_errors(rows, ref, ("t_det[s]", "D_det[m]", "dp_bed[Pa]"))
best = pareto.recommended(rows)
keys = ["grid", "cells", "maxCo", "steps", "wall[s]", "cpu[s]", "speedup", "t_det[s]", "D_det[m]", "dp_bed[Pa]",
        "err_t_det", "err_D_det", "err_dp_bed", "err_max", "ok"]
with open(os.path.join(a.out, "tfm_injection.csv"), "w") as f:
    w = csv.DictWriter(f, keys, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
fmt = lambda v: ("%.4g" % v) if isinstance(v, float) else str(v)
md = ["| grid | maxCo | steps | CPU [s] | speed-up vs reference | t_det [s] | D_det [m] | Δp bed [Pa] | error t_det / D_det / Δp |",
      "|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    tag = " (reference)" if r is ref else (" (**recommended**)" if r is best else "")
    md.append(f"| {r['grid']}{tag} | {r['maxCo']:g} | {r['steps']} | {fmt(r['cpu[s]'])} | {r['speedup']:.2f}× | {fmt(r['t_det[s]'])} | "
              f"{fmt(r['D_det[m]'])} | {fmt(r['dp_bed[Pa]'])} | {100 * r['err_t_det']:.1f} / {100 * r['err_D_det']:.1f} / {100 * r['err_dp_bed']:.1f} % |")
md.append("")
md.append(f"Reference: {ref['grid']} at maxCo {ref['maxCo']:g}. Recommended (fastest within 5% of it on all three): "
          + (f"{best['grid']} at maxCo {best['maxCo']:g}, {best['speedup']:.2f}× faster." if best else "none within 5%."))
open(os.path.join(a.out, "tfm_injection.md"), "w").write("\n".join(md) + "\n")
print("\n".join(md))
pareto.plot(rows, ref, best, lambda r: f"{r['grid']}, Co {r['maxCo']:g}", os.path.join(a.out, "tfm_injection.png"),
            "CPU time [s] (0.3 s of bed time)", "largest error vs reference [%] (t_det, D_det, Δp)",
            f"denseTfmFoam, ch4 injection {a.velocity:g} m/s; reference {ref['grid']}, Co {ref['maxCo']:g}")
shutil.rmtree(work, ignore_errors=True)
