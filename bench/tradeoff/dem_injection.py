#!/usr/bin/python3
"""Run time against error for denseDemFoam on the chapter-4 single-orifice injection (issue #9 §1, DEM part):
the quick bed of tutorials/ch4-bubble-dem (22,560 particles of 3 mm, 0.21 x 0.60 x 0.009 m) at one injection
velocity (10 m/s), swept one knob at a time from a reference setting over the knobs that trade cost for
accuracy in CFD-DEM: the DEM step (as a fraction of the contact time t_c), the spring stiffness k_n (the DEM
step follows at t_c/15; e_n kept, so the damping follows), the coupling interval (flow step, i.e. DEM steps
per flow step), the gas grid, the void-fraction kernel and the drag update (momentumExchange: K (u - v)
re-evaluated every DEM step, or frozen once per flow step). Every setting starts from one shared
pre-fluidized state (the reference's, at U_mf) and runs until its bubble has detached. Compared with the
reference: the detachment time t_det and diameter D_det of the bubble (denseBed analyse bubbles, contour
0.8, orifice = the central bottom cell, as tutorials/ch4-bubble-dem/analyse.sh does) and the time-averaged
pressure drop over the bed (mean distributor pressure, between the opening and the detachment). The
reference is run again with its particle velocities changed by <= 1e-5 m/s at the restart (two seeds) to
state the run-to-run scatter. The recommended default is the fastest setting within 5% of the reference on
every quantity.

  bench/tradeoff/dem_injection.py [--velocity 10] [--pre 0.35] [--branch 0.25] [--frame 1e-3]
                                  [--only name,...] [--report-only] [--bin DIR] [--work DIR]
                                  [--out bench/tradeoff/results]

Runs one solver process at a time. Each finished setting is kept in <work>/<name>/result.json and is not
run again by a later invocation (delete the folder to redo it), so an interrupted sweep resumes. Writes
<out>/dem_injection.csv, dem_injection.md (the table) and dem_injection.png (the Pareto plot).
Run with /usr/bin/python3 (matplotlib); needs the build's bin directory on PATH (tools/setup/environment.sh).
"""
import argparse
import csv
import hashlib
import json
import math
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
tut = os.path.join(root, "tutorials/ch4-bubble-dem")
ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--velocity", type=float, default=10.0)
ap.add_argument("--pre", type=float, default=0.35, help="shared pre-fluidization at U_mf [s]")
ap.add_argument("--branch", type=float, default=0.25, help="longest branch [s] (a bubble not detached by then: nan)")
ap.add_argument("--frame", type=float, default=1e-3, help="interval of the alpha/p frames [s]")
ap.add_argument("--only", default="", help="comma-separated setting names to run (default: all, in order)")
ap.add_argument("--report-only", action="store_true", help="write the outputs from the finished settings only")
ap.add_argument("--work", default="/tmp/denseBed-dem-tradeoff")
ap.add_argument("--out", default=os.path.join(here, "results"))
ap.add_argument("--bin", default="", help="run the binaries of DIR/bin with the libraries of DIR/lib (e.g. a copy of the "
                "build, so that a rebuild during the sweep cannot mix two solvers); default: denseDemFoam on PATH")
a = ap.parse_args()
if a.bin:
    os.environ["PATH"] = os.path.join(a.bin, "bin") + os.pathsep + os.environ["PATH"]
    os.environ["LD_LIBRARY_PATH"] = os.path.join(a.bin, "lib") + os.pathsep + os.environ.get("LD_LIBRARY_PATH", "")
solver = shutil.which("denseDemFoam")
if not solver:
    sys.exit("denseDemFoam not on PATH: . tools/setup/environment.sh first")
SOLVER_MD5 = hashlib.md5(open(solver, "rb").read()).hexdigest()

# The tutorial's quick variant (Allrun): 60 x 188 x 2 lattice, depth 9 mm, U_mf 1.40 m/s, injection 0.2 s.
QUICK = dict(umf=1.40, depth=0.009, nz=2, ny=188, tinj=0.2)
TC5000 = 1.877e-4   # contact time at k_n = 5000 N/m (denseBed contact --kn 5000 --diameter 3e-3); t_c ~ k_n^-1/2
REF = dict(kn=5000, dtdem=1.25e-5, dtflow=1e-4, grid=(7, 1, 40), kernel="divided", exchange="semiImplicit", seed=0)
RAMP = 1e-4          # the orifice goes from U_mf to U_o over this time (the reference flow step), for every setting


def setting(name, knob, value, **kw):
    return pareto.setting(REF, name, knob, value, **kw)


# Order: reference first, then the cheap settings, the dearer ones last (an interrupted sweep keeps the most).
SETTINGS = [
    setting("ref", "reference", "k_n 5000, dt_DEM t_c/15, dt_flow 1e-4 (8 DEM steps), 15x40, divided, semiImplicit"),
    setting("dem_tc7.5", "DEM step", "t_c/7.5 (2.5e-5 s)", dtdem=2.5e-5),
    setting("kn1250", "k_n", "1250 N/m (dt_DEM 2.5e-5 = t_c/15)", kn=1250, dtdem=2.5e-5),
    setting("flow2e-4", "coupling interval", "dt_flow 2e-4 s (16 DEM steps)", dtflow=2e-4),
    setting("flow5e-4", "coupling interval", "dt_flow 5e-4 s (40 DEM steps)", dtflow=5e-4),
    setting("kernel_centre", "void-fraction kernel", "centre", kernel="centre"),
    setting("kernel_diffused", "void-fraction kernel", "diffused (sigma = d)", kernel="diffused"),
    setting("drag_frozen", "drag update", "once per flow step (momentumExchange conservative)", exchange="conservative"),
    setting("grid15x20", "gas grid", "15x20 (14 x 30 mm)", grid=(7, 1, 20)),
    setting("grid30x80", "gas grid", "30x80 (7 x 7.5 mm)", grid=(14, 2, 80)),
    setting("ref_rep1", "scatter", "reference, particle velocities changed by <= 1e-5 m/s (seed 4711)", seed=4711),
    setting("flow5e-5", "coupling interval", "dt_flow 5e-5 s (4 DEM steps)", dtflow=5e-5),
    setting("dem_tc30", "DEM step", "t_c/30 (6.25e-6 s)", dtdem=6.25e-6),
    setting("kn20000", "k_n", "20000 N/m (dt_DEM 6.25e-6 = t_c/15)", kn=20000, dtdem=6.25e-6),
    setting("ref_rep2", "scatter", "reference, particle velocities changed by <= 1e-5 m/s (seed 90210)", seed=90210),
    setting("ref_again", "repeat", "reference again, unperturbed (determinism and timing check)"),
    setting("dem_tc3.75", "DEM step", "t_c/3.75 (5e-5 s)", dtdem=5e-5),
    setting("flow1e-3", "coupling interval", "dt_flow 1e-3 s (80 DEM steps)", dtflow=1e-3),
    # not one knob: the two cheapest single-knob settings within 5% together (do their errors add up?)
    setting("combo", "combined", "dt_DEM t_c/7.5 + dt_flow 5e-4 (20 DEM steps)", dtdem=2.5e-5, dtflow=5e-4),
]
names = [s["name"] for s in SETTINGS]
only = [n for n in a.only.split(",") if n]
pareto.check_only(only, names)
os.makedirs(a.work, exist_ok=True)
os.makedirs(a.out, exist_ok=True)


sh = pareto.sh


def configure(case, s, start, end, writesteps, framesteps):
    """A fresh copy of the tutorial's case/ with its @...@ values filled in by the tutorial's own Allrun
    configure() (extracted from Allrun and called with this setting's values), then the grid, kernel and
    drag update of the setting."""
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(tut, "case"), case)
    env = dict(QUICK, kn=s["kn"], dtdem="%.10g" % s["dtdem"], dtflow="%.10g" % s["dtflow"], frame=framesteps)
    assigns = " ".join(f"{k}={v}" for k, v in env.items())
    sh(f'eval "$(sed -n \'/^configure() {{/,/^}}/p\' "{tut}/Allrun")"; {assigns}; configure "{case}" {start} {end:.10g} {writesteps}')
    side, orif, ny = s["grid"]
    bm = os.path.join(case, "system/blockMeshDict")
    text = open(bm).read()
    text, n = re.subn(r"\(7 40 1\)", f"({side} {ny} 1)", text)
    text, m = re.subn(r"\(1 40 1\)", f"({orif} {ny} 1)", text)
    if (n, m) != (2, 1):
        sys.exit(f"{bm}: the tutorial's block cell counts (7 40 1)/(1 40 1) not found; update dem_injection.py")
    open(bm, "w").write(text)
    cp = os.path.join(case, "constant/couplingProperties")
    text = open(cp).read()
    text = re.sub(r"^voidFractionKernel\s+\w+;", f"voidFractionKernel  {s['kernel']};", text, flags=re.M)
    text += f"momentumExchange    {s['exchange']};\n"
    open(cp, "w").write(text)
    if s["seed"]:   # the scatter runs: every particle's x and y velocity changed by up to 1e-5 m/s after the
        # restart (the bed's rms velocity is 0.018 m/s; LIGGGHTS refuses displace_atoms after a restart file
        # with per-atom fix data)
        script = os.path.join(case, "constant/liggghts/in.liggghts")
        sd = s["seed"]
        open(script, "a").write(f"variable pvx atom vx+1e-5*sin({sd}*id)\nvariable pvy atom vy+1e-5*cos({sd}*id)\n"
                                "set group all vx v_pvx vy v_pvy\n")
    sh("blockMesh > log.blockMesh 2>&1", cwd=case)


def solve(case, stop_when_detached=False, t0=None):
    """denseDemFoam in <case>, alone; returns (wall, user+sys CPU of the process). With stop_when_detached the
    frames are analysed every few seconds and the run is stopped (stopAt noWriteNow) at the first frame
    whose bubble no longer holds the orifice."""
    start = time.time()
    with open(os.path.join(case, "log.denseDemFoam"), "w") as log:
        p = subprocess.Popen(["denseDemFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT)
    stopped = False
    while True:
        pid, status, ru = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        time.sleep(4)
        if stop_when_detached and not stopped:
            det = analyse(case, t0, running=True)
            if det["t_det"] == det["t_det"]:
                sh(f'foamDictionary -entry stopAt -set noWriteNow "{case}/system/controlDict" > /dev/null')
                stopped = True
    p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.time() - start
    if p.returncode != 0:
        sys.exit(f"denseDemFoam failed in {case} (rc {p.returncode}):\n" + open(os.path.join(case, "log.denseDemFoam")).read()[-3000:])
    return wall, ru.ru_utime + ru.ru_stime


def frames(case, t0, running):
    ts = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d)
                 and float(d) >= t0 - 1e-12 and os.path.exists(os.path.join(case, d, "alpha"))), key=float)
    return ts[:-1] if running else ts   # a running solver may be writing its newest frame


def analyse(case, t0, running=False):
    """Detachment as tutorials/ch4-bubble-dem/analyse.sh: denseBed analyse bubbles, contour 0.8, orifice the
    central bottom cell(s) (x 0.098 .. 0.112 m)."""
    ts = frames(case, t0, running)
    res = {"t_det": float("nan"), "D_det": float("nan"), "frames": ts}
    if len(ts) < 2:
        return res
    out = subprocess.run(["denseBed", "analyse", "bubbles", *[f"{t}/alpha" for t in ts], "--mesh", "constant/polyMesh",
                          "--orifice", "0.098,0.112", "--contour", "0.8", "--p", "p", "--csv"],
                         cwd=case, capture_output=True, text=True).stdout
    m = re.search(r"# detachment at t = ([0-9.e+-]+) s \(attached at [0-9.e+-]+ s\), D_eq = ([0-9.e+-]+) m", out)
    if m:
        res["t_det"], res["D_det"] = float(m.group(1)), float(m.group(2))
        res["bubbles_csv"] = out
    return res


def distributor_pressure(path):
    """Mean pressure on the distributor (the 'inlet' patch face values, the orifice excluded) [Pa]; the
    outlet is at 0, so this is the pressure drop over the bed and freeboard (the gas's own hydrostatic
    part, 1.2 * 9.81 * 0.6 = 7 Pa, included)."""
    text = open(path).read()
    m = re.search(r"\binlet\s*\{(.*?)\}", text[text.index("boundaryField"):], re.S)
    body = m.group(1)
    u = re.search(r"value\s+uniform\s+([0-9.eE+-]+)", body)
    if u:
        return float(u.group(1))
    n = re.search(r"value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", body, re.S)
    vals = [float(x) for x in n.group(2).split()]
    return sum(vals) / len(vals)


def steps(t, dt):
    return int(round(t / dt))


def prefluidize():
    pre = os.path.join(a.work, "pre")
    done = os.path.join(pre, "done.json")
    if os.path.exists(done):
        return json.load(open(done))
    print(f"pre-fluidization 0 .. {a.pre:g} s at U_mf (reference setting) ...", flush=True)
    configure(pre, REF, "startTime", a.pre, steps(a.pre, REF["dtflow"]), 10 ** 8)
    wall, cpu = solve(pre)
    tpre = max((d for d in os.listdir(pre) if os.path.exists(os.path.join(pre, d, "liggghts.restart"))), key=float)
    info = {"tpre": tpre, "wall": round(wall, 1), "cpu": round(cpu, 1), "solver": solver, "solver_md5": SOLVER_MD5}
    json.dump(info, open(done, "w"))
    print("   ", info, flush=True)
    return info


def branch(s, pre):
    case = os.path.join(a.work, s["name"])
    done = os.path.join(case, "result.json")
    if os.path.exists(done):
        return json.load(open(done))
    if pre["solver_md5"] != SOLVER_MD5:
        sys.exit(f"{solver} (md5 {SOLVER_MD5}) is not the binary of the pre-fluidization ({pre['solver']}, md5 "
                 f"{pre['solver_md5']}): remove {a.work} and run the whole sweep again")
    tpre = pre["tpre"]
    t0 = float(tpre)
    tend = t0 + a.branch
    framesteps = steps(a.frame, s["dtflow"])
    if abs(framesteps * s["dtflow"] - a.frame) > 1e-12 or abs(steps(s["dtflow"], s["dtdem"]) * s["dtdem"] - s["dtflow"]) > 1e-15:
        sys.exit(f"{s['name']}: frame {a.frame:g} s / flow step / DEM step not integer multiples")
    configure(case, s, "latestTime", tend, 10 ** 8, framesteps)
    src = os.path.join(a.work, "pre", tpre)
    dst = os.path.join(case, tpre)
    if s["grid"] == REF["grid"]:
        shutil.copytree(src, dst)
    else:   # another gas grid: the particles as they are, the gas fields mapped from the pre-fluidization
        os.makedirs(dst)
        for f in ("liggghts.restart", "particles.dump", "uniform"):
            (shutil.copytree if os.path.isdir(os.path.join(src, f)) else shutil.copy)(os.path.join(src, f), os.path.join(dst, f))
        for f in ("U", "p", "alpha"):
            shutil.copy(os.path.join(case, "0", f), os.path.join(dst, f))
        sh(f'mapFields "{os.path.join(a.work, "pre")}" -consistent -sourceTime {tpre} > log.mapFields 2>&1', cwd=case)
    # the orifice: U_mf until the restart point, U_o from RAMP later for t_inj, then U_mf (Allrun's table)
    um, uo, ti = QUICK["umf"], a.velocity, QUICK["tinj"]
    pts = [(0, um), (t0, um), (t0 + RAMP, uo), (t0 + ti, uo), (t0 + ti + RAMP, um), (1000, um)]
    table = "table (" + " ".join(f"({t:.10g} (0 {u:g} 0))" for t, u in pts) + ")"
    sh(f'foamDictionary -entry boundaryField.orifice -set "{{ type uniformFixedValue; uniformValue {table}; }}" "{dst}/U" > /dev/null')
    cd = os.path.join(case, "system/controlDict")
    text = open(cd).read()
    open(cd, "w").write(re.sub(r"^runTimeModifiable .*", "runTimeModifiable true;", text, flags=re.M))
    print(f"{s['name']}: {s['knob']} = {s['value']} ...", flush=True)
    wall, cpu = solve(case, stop_when_detached=True, t0=t0)
    log = open(os.path.join(case, "log.denseDemFoam")).read()
    if "DEM resumed from" not in log:
        sys.exit(f"{case}: the branch did not resume the DEM")
    det = analyse(case, t0)
    res = dict({k: s[k] for k in ("name", "knob", "value", "kn", "dtdem", "dtflow", "kernel", "exchange", "seed")},
               grid=f"{2 * s['grid'][0] + s['grid'][1]}x{s['grid'][2]}", tc_over_dtdem=round(TC5000 * math.sqrt(5000 / s["kn"]) / s["dtdem"], 2),
               dem_per_flow=steps(s["dtflow"], s["dtdem"]), wall=round(wall, 1), cpu_process=round(cpu, 1), solver_md5=SOLVER_MD5)
    # CPU to the detachment frame: the solver's ExecutionTime (clock(): user + sys) at that time step, so
    # that the poll lag after the detachment is not counted; cpu_process is the whole process (getrusage)
    cpu_at = {}
    for m in re.finditer(r"^Time = ([0-9.e+-]+)\s*$(.*?)^ExecutionTime = ([0-9.e+-]+) s", log, re.M | re.S):
        cpu_at[float(m.group(1))] = float(m.group(3))
    if det["t_det"] == det["t_det"]:
        tt = min(cpu_at, key=lambda t: abs(t - det["t_det"]))
        res["cpu"] = cpu_at[tt]
        res["t_det"] = round(det["t_det"] - t0, 6)
        res["D_det"] = det["D_det"]
        open(os.path.join(case, "bubbles.csv"), "w").write(det["bubbles_csv"])
    else:
        res["cpu"] = max(cpu_at.values()) if cpu_at else cpu
        res["t_det"] = res["D_det"] = float("nan")
    tlast = det["t_det"] if det["t_det"] == det["t_det"] else t0 + a.branch
    dps = [distributor_pressure(os.path.join(case, t, "p")) for t in det["frames"] if t0 < float(t) <= tlast + 1e-9]
    res["dp_bed"] = sum(dps) / len(dps) if dps else float("nan")
    res["dp_frames"] = len(dps)
    res["bed_time"] = round(max(cpu_at) - t0, 6) if cpu_at else 0
    # the run's split (last "DEM:" log line) and its largest limiter count, for the report
    last = re.findall(r"^DEM:.*$", log, re.M)
    res["last_dem_line"] = last[-1][:300] if last else ""
    # the alpha/p frames stay (small); the copy of the restart state (liggghts.restart, particles.dump) goes
    for f in ("liggghts.restart", "particles.dump"):
        os.remove(os.path.join(dst, f))
    json.dump(res, open(done, "w"), indent=1)
    print("   ", {k: res[k] for k in ("cpu", "cpu_process", "wall", "t_det", "D_det", "dp_bed")}, flush=True)
    return res


if not a.report_only:
    pre = prefluidize()
    for s in SETTINGS:
        if not only or s["name"] in only:
            branch(s, pre)
pre = json.load(open(os.path.join(a.work, "pre", "done.json")))
rows = [json.load(open(os.path.join(a.work, n, "result.json"))) for n in names
        if os.path.exists(os.path.join(a.work, n, "result.json"))]
missing = [n for n in names if n not in [r["name"] for r in rows]]
ref = next((r for r in rows if r["name"] == "ref"), None)
if ref is None:
    sys.exit("no reference result yet")
Q = ("t_det", "D_det", "dp_bed")
for r in rows:
    for q in Q:
        r["err_" + q] = abs(r[q] - ref[q]) / abs(ref[q]) if r[q] == r[q] else float("inf")
    r["err_max"] = max(r["err_" + q] for q in Q)
    # cost measure: solver CPU per simulated second (to the detachment; a setting whose bubble detaches
    # later is not charged for the longer window)
    r["cpu_rate"] = r["cpu"] / (r["t_det"] if r["t_det"] == r["t_det"] else r["bed_time"])
for r in rows:
    r["speedup"] = ref["cpu_rate"] / r["cpu_rate"]
    r["within5"] = r["err_max"] <= 0.05
reps = [r for r in rows if r["knob"] == "scatter"]
scatter = {q: max((r["err_" + q] for r in reps), default=float("nan")) for q in Q}
for r in rows:
    r["within_scatter"] = all(r["err_" + q] <= scatter[q] for q in Q) if reps else ""
ok = [r for r in rows if r["within5"] and r["knob"] not in ("scatter", "repeat")]
best = min(ok, key=lambda r: r["cpu_rate"]) if ok else None
keys = ["name", "knob", "value", "kn", "dtdem", "tc_over_dtdem", "dtflow", "dem_per_flow", "grid", "kernel", "exchange", "seed",
        "cpu", "cpu_rate", "cpu_process", "wall", "speedup", "bed_time", "t_det", "D_det", "dp_bed", "dp_frames",
        "err_t_det", "err_D_det", "err_dp_bed", "err_max", "within5", "within_scatter"]
with open(os.path.join(a.out, "dem_injection.csv"), "w") as f:
    w = csv.DictWriter(f, keys, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
fmt = lambda v, p=4: ("%.*g" % (p, v)) if isinstance(v, float) else str(v)
pct = lambda e: "n/a" if e == float("inf") else f"{100 * e:.1f}"
md = [f"denseDemFoam, ch4-bubble-dem quick bed (22,560 × 3 mm, δ 9 mm), U_o = {a.velocity:g} m/s; shared pre-fluidization "
      f"0–{pre['tpre']} s at U_mf ({pre['cpu']:.0f} CPU-s, not in the table); frames every {1e3 * a.frame:g} ms. "
      "CPU = solver CPU (user + sys) from the restart to the detachment frame; CPU/s = that per simulated second "
      "(the cost measure: speed-up and recommendation); wall = the whole branch process (shared machine).",
      "",
      "| knob | value | DEM steps / flow step | CPU [s] | CPU/s [s/s] | wall [s] | speed-up | t_det [s] | D_det [m] | Δp bed [Pa] | error t_det / D_det / Δp [%] | within 5% | within scatter |",
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    tag = " (**recommended**)" if r is best else ""
    md.append(f"| {r['knob']} | {r['value']}{tag} | {r['dem_per_flow']} | {r['cpu']:.1f} | {r['cpu_rate']:.0f} | {r['wall']:.1f} | {r['speedup']:.2f}× | "
              f"{fmt(r['t_det'])} | {fmt(r['D_det'])} | {fmt(r['dp_bed'])} | "
              + ("– | " if r is ref else f"{pct(r['err_t_det'])} / {pct(r['err_D_det'])} / {pct(r['err_dp_bed'])} | ") +
              f"{'–' if r is ref else ('yes' if r['within5'] else 'no')} | {'–' if r is ref or not reps else ('yes' if r['within_scatter'] else 'no')} |")
md.append("")
md.append("Run-to-run scatter (largest over the perturbed repeats of the reference): " +
          (" / ".join(f"{q} {100 * scatter[q]:.1f}%" for q in Q) if reps else "not measured") + ".")
md.append("Recommended (fastest within 5% of the reference on all three, scatter runs excluded): " +
          (f"{best['knob']} = {best['value']}, {best['cpu_rate']:.0f} CPU-s per simulated s, {best['speedup']:.2f}× the reference's speed "
           f"(errors {pct(best['err_t_det'])} / {pct(best['err_D_det'])} / {pct(best['err_dp_bed'])} %"
           + (", within the run-to-run scatter" if best.get("within_scatter") is True else
              (", not all within the run-to-run scatter" if reps else "")) + ")." if best else "none within 5%."))
cost = sum(r["cpu_process"] for r in rows) + pre["cpu"]
md.append(f"Cost of the sweep: {cost:.0f} CPU-s ({cost / 60:.1f} CPU-min) for the pre-fluidization and {len(rows)} branches "
          f"(whole processes), wall {sum(r['wall'] for r in rows) + pre['wall']:.0f} s.")
if missing:
    md.append("Not run (missing rows): " + ", ".join(missing) + ".")
open(os.path.join(a.out, "dem_injection.md"), "w").write("\n".join(md) + "\n")
print("\n".join(md))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.8))
    markers = {"DEM step": "o", "k_n": "s", "coupling interval": "^", "void-fraction kernel": "D", "gas grid": "v",
               "drag update": "P", "combined": "*", "scatter": "x", "repeat": "+"}
    for i, (knob, mk) in enumerate(markers.items()):
        pts = [r for r in rows if r["knob"] == knob]
        if not pts:
            continue
        ys = [min(100 * r["err_max"], 100.0) for r in pts]
        ax.plot([r["cpu_rate"] for r in pts], ys, mk, color=f"C{i}", ms=7, label=knob, ls="none")
        for r, y in zip(pts, ys):
            label = {"scatter": f"seed {r['seed']}", "repeat": "repeat"}.get(knob, r["value"].split(" (")[0])
            ax.annotate(label, (r["cpu_rate"], y), fontsize=6, xytext=(4, 2), textcoords="offset points")
    ax.plot(ref["cpu_rate"], 0.0, "*", ms=14, color="k", label="reference")
    if best:
        ax.plot(best["cpu_rate"], 100 * best["err_max"], "o", ms=16, mfc="none", mec="C3", label="recommended")
    ax.axhline(5, color="grey", ls="--", lw=0.8)
    if reps and scatter["t_det"] == scatter["t_det"]:
        ax.axhline(100 * max(scatter.values()), color="C7", ls=":", lw=0.8, label="run-to-run scatter")
    ax.set_xscale("log")
    ax.set_xlabel("solver CPU time per simulated second [s/s] (to the detachment)")
    ax.set_ylabel("largest error vs reference [%] (t_det, D_det, Δp)")
    ax.set_title(f"denseDemFoam, ch4 injection {a.velocity:g} m/s, quick bed: one knob at a time", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "dem_injection.png"), dpi=120)
except ImportError:
    print("no matplotlib: no Pareto plot")
