#!/usr/bin/python3
"""Run time against error for denseDemFoam on the chapter-5 segregation bed (issue #9 §1, Case D): the quick
bed of tutorials/ch5-segregation-dem (50/50 2.5/3.5 mm glass, Beetstra polydisperse drag, 0.05 m wide, h0 4 cm,
1,100 + 401 particles) at 2.57 m/s, swept one knob at a time from the tutorial's quick setting (the reference)
over the knobs that trade cost for accuracy in CFD-DEM: the DEM step, the spring stiffness k_n (the DEM step
follows at the same fraction of the contact time), the coupling interval (the flow step), the gas grid, the
void-fraction kernel and the drag update (momentumExchange). Every setting runs the same bed from t = 0 (the
same initial lattice, seed 1) for --end seconds. Compared with the reference, from the particle snapshots
(denseBed analyse segregation, Eq. 2.40, x_small = 0.5):
  s_end    the segregation index at the end (the issue's "segregation index after a fixed time"),
  s_mean   its mean over [t_min, end],
  h_small, h_large  the average heights of the 2.5 and 3.5 mm particles over [t_min, end].
A bubbling bed is chaotic, so the reference is run again from two other initial lattices (seeds 2 and 3):
their deviation from the reference is the run-to-run scatter, and an error inside it is not a property of the
setting. The recommended setting is the cheapest within 5% of the reference on every quantity; the table also
names the cheapest within max(5%, scatter).

  bench/tradeoff/dem_segregation.py [--velocity 2.57] [--end 10] [--tmin 1] [--only name,...] [--report-only]
                                    [--work /tmp/denseBed-seg-tradeoff] [--out bench/tradeoff/results]

One solver process at a time; each finished setting is kept in <work>/<name>/result.json and not run again
(delete the folder to redo it). Writes <out>/dem_segregation.csv, dem_segregation.md and the Pareto plot
dem_segregation.png. Run with /usr/bin/python3 (matplotlib) after . tools/setup/environment.sh.
"""
import argparse
import csv
import io
import json
import os
import re
import shutil
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, here)
import pareto  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--velocity", type=float, default=2.57)
ap.add_argument("--end", type=float, default=10.0, help="bed time of every run [s]")
ap.add_argument("--tmin", type=float, default=1.0, help="start of the averaging window [s]")
ap.add_argument("--only", default="", help="comma-separated setting names to run (default: all, in order)")
ap.add_argument("--report-only", action="store_true", help="write the outputs from the finished settings only")
ap.add_argument("--work", default="/tmp/denseBed-seg-tradeoff")
ap.add_argument("--out", default=os.path.join(here, "results"))
a = ap.parse_args()
for exe in ("denseDemFoam", "denseBed", "blockMesh"):
    if not shutil.which(exe):
        sys.exit(f"{exe} not on PATH: . tools/setup/environment.sh first")

MAKE = os.path.join(root, "tutorials/ch2-equipartition/makeCase.py")
# The tutorial's quick bed (tutorials/ch5-segregation-dem/Allrun): k_n 300 N/m, DEM step t_c/17.5 of the
# 2.5 mm pair (t_c = 5.83e-4 s), 6 DEM steps per flow step, 5 x 30 cells (10 mm).
BED = ["--diameters", "2.5e-3,3.5e-3", "--fractions", "0.5,0.5", "--drag", "BeetstraPolydisperse", "--width", "0.05",
       "--h0", "0.04", "--column", "0.3"]
REF = dict(kn=300, dtdem=3.333333333e-5, dtflow=2e-4, cells=(5, 30), kernel="divided", exchange="semiImplicit", seed=1)
QUANTITIES = ["s_end", "s_mean", "h_small[m]", "h_large[m]"]


def setting(name, knob, value, **kw):
    return pareto.setting(REF, name, knob, value, **kw)


# Reference and scatter first, then the cheap settings, the dearer ones last (an interrupted sweep keeps the most).
SETTINGS = [
    setting("ref", "reference", "k_n 300, dt_DEM 3.33e-5 (t_c/17.5), dt_flow 2e-4 (6 DEM steps), 5x30, divided, semiImplicit"),
    setting("ref_seed2", "scatter", "reference from another initial lattice (seed 2)", seed=2),
    setting("ref_seed3", "scatter", "reference from another initial lattice (seed 3)", seed=3),
    setting("dem_tc8.75", "DEM step", "t_c/8.75 (6.67e-5 s, 3 DEM steps per flow step)", dtdem=6.666666667e-5),
    setting("flow4e-4", "coupling interval", "dt_flow 4e-4 s (12 DEM steps)", dtflow=4e-4),
    setting("flow1e-3", "coupling interval", "dt_flow 1e-3 s (30 DEM steps)", dtflow=1e-3),
    setting("kernel_centre", "void-fraction kernel", "centre", kernel="centre"),
    setting("kernel_diffused", "void-fraction kernel", "diffused", kernel="diffused"),
    setting("drag_frozen", "drag update", "once per flow step (momentumExchange conservative)", exchange="conservative"),
    setting("grid3x15", "gas grid", "3x15 (16.7 x 20 mm)", cells=(3, 15)),
    setting("grid10x60", "gas grid", "10x60 (5 x 5 mm)", cells=(10, 60)),
    setting("kn1200", "k_n", "1200 N/m (dt_DEM 1.67e-5 = t_c/17.5)", kn=1200, dtdem=1.666666667e-5),
]
names = [s["name"] for s in SETTINGS]
only = [n for n in a.only.split(",") if n]
pareto.check_only(only, names)
os.makedirs(a.work, exist_ok=True)
os.makedirs(a.out, exist_ok=True)


sh = pareto.sh


def configure(case, s):
    shutil.rmtree(case, ignore_errors=True)
    sh(f"/usr/bin/python3 {MAKE} {case} {' '.join(BED)} --U {a.velocity:g} --cells {s['cells'][0]},{s['cells'][1]} "
       f"--kn {s['kn']:g} --dem-dt {s['dtdem']:.10g} --flow-dt {s['dtflow']:.10g} --end {a.end:g} --dump 0.02 "
       f"--seed {s['seed']}")
    cp = os.path.join(case, "constant/couplingProperties")
    text = open(cp).read()
    text, n = re.subn(r"^voidFractionKernel\s+\w+;", f"voidFractionKernel  {s['kernel']};", text, flags=re.M)
    if n != 1:
        sys.exit(f"{cp}: no voidFractionKernel line; update dem_segregation.py")
    if re.search(r"^momentumExchange\s", text, flags=re.M):
        text = re.sub(r"^momentumExchange\s+\w+;", f"momentumExchange    {s['exchange']};", text, flags=re.M)
    else:
        text += f"momentumExchange    {s['exchange']};\n"
    open(cp, "w").write(text)
    sh("blockMesh > log.blockMesh 2>&1", cwd=case)


def solve(case):
    """denseDemFoam alone in <case>; (wall, user + sys CPU of the process)."""
    start = time.time()
    with open(os.path.join(case, "log.denseDemFoam"), "w") as log:
        p = subprocess.Popen(["denseDemFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT)
    _, status, ru = os.wait4(p.pid, 0)
    rc = os.waitstatus_to_exitcode(status)
    if rc != 0:
        sys.exit(f"denseDemFoam failed in {case} (rc {rc}):\n" + open(os.path.join(case, "log.denseDemFoam")).read()[-3000:])
    return time.time() - start, ru.ru_utime + ru.ru_stime


def analyse(case, s):
    out = subprocess.run(["denseBed", "analyse", "segregation", "post/bed.dump", "--small", "1", "--large", "2", "--xsmall",
                          "0.5", "--axis", "y", "--bottom", "0", "--dt", repr(s["dtdem"]), "--csv"],
                         cwd=case, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"denseBed analyse segregation failed in {case}:\n{out.stderr[-2000:]}")
    rows = list(csv.DictReader(io.StringIO("\n".join(l for l in out.stdout.splitlines() if l and not l.startswith("#")))))
    t = [float(r["time[s]"]) for r in rows]
    s_ = [float(r["s"]) for r in rows]
    hs = [float(r["<h_small>[m]"]) for r in rows]
    hl = [float(r["<h_large>[m]"]) for r in rows]
    win = [k for k, x in enumerate(t) if x >= a.tmin - 1e-7]
    mean = lambda v: sum(v[k] for k in win) / len(win)
    return {"s_end": s_[-1], "s_mean": mean(s_), "h_small[m]": mean(hs), "h_large[m]": mean(hl), "t_end[s]": t[-1],
            "series": list(zip(t, s_))}


def run(s):
    case = os.path.join(a.work, s["name"])
    done = os.path.join(case, "result.json")
    if os.path.exists(done):
        return json.load(open(done))
    if a.report_only or (only and s["name"] not in only):
        return None
    print(f"{s['name']}: {s['value']} ...", flush=True)
    configure(case, s)
    wall, cpu = solve(case)
    res = dict(s, cells="%dx%d" % s["cells"], **{"wall[s]": round(wall, 1), "cpu[s]": round(cpu, 1)})
    res.update(analyse(case, s))
    for big in ("post/bed.dump",):
        os.remove(os.path.join(case, big))   # 16 MB; result.json keeps what the report needs
    json.dump(res, open(done, "w"))
    print("   ", {k: v for k, v in res.items() if k != "series"}, flush=True)
    return res


rows = [r for r in (run(s) for s in SETTINGS) if r]
ref = next((r for r in rows if r["name"] == "ref"), None)
if ref is None:
    sys.exit("the reference has not been run")
pareto.relative_errors(rows, ref, QUANTITIES)
reps = [r for r in rows if r["knob"] == "scatter"]
scatter = {q: max((r["err_" + q.split("[")[0]] for r in reps), default=float("nan")) for q in QUANTITIES}
candidates = [r for r in rows if r["knob"] not in ("reference", "scatter")]
best = pareto.recommended(candidates)
within = [r for r in candidates if all(r["err_" + q.split("[")[0]] <= max(0.05, scatter[q]) for q in QUANTITIES)]
best_scatter = min(within, key=lambda r: r["cpu[s]"]) if within else None

keys = ["name", "knob", "value", "kn", "dtdem", "dtflow", "cells", "kernel", "exchange", "seed", "wall[s]", "cpu[s]",
        "speedup", "t_end[s]", *QUANTITIES, *("err_" + q.split("[")[0] for q in QUANTITIES), "err_max"]
pareto.write_csv(os.path.join(a.out, "dem_segregation.csv"), keys, rows)
with open(os.path.join(a.out, "dem_segregation_series.csv"), "w") as f:
    f.write("setting,t_s,s\n")
    for r in rows:
        f.writelines("%s,%.6g,%.6g\n" % (r["name"], t, v) for t, v in r["series"])
md = ["| setting | knob | CPU [s] | speed-up | s(end) | mean s | ⟨h⟩ 2.5 / 3.5 mm [mm] | error s(end) / s̄ / h₂.₅ / h₃.₅ [%] |",
      "|---|---|---|---|---|---|---|---|"]
for r in rows:
    tag = " (reference)" if r is ref else (" (**recommended**)" if r is best else "")
    errs = " / ".join("%.1f" % (100 * r["err_" + q.split("[")[0]]) for q in QUANTITIES)
    md.append(f"| {r['name']}{tag} | {r['knob']}: {r['value']} | {r['cpu[s]']:.0f} | {r['speedup']:.2f}× | {r['s_end']:.3f} | "
              f"{r['s_mean']:.3f} | {1e3 * r['h_small[m]']:.2f} / {1e3 * r['h_large[m]']:.2f} | {errs} |")
md.append("")
md.append(f"{a.end:g} s of bed time at {a.velocity:g} m/s; means over {a.tmin:g}–{a.end:g} s. Run-to-run scatter (the "
          "reference from seeds 2 and 3, largest deviation): " + ", ".join(f"{q.split('[')[0]} {100 * scatter[q]:.1f}%"
                                                                       for q in QUANTITIES) + ".")
md.append("Recommended (cheapest within 5% of the reference on all four): " +
          (f"{best['name']}, {best['speedup']:.2f}× less CPU." if best else "none within 5%.") +
          " Cheapest within max(5%, the scatter) on all four: " +
          (f"{best_scatter['name']}, {best_scatter['speedup']:.2f}× less CPU." if best_scatter else "none."))
open(os.path.join(a.out, "dem_segregation.md"), "w").write("\n".join(md) + "\n")
print("\n".join(md))
pareto.plot(candidates + [ref], ref, best, lambda r: r["name"], os.path.join(a.out, "dem_segregation.png"),
            f"CPU time [s] ({a.end:g} s of bed time)", "largest error vs reference [%] (s(end), s̄, ⟨h⟩ per species)",
            f"denseDemFoam, Case D quick bed at {a.velocity:g} m/s; reference: the tutorial's quick setting")
