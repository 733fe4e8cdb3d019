#!/usr/bin/env python3
"""Post-processing of the issue-5 peer comparison (bench/tfm/run_peer_comparison.sh).

  analyse_peer.py compare <tpef case> <tfm case> <results dir> [--from 0.5] [--to 2.0] [--tag TAG]
  analyse_peer.py sweep <results dir> <label>=<case> ...     (label: <solver>:<factor>:<dt>)

Bed height: h_bed = 2 x the solids-volume-weighted mean height, 2 sum(alpha_s V y)/sum(alpha_s V) (a bed
of uniform alpha_s from 0 to H gives H); also h95, the height below which 95% of the solids volume lies.
Pressure drop: dp = <p>(bottom cell row, y = 0.0025 m) - <p>(cell row at y = 0.9025 m), row means of the
written gas pressure p (both solvers: p includes the hydrostatic part; the gas head between the two rows
is 10.6 Pa and the same in both). Time averages: mean over the written times t in [from, to].
Sweep: h_bed and dp are also averaged over the second half of each run (a check of the dt sensitivity).
Bounded: min alpha_s >= -1e-6 and max alpha_s <= alpha_max + 1e-6 in every written field, every value
finite, no "nan" in the log, exit status 0 and the last time reached. The sweep also lists the alpha
extremes the solvers print after every alpha solve (every PIMPLE iteration), with the same tolerance.
"""
import argparse
import csv
import math
import os
import re
import sys

NX, NY, DY = 30, 200, 0.005
ALPHA_MAX = 0.62
TOL = 1e-6
P_ROW_TOP = 180          # cell row centred at y = 0.9025 m
SOLVERS = {"tpef": ("twoPhaseEulerFoam", "alpha.particles"), "tfm": ("denseTfmFoam", "alpha.solids")}


def read_scalar_field(path, n):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    if m is None:
        u = re.search(r"internalField\s+uniform\s+([^;]+);", text)
        return [float(u.group(1))] * n
    vals = text[m.end():].split(")", 1)[0].split()
    out = []
    for v in vals:
        try:
            out.append(float(v))
        except ValueError:
            out.append(float("nan"))
    assert len(out) == int(m.group(1)) == n, (path, len(out))
    return out


def times(case):
    ts = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)):
            ts.append((t, d))
    return sorted(ts)


def series(case, alpha_name, nx=NX, ny=NY):
    """Per written time: t, h_bed, h95, dp, min alpha, max alpha, all finite (grid nx x ny over 0.15 x 1 m;
    dp between the bottom row and the row centred nearest y = 0.9025 m)."""
    n = nx * ny
    dy = 1.0 / ny
    top = min(ny - 1, int(round(0.9025 / dy - 0.5)))
    rows = []
    for t, d in times(case):
        fa = os.path.join(case, d, alpha_name)
        fp = os.path.join(case, d, "p")
        if not (os.path.exists(fa) and os.path.exists(fp)):
            continue
        a = read_scalar_field(fa, n)
        p = read_scalar_field(fp, n)
        finite = all(math.isfinite(x) for x in a) and all(math.isfinite(x) for x in p)
        row_a = [sum(a[j * nx:(j + 1) * nx]) / nx for j in range(ny)]
        tot = sum(row_a)
        h_bed = 2 * sum(row_a[j] * (j + 0.5) * dy for j in range(ny)) / tot if tot > 0 else float("nan")
        acc, h95 = 0.0, float("nan")
        for j in range(ny):
            if acc + row_a[j] >= 0.95 * tot:
                h95 = (j + (0.95 * tot - acc) / row_a[j]) * dy
                break
            acc += row_a[j]
        pb = sum(p[0:nx]) / nx
        pt = sum(p[top * nx:(top + 1) * nx]) / nx
        rows.append(dict(t=t, h_bed=h_bed, h95=h95, dp=pb - pt, amin=min(a), amax=max(a), finite=finite,
                         solids=tot / ny))
    return rows


def read_vector_y(path, n):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", text)
    if m is None:
        u = re.search(r"internalField\s+uniform\s+\(([^)]*)\)", text)
        return [float(u.group(1).split()[1])] * n
    v = re.findall(r"\(([^()]*)\)", text[m.end():])[:n]
    assert len(v) == n, path
    return [float(x.split()[1]) for x in v]


def momentum_balance(case, solver, t_from, t_to):
    """Vertical momentum balance per area of the material between the two pressure rows (centres
    y = 0.0025 and 0.9025 m, the end rows counted half), mean over [t_from, t_to]:
    R = <dp> - <W> - [M(t_to) - M(t_from)]/(t_to - t_from), W = g sum (rho_s a + rho_g (1 - a)) dy,
    M = sum (rho_s a U_s + rho_g (1 - a) U_g) dy. R is the mean vertical force per area that the walls
    (and the momentum flux through the two rows) put on that material: it must be <= 0 where the solids
    flow down along the walls. Returns (W mean, dM/dt mean, R)."""
    n = NX * NY
    an = SOLVERS[solver][1]
    us, ug = ("U.particles", "U.air") if solver == "tpef" else ("U.solids", "U.gas")
    rho_s, rho_g, g = 2500.0, 1.2, 9.81
    wts = [0.5 if j in (0, P_ROW_TOP) else 1.0 for j in range(P_ROW_TOP + 1)]
    W, dps, M = [], [], {}
    for t, d in times(case):
        if not (t_from - 1e-9 <= t <= t_to + 1e-9):
            continue
        a = read_scalar_field(os.path.join(case, d, an), n)
        p = read_scalar_field(os.path.join(case, d, "p"), n)
        ra = [sum(a[j * NX:(j + 1) * NX]) / NX for j in range(P_ROW_TOP + 1)]
        W.append(g * DY * sum(w * (rho_s * x + rho_g * (1 - x)) for w, x in zip(wts, ra)))
        dps.append(sum(p[0:NX]) / NX - sum(p[P_ROW_TOP * NX:(P_ROW_TOP + 1) * NX]) / NX)
        if abs(t - t_from) < 1e-9 or abs(t - t_to) < 1e-9:
            u1, u2 = read_vector_y(os.path.join(case, d, us), n), read_vector_y(os.path.join(case, d, ug), n)
            M[round(t, 9)] = DY / NX * sum(
                wts[j] * sum(rho_s * a[c] * u1[c] + rho_g * (1 - a[c]) * u2[c] for c in range(j * NX, (j + 1) * NX))
                for j in range(P_ROW_TOP + 1))
    dMdt = (M[round(t_to, 9)] - M[round(t_from, 9)]) / (t_to - t_from) if len(M) == 2 else float("nan")
    return mean(W), dMdt, mean(dps) - mean(W) - dMdt


def log_timing(log):
    """[(simulated time, ExecutionTime, ClockTime)] from an OpenFOAM log."""
    out, t = [], None
    for line in open(log, errors="replace"):
        if line.startswith("Time = "):
            try:
                t = float(line.split()[2])
            except (IndexError, ValueError):
                pass
        elif line.startswith("ExecutionTime") and t is not None:
            f = line.split()
            out.append((t, float(f[2]), float(f[6])))
    return out


def rate(timing, t0, t1):
    """CPU and wall seconds per simulated second between the log entries nearest t0 and t1."""
    sel = [x for x in timing if t0 - 1e-9 <= x[0] <= t1 + 1e-9]
    if len(sel) < 2 or sel[-1][0] <= sel[0][0]:
        return float("nan"), float("nan")
    a, b = sel[0], sel[-1]
    return (b[1] - a[1]) / (b[0] - a[0]), (b[2] - a[2]) / (b[0] - a[0])


def status(case, solver):
    log = os.path.join(case, "log." + SOLVERS[solver][0])
    info = {}
    rc = os.path.join(case, "rc")
    info["rc"] = int(open(rc).read().strip()) if os.path.exists(rc) else None
    wall = os.path.join(case, "wall")
    info["wall"] = float(open(wall).read().strip()) if os.path.exists(wall) else float("nan")
    text = open(log, errors="replace").read() if os.path.exists(log) else ""
    info["nan_log"] = re.search(r"\bnan\b", text, re.I) is not None
    info["end"] = re.search(r"^End\s*$", text, re.M) is not None
    timing = log_timing(log) if text else []
    info["timing"] = timing
    info["t_last"] = timing[-1][0] if timing else 0.0
    info["exec"] = timing[-1][1] if timing else float("nan")
    info["clock"] = timing[-1][2] if timing else float("nan")
    err = ""
    if "sigFpe::sigHandler" in text:
        frames = [f for f in re.findall(r"^#\d+\s+(Foam::\S+?)\(", text, re.M)
                  if not f.startswith(("Foam::error::", "Foam::sigFpe::"))]
        err = "SIGFPE in " + " < ".join(frames[:3])
    elif "Segmentation" in text or "sigSegv" in text:
        err = "SIGSEGV"
    m = re.search(r"FOAM FATAL[^\n]*\n(?:[^\n]*\n){0,4}", text)
    if m and not err:
        err = " ".join(m.group(0).split())[:160]
    if info["rc"] == 124:
        err = (err + "; " if err else "") + "stopped by the wall-time limit"
    info["error"] = err
    # alpha extremes as printed in the log, every MULES solve (every PIMPLE iteration)
    if solver == "tpef":
        ext = re.findall(r"Min\(alpha\.particles\) = (\S+)\s+Max\(alpha\.particles\) = (\S+)", text)
    else:
        ext = re.findall(r"alpha\.solids: min (\S+) max (\S+) solids volume", text)
    lo = [float(x[0]) for x in ext]
    hi = [float(x[1]) for x in ext]
    info["log_min"] = min(lo) if lo else float("nan")
    info["log_max"] = max(hi) if hi else float("nan")
    info["log_out"] = sum(1 for x, y in zip(lo, hi) if x < -TOL or y > ALPHA_MAX + TOL)
    return info


def mean(v):
    v = [x for x in v if math.isfinite(x)]
    return sum(v) / len(v) if v else float("nan")


def compare(a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(a.results, exist_ok=True)
    res = {}
    for solver, case in (("tpef", a.tpef), ("tfm", a.tfm)):
        s = series(case, SOLVERS[solver][1])
        st = status(case, solver)
        win = [r for r in s if a.t_from - 1e-9 <= r["t"] <= a.t_to + 1e-9]
        cpu_w, wall_w = rate(st["timing"], a.t_from, a.t_to)
        res[solver] = dict(series=s, st=st, win=win, h_bed=mean([r["h_bed"] for r in win]),
                           h95=mean([r["h95"] for r in win]), dp=mean([r["dp"] for r in win]),
                           cpu_w=cpu_w, wall_w=wall_w,
                           cpu_total=st["exec"] / st["t_last"] if st["t_last"] else float("nan"),
                           wall_total=st["wall"] / st["t_last"] if st["t_last"] else float("nan"),
                           amin=min(r["amin"] for r in s), amax=max(r["amax"] for r in s),
                           bounded=all(r["finite"] for r in s) and min(r["amin"] for r in s) >= -TOL
                           and max(r["amax"] for r in s) <= ALPHA_MAX + TOL and not st["nan_log"]
                           and st["rc"] == 0 and st["end"])
        with open(os.path.join(a.results, f"peer_series_{solver}{a.tag}.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t_s", "h_bed_m", "h95_m", "dp_Pa", "alpha_min", "alpha_max"])
            for r in s:
                w.writerow([f"{r['t']:g}", f"{r['h_bed']:.5f}", f"{r['h95']:.5f}", f"{r['dp']:.2f}",
                            f"{r['amin']:.6g}", f"{r['amax']:.6g}"])

    T, D = res["tpef"], res["tfm"]
    pct = lambda x, ref: 100.0 * (x - ref) / ref
    tm = 0.5 * (a.t_from + a.t_to)

    def half(R, i, key):   # mean over the first (i = 0) or second (i = 1) half of the window
        return mean([r[key] for r in R["win"] if (r["t"] <= tm + 1e-9 if i == 0 else r["t"] >= tm - 1e-9)])
    rows = [
        ("bed height h_bed = 2 x solids-weighted mean y [m]", T["h_bed"], D["h_bed"], pct(D["h_bed"], T["h_bed"])),
        ("bed expansion h_bed / 0.5 m [-]", T["h_bed"] / 0.5, D["h_bed"] / 0.5, pct(D["h_bed"], T["h_bed"])),
        ("h95 (95% of solids below) [m]", T["h95"], D["h95"], pct(D["h95"], T["h95"])),
        ("pressure drop y 0.0025 -> 0.9025 m [Pa]", T["dp"], D["dp"], pct(D["dp"], T["dp"])),
        ("bed height h_bed, first half of the window [m]", half(T, 0, "h_bed"), half(D, 0, "h_bed"),
         pct(half(D, 0, "h_bed"), half(T, 0, "h_bed"))),
        ("bed height h_bed, second half of the window [m]", half(T, 1, "h_bed"), half(D, 1, "h_bed"),
         pct(half(D, 1, "h_bed"), half(T, 1, "h_bed"))),
        ("pressure drop, first half of the window [Pa]", half(T, 0, "dp"), half(D, 0, "dp"),
         pct(half(D, 0, "dp"), half(T, 0, "dp"))),
        ("pressure drop, second half of the window [Pa]", half(T, 1, "dp"), half(D, 1, "dp"),
         pct(half(D, 1, "dp"), half(T, 1, "dp"))),
        ("CPU s per simulated s, window", T["cpu_w"], D["cpu_w"], T["cpu_w"] / D["cpu_w"]),
        ("wall s per simulated s, window (log ClockTime)", T["wall_w"], D["wall_w"], T["wall_w"] / D["wall_w"]),
        ("CPU s per simulated s, whole run (ExecutionTime)", T["cpu_total"], D["cpu_total"], T["cpu_total"] / D["cpu_total"]),
        ("wall s per simulated s, whole run (/usr/bin/time)", T["wall_total"], D["wall_total"], T["wall_total"] / D["wall_total"]),
        ("min alpha_s over all written fields", T["amin"], D["amin"], float("nan")),
        ("max alpha_s over all written fields", T["amax"], D["amax"], float("nan")),
    ]
    mb = {k: momentum_balance(c, k, a.t_from, a.t_to) for k, c in (("tpef", a.tpef), ("tfm", a.tfm))}
    rows += [
        ("weight per area between the p rows, window mean [Pa]", mb["tpef"][0], mb["tfm"][0], float("nan")),
        ("(dp - weight)/weight [%]", pct(T["dp"], mb["tpef"][0]), pct(D["dp"], mb["tfm"][0]), float("nan")),
        ("momentum change per area dM/dt, window mean [Pa]", mb["tpef"][1], mb["tfm"][1], float("nan")),
        ("residual R = dp - W - dM/dt (wall force per area) [Pa]", mb["tpef"][2], mb["tfm"][2], float("nan")),
    ]
    out = os.path.join(a.results, f"peer_comparison{a.tag}.csv")
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "twoPhaseEulerFoam", "denseTfmFoam", "difference_pct_or_ratio"])
        for q, x, y, z in rows:
            w.writerow([q, f"{x:.6g}", f"{y:.6g}", f"{z:.4g}"])
        w.writerow(["bounded (0<=alpha<=alpha_max, finite, End)", T["bounded"], D["bounded"], ""])
        w.writerow(["averaging window [s]", f"{a.t_from:g}-{a.t_to:g}", f"{a.t_from:g}-{a.t_to:g}", ""])
        w.writerow(["written times in window", len(T["win"]), len(D["win"]), ""])
    for q, x, y, z in rows:
        print(f"{q:55s} {x:12.6g} {y:12.6g} {z:10.4g}")
    print("bounded:", T["bounded"], D["bounded"])
    print("wrote", out)

    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for solver, lab, c in (("tpef", "twoPhaseEulerFoam", "C0"), ("tfm", "denseTfmFoam", "C3")):
        s = res[solver]["series"]
        t = [r["t"] for r in s]
        ax[0].plot(t, [r["h_bed"] for r in s], c, label=f"{lab}: 2 x mean height")
        ax[0].plot(t, [r["h95"] for r in s], c, ls=":", label=f"{lab}: h95")
        ax[1].plot(t, [r["dp"] for r in s], c, label=lab)
        ax[0].axhline(res[solver]["h_bed"], color=c, lw=0.8, ls="--")
        ax[1].axhline(res[solver]["dp"], color=c, lw=0.8, ls="--")
    for x in ax:
        x.axvspan(a.t_from, a.t_to, color="0.9", zorder=0)
    W = 0.55 * 0.5 * (2500 - 1.2) * 9.81
    ax[1].axhline(W, color="k", lw=0.8, ls="-.", label=f"bed weight per area {W:.0f} Pa")
    ax[0].set_ylabel("bed height [m]")
    ax[1].set_ylabel("p(y=0.0025) - p(y=0.9025) [Pa]")
    ax[1].set_xlabel("t [s]")
    ax[0].legend(fontsize=8)
    ax[1].legend(fontsize=8)
    ax[0].set_title("laminar/fluidisedBed, kinetic theory, same closures (dashed: window means)")
    fig.tight_layout()
    png = os.path.join(a.results, f"peer_comparison{a.tag}.png")
    fig.savefig(png, dpi=110)
    print("wrote", png)


def sweep(a):
    os.makedirs(a.results, exist_ok=True)
    out = os.path.join(a.results, a.out)
    rows = []
    a.runs.sort(key=lambda x: (x.split(":")[0] != "tpef", float(x.split(":")[1])))
    for item in a.runs:
        label, case = item.split("=", 1)
        solver, factor, dt = label.split(":")
        s = series(case, SOLVERS[solver][1]) if os.path.isdir(case) else []
        st = status(case, solver)
        amin = min((r["amin"] for r in s), default=float("nan"))
        amax = max((r["amax"] for r in s), default=float("nan"))
        finite = all(r["finite"] for r in s)
        bounded = (bool(s) and finite and amin >= -TOL and amax <= ALPHA_MAX + TOL and not st["nan_log"]
                   and st["rc"] == 0 and st["end"])
        t_end = max((r["t"] for r in s), default=0.0)
        late = [r for r in s if r["t"] >= 0.5 * t_end - 1e-9 and r["t"] > 0]
        rows.append([SOLVERS[solver][0], factor, dt, f"{st['t_last']:g}", st["rc"], st["end"], st["nan_log"],
                     finite, f"{amin:.6g}", f"{amax:.6g}", "yes" if bounded else "no",
                     f"{mean([r['h_bed'] for r in late]):.4f}", f"{mean([r['dp'] for r in late]):.1f}",
                     f"{st['log_min']:.3g}", f"{st['log_max']:.4g}", st["log_out"],
                     f"{st['exec']:g}", f"{st['exec'] / st['t_last']:.1f}" if st["t_last"] else "nan", st["error"]])
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["solver", "dt_factor", "dt_s", "t_reached_s", "exit_status", "End", "nan_in_log",
                    "fields_finite", "alpha_min", "alpha_max", "bounded", "h_bed_m_second_half",
                    "dp_Pa_second_half", "log_alpha_min", "log_alpha_max", "log_iterations_out_of_bounds",
                    "ExecutionTime_s", "CPU_s_per_simulated_s", "failure"])
        w.writerows(rows)
    for r in rows:
        print(*r, sep=" | ")
    for solver in SOLVERS.values():
        ok = [float(r[2]) for r in rows if r[0] == solver[0] and r[10] == "yes"]
        ok2 = [float(r[2]) for r in rows if r[0] == solver[0] and r[10] == "yes" and r[15] == 0]
        print(f"largest bounded dt tried, {solver[0]}: written fields {max(ok) if ok else 'none'}, "
              f"every logged iteration {max(ok2) if ok2 else 'none'}")
    print("wrote", out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sp = ap.add_subparsers(dest="mode", required=True)
    c = sp.add_parser("compare")
    c.add_argument("tpef")
    c.add_argument("tfm")
    c.add_argument("results")
    c.add_argument("--from", dest="t_from", type=float, default=0.5)
    c.add_argument("--to", dest="t_to", type=float, default=2.0)
    c.add_argument("--tag", default="", help="suffix of the output names")
    s = sp.add_parser("sweep")
    s.add_argument("results")
    s.add_argument("runs", nargs="+")
    s.add_argument("--out", default="dt_sweep.csv", help="name of the CSV in the results dir")
    a = ap.parse_args()
    compare(a) if a.mode == "compare" else sweep(a)


if __name__ == "__main__":
    sys.exit(main())
