#!/usr/bin/python3
"""Plots of the ch6-umf tutorial: pressure drop against superficial velocity for each bed, with the
Ergun packed-bed line and the U_mf values (this run, the toolkit's Ergun/Cheung prediction, thesis
Table 6.2 measured), and one overview of all beds.

  /usr/bin/python3 tools/plot/plot_umf.py RESULTS_DIR

Reads RESULTS_DIR/<case>.json and dp_<case>.csv (written by tutorials/ch6-umf/umf.py analyse) and writes
RESULTS_DIR/dp_<case>.png, RESULTS_DIR/umf_overview.png and, for the mixtures with seg_<case>.csv, the
species' height index over the run, RESULTS_DIR/seg_<case>.png. Needs matplotlib (python3-matplotlib for
/usr/bin/python3); without it, prints one line and exits 0.
"""
import csv
import glob
import json
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("plot_umf.py: matplotlib is not installed for %s; no plots (the CSV results are complete)"
          % sys.executable)
    sys.exit(0)

GAS_DENSITY, GAS_VISCOSITY, EPS_MF = 1.2, 1.8e-5, 0.40
ORDER = ["1.5mm", "2.5mm", "3.5mm", "case1", "case2", "case3", "case4", "case5", "case6"]


def ergun_dp(u, d, height):
    """Ergun pressure drop [Pa] of a packed bed of Sauter diameter d at eps_mf over the bed height."""
    e = EPS_MF
    return height * (150 * GAS_VISCOSITY * (1 - e) ** 2 / (e ** 3 * d ** 2) * u
                     + 1.75 * GAS_DENSITY * (1 - e) / (e ** 3 * d) * u * u)


def read_series(path):
    t, u, dp, face = [], [], [], []
    with open(path) as fh:
        for row in csv.DictReader(fh):
            t.append(float(row["t_s"]))
            u.append(float(row["U_m_per_s"]))
            dp.append(float(row["dp_distributor_Pa"]))
            face.append(float(row["dp_inlet_face_Pa"]))
    return t, u, dp, face


def plot_case(outdir, r):
    t, u, dp, face = read_series(os.path.join(outdir, "dp_%s.csv" % r["case"]))
    W = r["weight"]
    ramp = [i for i, ti in enumerate(t) if ti <= r["tRamp"]]
    hold = [i for i, ti in enumerate(t) if ti > r["tRamp"]]
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    ax.plot([u[i] for i in ramp], [dp[i] / W for i in ramp], ".", ms=2.5, color="tab:blue",
            label="CFD-DEM, ramp (extrapolated to the distributor)")
    if hold:
        ax.plot([u[i] for i in hold], [dp[i] / W for i in hold], ".", ms=2.5, color="tab:cyan", alpha=0.5,
                label="CFD-DEM, hold at %.2f m/s" % r["uEnd"])
    umax = 1.05 * max(u)
    grid = [umax * k / 200 for k in range(201)]
    # the bed height of the Ergun line: the settled height from the run (the weight fixes eps)
    H = r["bedHeight"] if r["bedHeight"] == r["bedHeight"] else r["height"]
    ax.plot(grid, [min(ergun_dp(g, r["sauterDiameter"], H), W) / W for g in grid], "k--", lw=1,
            label="Ergun, eps_mf = 0.40, d_32 = %.2f mm, H = %.1f cm" % (1e3 * r["sauterDiameter"], 100 * H))
    fit = [g for g in grid if g <= r["umf"] * 1.15]
    ax.plot(fit, [(r["a"] * g + r["b"] * g * g) / W for g in fit], "-", color="tab:orange", lw=1,
            label="fit aU + bU^2 to the packed branch")
    ax.axhline(r["plateau"] / W, color="tab:orange", lw=0.8, ls=":")
    ax.axvline(r["umf"], color="tab:orange", lw=1.2, label="U_mf this run %.3f m/s" % r["umf"])
    if r["umfPredicted"] == r["umfPredicted"]:
        ax.axvline(r["umfPredicted"], color="k", lw=0.8, ls="--",
                   label="U_mf predicted (denseBed umf) %.3f m/s" % r["umfPredicted"])
    ax.axvline(r["thesisMeasured"], color="tab:red", lw=1.2, ls="-.",
               label="U_mf measured (thesis Table 6.2) %.2f m/s" % r["thesisMeasured"])
    ax.set_xlim(0, umax)
    ax.set_ylim(0, 1.3)
    ax.set_xlabel("superficial gas velocity U [m/s]")
    ax.set_ylabel("pressure drop / bed weight per area [-]")
    ax.set_title("%s (%s variant, %d particles)" % (r["title"], r["variant"], r["particles"]), fontsize=10)
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "dp_%s.png" % r["case"]), dpi=110)
    plt.close(fig)


def plot_segregation(outdir, r):
    """Height index of each species (thesis Eq. 6.15) over the run, from seg_<case>.csv, if present."""
    path = os.path.join(outdir, "seg_%s.csv" % r["case"])
    if not os.path.exists(path):
        return False
    with open(path) as fh:
        rows = list(csv.reader(fh))
    head, data = rows[0], [[float(v) for v in row] for row in rows[1:]]
    if len(data) < 2:
        return False
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    t = [d[0] for d in data]
    for k, name in enumerate(head[1:], start=1):
        ax.plot(t, [d[k] for d in data], "o-", ms=3, label=name.replace("eta_", "") + " particles")
    ax.axvline(r["tRamp"], color="k", lw=0.8, ls=":", label="end of the ramp (U = %.2f m/s)" % r["uEnd"])
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("gas time t [s]")
    ax.set_ylabel("height index eta (Eq. 6.15) [-]")
    ax.set_title("%s: species mean heights, ramp and hold (%s)" % (r["title"], r["variant"]), fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "seg_%s.png" % r["case"]), dpi=110)
    plt.close(fig)
    return True


def plot_overview(outdir, results):
    names = [n for n in ORDER if n in results]
    x = range(len(names))
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    ax.plot(x, [results[n]["umf"] for n in names], "o", color="tab:orange", label="this toolkit (CFD-DEM ramp)")
    ax.plot(x, [results[n]["thesisMeasured"] for n in names], "s", mfc="none", color="tab:red",
            label="thesis, measured (Table 6.2, L10427)")
    ax.plot(x, [results[n]["umfPredicted"] for n in names], "_", ms=14, color="k",
            label="Ergun + Cheung / geometric mean (denseBed umf)")
    ax.set_xticks(list(x))
    ax.set_xticklabels(names)
    ax.set_ylabel("U_mf [m/s]")
    variant = results[names[0]]["variant"]
    ax.set_title("Minimum fluidization velocity, %s variant" % variant, fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "umf_overview.png"), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_umf.py RESULTS_DIR")
    outdir = sys.argv[1]
    results = {}
    extra = 0
    for path in sorted(glob.glob(os.path.join(outdir, "*.json"))):
        with open(path) as fh:
            r = json.load(fh)
        if "umf" not in r:
            continue
        results[r["case"]] = r
        plot_case(outdir, r)
        extra += plot_segregation(outdir, r)
    if not results:
        sys.exit("plot_umf.py: no per-case results (*.json) in %s" % outdir)
    plot_overview(outdir, results)
    print("plot_umf.py: %d plots in %s" % (len(results) + 1 + extra, outdir))


if __name__ == "__main__":
    main()
