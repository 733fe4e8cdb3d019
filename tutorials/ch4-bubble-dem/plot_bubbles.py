#!/usr/bin/python3
"""Figures of the ch4-bubble-dem tutorial (called by analyse.sh; run with /usr/bin/python3).

    plot_bubbles.py <results dir> <velocities, e.g. 10,15,20> [<run dir>]

Reads summary.csv and attached_U<v>.csv (the bubble on the orifice against the time since the start of
the injection) from the results directory and writes
  model_curves.csv      D(t) of the approximate models Case 1 (U_ex = 0) and Case 2 (U_ex = U_mf), Eqs. 4.1/4.2,
                        integrated here (RK4) in A = R^2, P = R^2 dS/dt, S; their detachment times are checked
                        against `denseBed bubble-model` (models rows of summary.csv) to 0.5 %
  bubble_diameter.png   D_eq(t) of the DEM bubble beside Cases 1/2 (curves) and Case 3 (its detachment point)
  detachment.png        t_det and D_det against U_o: DEM and Cases 1-3
  snapshots.png         (with a run dir) the void fraction at the detachment frame, contour 0.8
The CSV files are written without matplotlib; without it the figures are skipped with one line.
"""
import csv
import math
import os
import sys


def read_summary(path):
    values = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            try:
                values[r["quantity"]] = float(r["value"])
            except ValueError:
                values[r["quantity"]] = float("nan")
    return values


def read_attached(path):
    t, d = [], []
    if os.path.exists(path):
        with open(path) as f:
            for r in csv.DictReader(f):
                t.append(float(r["t_since_injection[s]"]))
                d.append(float(r["D_eq[m]"]))
    return t, d


def model_curve(uo, uex, w=0.014, g=9.81, co=1.0, h=1e-5, tmax=2.0):
    """Eqs. 4.1/4.2 for a cylindrical bubble, constant U_ex: dA/dt = q - 2 U_ex sqrt(A) (q = Q/(pi delta)
    = U_o w/pi), dP/dt = g A/C_o, dS/dt = P/A, from the exact small-t start A = q t, P = g q t^2/(2 C_o),
    S = g t^2/(4 C_o); stops at S = R (detachment, linear interpolation within the last step)."""
    q = uo * w / math.pi

    def rhs(y):
        a, p, s = y
        return (q - 2.0 * uex * math.sqrt(max(a, 0.0)), g * a / co, p / a)

    t = 1e-5
    y = (q * t, g * q * t * t / (2 * co), g * t * t / (4 * co))
    ts, ds = [0.0, t], [0.0, 2 * math.sqrt(y[0])]
    while t < tmax:
        k1 = rhs(y)
        k2 = rhs(tuple(y[i] + 0.5 * h * k1[i] for i in range(3)))
        k3 = rhs(tuple(y[i] + 0.5 * h * k2[i] for i in range(3)))
        k4 = rhs(tuple(y[i] + h * k3[i] for i in range(3)))
        yn = tuple(y[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(3))
        f0, f1 = y[2] - math.sqrt(y[0]), yn[2] - math.sqrt(yn[0])
        if f0 < 0 <= f1:
            x = f0 / (f0 - f1)
            tdet = t + x * h
            rdet = math.sqrt(y[0] + x * (yn[0] - y[0]))
            ts.append(tdet)
            ds.append(2 * rdet)
            return ts, ds, tdet, 2 * rdet
        t, y = t + h, yn
        if len(ts) < 100000 and int(round(t / h)) % 50 == 0:
            ts.append(t)
            ds.append(2 * math.sqrt(y[0]))
    return ts, ds, float("nan"), float("nan")


def read_alpha(path, n):
    """internalField of an ascii OpenFOAM volScalarField with n cells (or uniform)."""
    text = open(path).read()
    i = text.index("internalField")
    head = text[i:i + 200]
    if "nonuniform" not in head:
        return [float(head.split("uniform")[1].split(";")[0])] * n
    j = text.index("(", i)
    k = text.index(")", j)
    vals = [float(x) for x in text[j + 1:k].split()]
    if len(vals) != n:
        raise ValueError(f"{path}: {len(vals)} values, expected {n}")
    return vals


def grid_from_blocks(vals):
    """blockMesh cell order of system/blockMeshDict: blocks of 7, 1 and 7 columns, 40 rows each, x fastest."""
    nx, ny = 15, 40
    g = [[0.0] * nx for _ in range(ny)]
    k = 0
    for x0, w in ((0, 7), (7, 1), (8, 7)):
        for j in range(ny):
            for i in range(w):
                g[j][x0 + i] = vals[k]
                k += 1
    return g


def main():
    out = sys.argv[1]
    velocities = [v for v in sys.argv[2].split(",") if v]
    rundir = sys.argv[3] if len(sys.argv) > 3 else None
    s = read_summary(os.path.join(out, "summary.csv"))
    umf = s.get("U_mf", 1.40)

    curves, checks = {}, []
    for v in velocities:
        uo = float(v)
        for case, uex in (("1", 0.0), ("2", umf)):
            ts, ds, tdet, ddet = model_curve(uo, uex)
            curves[(case, v)] = (ts, ds, tdet, ddet)
            ref = s.get(f"t_det_case{case}_{v}")
            if ref is not None and not math.isnan(ref):
                err = abs(tdet - ref) / ref
                checks.append(err)
                if err > 5e-3:
                    print(f"plot_bubbles.py: Case {case} at {v} m/s: t_det {tdet:.5f} s here, "
                          f"{ref:.5f} s from denseBed bubble-model", file=sys.stderr)
    with open(os.path.join(out, "model_curves.csv"), "w") as f:
        f.write("model,U_o[m/s],t[s],D[m]\n")
        for (case, v), (ts, ds, _, _) in sorted(curves.items()):
            step = max(1, len(ts) // 400)
            for t, d in list(zip(ts, ds))[::step] + [(ts[-1], ds[-1])]:
                f.write(f"case{case},{v},{t:.6g},{d:.6g}\n")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_bubbles.py: matplotlib not found for /usr/bin/python3: figures skipped (CSV written)")
        return 0

    colours = {"1": "tab:blue", "2": "tab:orange", "3": "tab:green"}
    fig, axes = plt.subplots(1, len(velocities), figsize=(4.2 * len(velocities), 4), sharey=True, squeeze=False)
    for ax, v in zip(axes[0], velocities):
        t, d = read_attached(os.path.join(out, f"attached_U{v}.csv"))
        ax.plot(t, d, "k.-", ms=3, lw=1, label="CFD-DEM (attached, $\\epsilon_g$ = 0.8)")
        td, dd = s.get(f"t_det_{v}", float("nan")), s.get(f"D_det_{v}", float("nan"))
        if not math.isnan(td):
            ax.plot([td], [dd], "k*", ms=12, label="CFD-DEM detachment")
        for case, name in (("1", "Case 1 (U$_{ex}$ = 0)"), ("2", "Case 2 (U$_{ex}$ = U$_{mf}$)")):
            ts, ds, tdet, ddet = curves[(case, v)]
            ax.plot(ts, ds, "-", color=colours[case], lw=1.2, label=name)
            ax.plot([tdet], [ddet], "o", color=colours[case], ms=6)
        t3, d3 = s.get(f"t_det_case3_{v}"), s.get(f"D_det_case3_{v}")
        if t3 is not None:
            ax.plot([t3], [d3], "s", color=colours["3"], ms=7, label="Case 3 detachment (models.md reading)")
        ax.set_title(f"U$_o$ = {v} m/s")
        ax.set_xlabel("time since injection start [s]")
        ax.set_xlim(0, max(0.3, s.get("t_branch", 0.3)))
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("bubble equivalent diameter D [m]")
    axes[0][0].legend(fontsize=7, loc="upper left")
    n = int(s.get("N_particles", 0))
    fig.suptitle(f"3 mm glass, 0.21 x {s.get('depth', 0.018):g} m bed, {n} particles, k$_n$ = {s.get('k_n', 0):g} N/m, "
                 f"14 mm orifice", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bubble_diameter.png"), dpi=120)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.8))
    uos = [float(v) for v in velocities]
    a1.plot(uos, [s.get(f"t_det_{v}", float("nan")) for v in velocities], "k*-", ms=10, label="CFD-DEM")
    a2.plot(uos, [s.get(f"D_det_{v}", float("nan")) for v in velocities], "k*-", ms=10, label="CFD-DEM")
    for case in ("1", "2", "3"):
        a1.plot(uos, [s.get(f"t_det_case{case}_{v}", float("nan")) for v in velocities], "o--",
                color=colours[case], label=f"Case {case}" + (" (models.md reading)" if case == "3" else ""))
        a2.plot(uos, [s.get(f"D_det_case{case}_{v}", float("nan")) for v in velocities], "o--",
                color=colours[case], label=f"Case {case}")
    a1.set_ylabel("detachment time t$_{det}$ [s]")
    a2.set_ylabel("detachment diameter D$_{det}$ [m]")
    for a in (a1, a2):
        a.set_xlabel("injection velocity U$_o$ [m/s]")
        a.grid(alpha=0.3)
        a.set_ylim(bottom=0)
    a1.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "detachment.png"), dpi=120)
    plt.close(fig)

    if rundir and os.path.isdir(rundir):
        tpre = s.get("t_prefluidization")
        frames = []
        for v in velocities:
            td = s.get(f"t_det_{v}", float("nan"))
            b = os.path.join(rundir, f"U{v}")
            if math.isnan(td) or not os.path.isdir(b):
                continue
            times = [d for d in os.listdir(b) if d.replace(".", "").replace("e-", "").isdigit()
                     and os.path.exists(os.path.join(b, d, "alpha"))]
            if not times:
                continue
            best = min(times, key=lambda d: abs(float(d) - tpre - td))
            frames.append((v, float(best) - tpre, grid_from_blocks(read_alpha(os.path.join(b, best, "alpha"), 600))))
        if frames:
            fig, axes = plt.subplots(1, len(frames), figsize=(2.6 * len(frames), 5.2), squeeze=False)
            xs = [0.007 + 0.014 * i for i in range(15)]
            ys = [0.0075 + 0.015 * j for j in range(40)]
            for ax, (v, t, g) in zip(axes[0], frames):
                im = ax.pcolormesh([0.014 * i for i in range(16)], [0.015 * j for j in range(41)], g,
                                   vmin=0.35, vmax=1.0, cmap="viridis")
                ax.contour(xs, ys, g, levels=[0.8], colors="w", linewidths=1.2)
                ax.set_aspect("equal")
                ax.set_ylim(0, 0.6)
                ax.set_title(f"U$_o$ = {v} m/s, t = {t:.4g} s", fontsize=9)
                ax.set_xlabel("x [m]")
            axes[0][0].set_ylabel("y [m]")
            fig.colorbar(im, ax=list(axes[0]), label="gas fraction $\\epsilon_g$", shrink=0.8)
            fig.savefig(os.path.join(out, "snapshots.png"), dpi=120)
            plt.close(fig)
    print(f"plot_bubbles.py: figures in {out} (model t_det checked against bubble-model: "
          f"max deviation {100 * max(checks or [0]):.3f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
