#!/usr/bin/python3
"""Post-processing of the ch4-bubble-tfm runs (called by Allrun; run with /usr/bin/python3).

    analyse.py <run dir> <results dir> <velocities, e.g. 10,15,20> <orifice start [s]>

Per velocity: `denseBed analyse bubbles` on every written alpha.solids (eps = 1 - alpha.solids, contour
0.8, the orifice = the bottom cells within the 14 mm slot) -> bubbles_U<v>.csv; the bubble on the
orifice against the time since the orifice opened -> attached_U<v>.csv; detachment time and diameter
(models.md §5.4: the first frame whose bubble no longer holds an orifice cell). With the approximate
models of thesis §4.2 (`denseBed bubble-model`, Cases 1-3) in summary.csv, and bubble_diameter.png.
"""
import csv
import io
import os
import re
import subprocess
import sys

run, out, velocities, start = sys.argv[1], sys.argv[2], sys.argv[3].split(","), float(sys.argv[4])
W, DEPTH, U_BG, ORIFICE = 0.21, 0.015, 1.07, 0.014
os.makedirs(out, exist_ok=True)
summary = [("quantity", "value", "unit")]
series = {}


def frames(case):
    """Written times with an alpha.solids; a run still going (no End in its log) drops its newest one."""
    ts = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and
                 os.path.exists(os.path.join(case, d, "alpha.solids"))), key=float)
    log = os.path.join(case, "log.denseTfmFoam")
    done = os.path.exists(log) and any(line.startswith("End") for line in open(log))
    return ts if done else ts[:-1]


for v in velocities:
    case = os.path.join(run, f"U{v}")
    ts = frames(case) if os.path.isdir(case) else []
    if not ts:
        summary += [(f"t_det_{v}", "nan", "s"), (f"D_det_{v}", "nan", "m")]
        continue
    cmd = ["denseBed", "analyse", "bubbles", *[f"{t}/alpha.solids" for t in ts], "--solids-fraction", "--mesh",
           "constant/polyMesh", "--contour", "0.8", "--orifice", f"{W / 2 - ORIFICE / 2},{W / 2 + ORIFICE / 2}", "--p", "p", "--csv"]
    text = subprocess.run(cmd, cwd=case, capture_output=True, text=True, check=True).stdout
    open(os.path.join(out, f"bubbles_U{v}.csv"), "w").write(text)
    rows = list(csv.DictReader(io.StringIO("\n".join(l for l in text.splitlines() if not l.startswith("#")))))
    attached = {}
    for r in rows:
        if r["orifice"] == "yes":
            t = float(r["time[s]"])
            if t not in attached or float(r["D_eq[m]"]) > attached[t][0]:
                attached[t] = (float(r["D_eq[m]"]), float(r["x_c[m]"]), float(r["y_c[m]"]), float(r["area[m2]"]))
    with open(os.path.join(out, f"attached_U{v}.csv"), "w") as f:
        f.write("t_since_injection[s],D_eq[m],x_c[m],y_c[m],area[m2]\n")
        for t in sorted(attached):
            f.write("%.6g,%.6g,%.6g,%.6g,%.6g\n" % ((t - start,) + attached[t]))
    series[v] = sorted((t - start, d[0]) for t, d in attached.items())
    m = re.search(r"# detachment at t = ([0-9.e+-]+) s \(attached at ([0-9.e+-]+) s\), D_eq = ([0-9.e+-]+) m", text)
    if m:
        summary += [(f"t_det_{v}", "%.6g" % (float(m.group(1)) - start), "s"), (f"D_det_{v}", m.group(3), "m"),
                    (f"t_attached_last_{v}", "%.6g" % (float(m.group(2)) - start), "s")]
    else:
        summary += [(f"t_det_{v}", "nan", "s"), (f"D_det_{v}", "nan", "m")]
    summary.append((f"t_run_reached_{v}", "%.6g" % (float(ts[-1]) - start), "s"))
    log = os.path.join(case, "log.denseTfmFoam")
    cpu = [float(x) for x in re.findall(r"^ExecutionTime = ([0-9.e+-]+) s", open(log).read(), re.M)] if os.path.exists(log) else []
    if cpu:
        summary.append((f"cpu_U{v}", "%.1f" % cpu[-1], "s"))

# Wall time of each run (Allrun's timing.csv; the chunks of a resumed run are added up).
timing = os.path.join(run, "timing.csv")
if os.path.exists(timing):
    walls = {}
    for line in open(timing):
        name, _, sec = line.strip().partition(",")
        if name.startswith("U") and sec:
            walls[name[1:]] = walls.get(name[1:], 0.0) + float(sec)
    for v in velocities:
        if v in walls:
            summary.append((f"wall_time_{v}", "%.0f" % walls[v], "s"))
mesh = open(os.path.join(run, f"U{velocities[0]}", "system", "blockMeshDict")).read() if series else ""
cells = re.search(r"\((\d+) (\d+) 1\)", mesh)
if cells:
    summary += [("cells_x", cells.group(1), "-"), ("cells_y", cells.group(2), "-")]
summary += [("contour", "0.8", "-"), ("U_bg", str(U_BG), "m/s"), ("orifice_width", str(ORIFICE), "m"), ("t_orifice_opens", str(start), "s")]
models = subprocess.run(["denseBed", "bubble-model", "--Uo", ",".join(velocities), "--width", str(ORIFICE), "--depth", str(DEPTH),
                         "--umf", str(U_BG), "--csv"], capture_output=True, text=True, check=True).stdout
open(os.path.join(out, "models.csv"), "w").write(models)
for r in csv.DictReader(io.StringIO(models)):
    summary += [(f"t_det_case{r['case']}_{r['U_o[m/s]']}", r["t_det[s]"], "s"), (f"D_det_case{r['case']}_{r['U_o[m/s]']}", r["D_det[m]"], "m")]
with open(os.path.join(out, "summary.csv"), "w") as f:
    csv.writer(f, lineterminator="\n").writerows(summary)
for q, val, unit in summary[1:]:
    print(f"  {q:24s} {val:>12s} {unit}")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("analyse.py: no matplotlib for %s: the CSV results are complete, no figure" % sys.executable)
    sys.exit(0)
values = {q: val for q, val, _ in summary[1:]}
fig, ax = plt.subplots(figsize=(7, 4.5))
for k, v in enumerate(velocities):
    if not series.get(v):
        continue
    t, d = zip(*series[v])
    line, = ax.plot(t, d, ".-", ms=3, lw=1, label=f"TFM, U$_o$ = {v} m/s")
    td, dd = float(values.get(f"t_det_{v}", "nan")), float(values.get(f"D_det_{v}", "nan"))
    if td == td:
        ax.plot([td], [dd], "*", ms=12, color=line.get_color())
    tc, dc = float(values.get(f"t_det_case3_{v}", "nan")), float(values.get(f"D_det_case3_{v}", "nan"))
    ax.plot([tc], [dc], "s", mfc="none", color=line.get_color(), label=f"Caram-Hsu (Case 3), {v} m/s")
ax.set_xlabel("time since the orifice opened [s]")
ax.set_ylabel("bubble equivalent diameter D$_{eq}$ [m]")
ax.set_title(f"2 mm glass, 0.21 x 0.015 m bed, {values.get('cells_x', '?')} x {values.get('cells_y', '?')} cells; * detachment")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(out, "bubble_diameter.png"), dpi=120)
print("wrote", os.path.join(out, "bubble_diameter.png"))
