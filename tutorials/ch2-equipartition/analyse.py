#!/usr/bin/python3
"""Post-processing of the ch2-equipartition runs (called by Allrun; run with /usr/bin/python3).

    analyse.py <run dir> <results dir> <Ergun drag name> <Beetstra drag name> <t_min [s]> <variant>

Per drag law (run/<variant>/<drag>/post/bed.dump, type 1 = 2.5 mm, type 2 = 3.5 mm):
  * `denseBed analyse temperature` on the CFD grid (local theta per species, thesis Eqs. 2.42-2.44:
    the cell's mass-weighted mean velocity from all particles, bed average Eq. 2.41; and global theta,
    the whole bed one cell) -> temperature_<tag>.csv;
  * `denseBed analyse segregation` (Eq. 2.40) -> segregation_<tag>.csv;
  * time averages from t_min (Eq. 2.46, the mean of the equally spaced snapshots) of theta per species:
    theta_ratio_<tag> = theta_2.5 / theta_3.5 (local, in J: equipartition is 1), its standard error
    from 5 blocks, and global over local theta.
Writes summary.csv and temperature.png. <tag> is "ergun" for the first drag law and "beetstra" for
the second.
"""
import csv
import io
import json
import math
import os
import re
import subprocess
import sys
import tempfile

run, out, drag_ergun, drag_beetstra, tmin, variant = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], float(sys.argv[5]), sys.argv[6]
os.makedirs(out, exist_ok=True)
TAGS = [("ergun", drag_ergun), ("beetstra", drag_beetstra)]
SPECIES = {1: "2.5mm", 2: "3.5mm"}
BLOCKS = 5
FULL_PARTICLES, FULL_TIME, FULL_DEM_DT = 33773, 10.0, 5e-6   # the full variant (Case D-like bed, README)


def finished(case):
    log = os.path.join(case, "log.denseDemFoam")
    return os.path.exists(log) and any(line.startswith("End") for line in open(log))


def complete_dump(case):
    """post/bed.dump, or (run still going) a temporary copy without its last, possibly half-written snapshot."""
    path = os.path.join(case, "post", "bed.dump")
    if finished(case):
        return path, None
    data = open(path, "rb").read()
    cut = data.rfind(b"ITEM: TIMESTEP")
    tmp = tempfile.NamedTemporaryFile(suffix=".dump", delete=False)
    tmp.write(data[:cut] if cut > 0 else b"")
    tmp.close()
    return tmp.name, tmp.name


def cli(args, cwd=None):
    r = subprocess.run(["denseBed", "analyse", *args], cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("analyse.py: denseBed analyse %s failed:\n%s" % (" ".join(args[:2]), r.stderr))
    return r.stdout


def table(text):
    return list(csv.DictReader(io.StringIO("\n".join(l for l in text.splitlines() if l and not l.startswith("#")))))


def mean(v):
    return sum(v) / len(v) if v else float("nan")


def cpu_seconds(case):
    """Sum of the solver's ExecutionTime over the chunks of the log (it restarts from 0 on a resume)."""
    log = os.path.join(case, "log.denseDemFoam")
    total, last = 0.0, 0.0
    for m in re.finditer(r"^ExecutionTime = ([0-9.e+-]+) s", open(log).read(), re.M):
        x = float(m.group(1))
        if x < last:
            total += last
        last = x
    return total + last


summary = [("quantity", "value", "unit")]
row = lambda q, v, u: summary.append((q, v if isinstance(v, str) else ("%.6g" % v), u))
series = {}
walls = {}
if os.path.exists(os.path.join(run, "timing.csv")):
    for line in open(os.path.join(run, "timing.csv")):
        name, _, sec = line.strip().partition(",")
        walls[name] = walls.get(name, 0.0) + float(sec)
rates = []
par = None
for tag, drag in TAGS:
    case = os.path.join(run, drag)
    if not os.path.exists(os.path.join(case, "post", "bed.dump")):
        print("analyse.py: %s has no post/bed.dump (not run yet)" % case, file=sys.stderr)
        continue
    par = json.load(open(os.path.join(case, "caseParameters.json")))
    W, H, D = par["width"], par["column"], par["depth"]
    nx, ny = par["cells"]
    dump, tmp = complete_dump(case)
    try:
        temp = cli(["temperature", dump, "--grid", "%d,%d,1" % (nx, ny), "--bounds", "0,%r,0,%r,0,%r" % (W, H, D),
                    "--density", "%r" % par["density"], "--dt", "%r" % par["demDt"], "--csv"])
        seg = cli(["segregation", dump, "--small", "1", "--large", "2", "--axis", "y", "--bottom", "0",
                   "--dt", "%r" % par["demDt"], "--csv"])
    finally:
        if tmp:
            os.unlink(tmp)
    open(os.path.join(out, "temperature_%s.csv" % tag), "w").write(temp)
    open(os.path.join(out, "segregation_%s.csv" % tag), "w").write(seg)
    # per time (first occurrence: a resumed run repeats the snapshot of its restart step)
    th = {}
    for r in table(temp):
        t, k = float(r["time[s]"]), int(r["type"])
        th.setdefault(t, {}).setdefault(k, (float(r["theta_local[J]"]), float(r["theta_global[J]"]), float(r["theta_local[m2/s2]"])))
    times = sorted(t for t in th if t >= tmin - 1e-9 and all(k in th[t] for k in SPECIES))
    srows = {float(r["time[s]"]): float(r["s"]) for r in table(seg)}
    series[tag] = dict(drag=drag, t=sorted(th), th=th, s=sorted(srows.items()))
    if len(times) < 2:
        row("theta_ratio_%s" % tag, "nan", "-")
        continue
    avg = {k: [mean([th[t][k][j] for t in times]) for j in range(3)] for k in SPECIES}
    row("theta_ratio_%s" % tag, avg[1][0] / avg[2][0], "-")
    # standard error of the ratio from BLOCKS contiguous blocks of the averaging window
    nb = min(BLOCKS, len(times))
    blocks = [times[i * len(times) // nb:(i + 1) * len(times) // nb] for i in range(nb)]
    br = [mean([th[t][1][0] for t in b]) / mean([th[t][2][0] for t in b]) for b in blocks if b]
    if len(br) > 1:
        m = mean(br)
        row("theta_ratio_%s_se" % tag, math.sqrt(sum((x - m) ** 2 for x in br) / (len(br) - 1) / len(br)), "-")
    row("theta_ratio_m2s2_%s" % tag, avg[1][2] / avg[2][2], "-")
    gl = {k: avg[k][1] / avg[k][0] for k in SPECIES}
    row("theta_global_over_local_%s" % tag, mean(list(gl.values())), "-")
    for k, name in SPECIES.items():
        row("theta_global_over_local_%s_%s" % (name, tag), gl[k], "-")
    for k, name in SPECIES.items():
        row("theta_local_%s_%s" % (name, tag), avg[k][0], "J")
        row("theta_global_%s_%s" % (name, tag), avg[k][1], "J")
        row("theta_local_m2s2_%s_%s" % (name, tag), avg[k][2], "m2/s2")
    row("s_mean_%s" % tag, mean([s for t, s in srows.items() if t >= tmin - 1e-9]), "-")
    row("samples_%s" % tag, len(times), "-")
    row("t_reached_%s" % tag, max(th), "s")
    if drag in walls:
        row("wall_time_%s" % tag, "%.0f" % walls[drag], "s")
    cpu = cpu_seconds(case)
    row("cpu_%s" % tag, "%.1f" % cpu, "s")
    if cpu > 0:
        rates.append(sum(par["counts"]) * max(th) / par["demDt"] / cpu)
# the headline: global over local theta of the Beetstra run (mean of the two species)
values = {q: v for q, v, _ in summary[1:]}
if "theta_global_over_local_beetstra" in values:
    summary.append(("theta_global_over_local", values["theta_global_over_local_beetstra"], "-"))
if walls:
    row("wall_time_total", "%.0f" % sum(walls.values()), "s")
if par:
    row("N_2.5mm", par["counts"][0], "-")
    row("N_3.5mm", par["counts"][1], "-")
    row("h0", par["h0"], "m")
    row("width", par["width"], "m")
    row("depth", par["depth"], "m")
    row("U", par["U"], "m/s")
    row("k_n", par["kn"], "N/m")
    row("dt_DEM", par["demDt"], "s")
    row("dt_flow", par["flowDt"], "s")
    row("t_min", tmin, "s")
    row("snapshot_interval", par["dump"], "s")
    row("grid_cells_x", par["cells"][0], "-")
    row("grid_cells_y", par["cells"][1], "-")
if rates and variant != "smoke":
    r = mean(rates)
    row("particle_steps_per_cpu_s", r, "1/s")
    # projected from this run's throughput: the full variant's 33,773 particles, 10 s, DEM step 5e-6 s
    row("projected_full_cpu_per_drag", FULL_PARTICLES * FULL_TIME / FULL_DEM_DT / r / 3600, "h")
with open(os.path.join(out, "summary.csv"), "w") as f:
    csv.writer(f, lineterminator="\n").writerows(summary)
for q, v, u in summary[1:]:
    print("  %-36s %14s %s" % (q, v, u))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("analyse.py: no matplotlib for %s: the CSV results are complete, no figure" % sys.executable)
    sys.exit(0)
if not series:
    sys.exit(0)
fig, ax = plt.subplots(2, 2, figsize=(11, 7.5))
styles = {"ergun": "-", "beetstra": "--"}
colours = {1: "tab:blue", 2: "tab:green"}
for tag, sr in series.items():
    t = [x for x in sr["t"] if all(k in sr["th"][x] for k in SPECIES)]
    for k, name in SPECIES.items():
        ax[0, 0].semilogy(t, [sr["th"][x][k][0] for x in t], styles[tag], color=colours[k], lw=1,
                          label="%s mm, %s" % (name[:-2], sr["drag"]))
        ax[0, 1].semilogy(t, [sr["th"][x][k][1] for x in t], styles[tag], color=colours[k], lw=1,
                          label="%s mm, %s" % (name[:-2], sr["drag"]))
    ratio = [sr["th"][x][1][0] / sr["th"][x][2][0] if sr["th"][x][2][0] > 0 else float("nan") for x in t]
    line, = ax[1, 0].plot(t, ratio, styles[tag], lw=1, label=sr["drag"])
    v = values.get("theta_ratio_%s" % tag)
    if v not in (None, "nan"):
        ax[1, 0].plot([tmin, t[-1]], [float(v)] * 2, ":", color=line.get_color(), lw=2,
                      label="%s, mean from %g s: %.3f" % (sr["drag"], tmin, float(v)))
    ax[1, 1].plot([a for a, _ in sr["s"]], [b for _, b in sr["s"]], styles[tag], lw=1, label=sr["drag"])
ax[1, 0].axhline(1.0, color="k", lw=0.8, label="equipartition")
for a_ in ax.flat:
    a_.axvline(tmin, color="grey", lw=0.8, ls=":")
    a_.set_xlabel("time [s]")
    a_.grid(True, alpha=0.3)
    a_.legend(fontsize=7)
ax[0, 0].set_ylabel("local granular temperature [J]")
ax[0, 1].set_ylabel("global granular temperature [J]")
ax[1, 0].set_ylabel(r"$\theta_{2.5}/\theta_{3.5}$ (local, J)")
ax[1, 1].set_ylabel("segregation index s")
ax[1, 0].set_ylim(0, max(3.0, ax[1, 0].get_ylim()[1] if variant == "smoke" else 3.0))
fig.suptitle("50/50 2.5/3.5 mm glass, U = %g m/s, %d + %d particles, %s variant" %
             (par["U"], par["counts"][0], par["counts"][1], variant), fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(out, "temperature.png"), dpi=110)
print("wrote", os.path.join(out, "temperature.png"))
