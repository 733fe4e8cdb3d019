#!/usr/bin/env python3
"""The pseudo-bidisperse comparison of thesis §2.5 (C2.1): a 1.5 mm glass bed computed three ways,
  mfm2  denseMfmFoam with two identical 1.5 mm species at 25/75 ("a", "b"),
  mfm1  denseMfmFoam with one species,
  tfm   denseTfmFoam (one solids phase, transported theta),
all from the same makeCase.py set-up.  For every written time of each run it reads the fields and computes
  <h>    the solids-volume-weighted average height, sum(alpha_s y V) / sum(alpha_s V) (Eq. 2.39 for all solids),
  dp     the pressure drop between the bottom and the top cell rows (row means),
and for mfm2 the average height of each species (from alpha.a and alpha.b).  Time averages are taken from
t_min (1 s, or 3 s for runs longer than 4 s, as Eq. 2.46), with a standard error from 4 block means.
Writes <results>/series_pseudoBidisperse.csv, summary.csv (rows *_pb_*) and pseudoBidisperse.png.
--check TOL prints PASS when |<h>| of a vs b, MFM(N=2) vs TFM and MFM(N=1) vs TFM, and dp MFM(N=2) vs TFM all
differ by less than TOL (relative), FAIL otherwise (the smoke test: the three agree closely at start-up).
Usage: pseudoBidisperse.py <results dir> mfm2=<case> mfm1=<case> tfm=<case> --nx N --ny M [--check TOL]"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bedState import HEIGHT, internal_field, times  # noqa: E402  (the field reader of this tutorial)


def series(case, nx, ny, species=()):
    """Rows (t, <h>, dp, <h>_species...) for every written time of a case."""
    dy = HEIGHT / ny
    y = (np.arange(ny) + 0.5) * dy
    out = []
    for t, d in times(case):
        alpha = internal_field(os.path.join(case, d, "alpha.solids")).reshape(ny, nx)
        p = internal_field(os.path.join(case, d, "p")).reshape(ny, nx)
        row = [t, float((alpha.sum(axis=1) * y).sum() / alpha.sum()), float(p[0].mean() - p[-1].mean())]
        for s in species:
            a_s = internal_field(os.path.join(case, d, "alpha." + s)).reshape(ny, nx)
            row.append(float((a_s.sum(axis=1) * y).sum() / a_s.sum()))
        out.append(row)
    if not out:
        sys.exit("pseudoBidisperse.py: no written time with alpha.solids and p in %s" % case)
    return np.array(out)


def mean_and_error(t, v, t_min, blocks=4):
    """Time mean of v over t >= t_min and the standard error of the mean from `blocks` block means."""
    sel = v[t >= t_min]
    parts = np.array_split(sel, blocks)
    means = np.array([q.mean() for q in parts if len(q)])
    return float(sel.mean()), float(means.std(ddof=1) / np.sqrt(len(means))) if len(means) > 1 else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("runs", nargs=3, help="mfm2=<case> mfm1=<case> tfm=<case>")
    ap.add_argument("--nx", type=int, required=True)
    ap.add_argument("--ny", type=int, required=True)
    ap.add_argument("--check", type=float, help="relative tolerance of the PASS/FAIL check")
    a = ap.parse_args()
    cases = dict(r.split("=", 1) for r in a.runs)
    missing = {"mfm2", "mfm1", "tfm"} - set(cases)
    if missing:
        sys.exit("pseudoBidisperse.py: runs %s not given (expected mfm2=, mfm1=, tfm=)" % ", ".join(sorted(missing)))
    data = {"mfm2": series(cases["mfm2"], a.nx, a.ny, ("a", "b")),
            "mfm1": series(cases["mfm1"], a.nx, a.ny), "tfm": series(cases["tfm"], a.nx, a.ny)}
    t_end = min(d[-1, 0] for d in data.values())
    t_min = 3.0 if t_end > 4.0 else 1.0
    if t_end <= t_min:
        t_min = 0.5 * t_end
    stats = {}
    for k, d in data.items():
        d = d[d[:, 0] <= t_end + 1e-9]
        data[k] = d
        stats[k] = {"h": mean_and_error(d[:, 0], d[:, 1], t_min), "dp": mean_and_error(d[:, 0], d[:, 2], t_min)}
    m2 = data["mfm2"]
    stats["a"] = {"h": mean_and_error(m2[:, 0], m2[:, 3], t_min)}
    stats["b"] = {"h": mean_and_error(m2[:, 0], m2[:, 4], t_min)}
    # the species are identical: a and b should coincide to round-off at every time, not only on average
    species_gap = float(np.max(np.abs(m2[:, 3] - m2[:, 4]) / m2[:, 1]))

    def rel(x, y):
        return (x - y) / y

    rows = [("h_avg_pb_a", stats["a"]["h"][0], "m"), ("h_avg_pb_b", stats["b"]["h"][0], "m"),
            ("h_avg_pb_mfm2", stats["mfm2"]["h"][0], "m"), ("h_avg_pb_mfm1", stats["mfm1"]["h"][0], "m"),
            ("h_avg_pb_tfm", stats["tfm"]["h"][0], "m"),
            ("h_pb_species_rel_diff", rel(stats["a"]["h"][0], stats["b"]["h"][0]), "-"),
            ("h_pb_species_max_gap", species_gap, "-"),
            ("h_pb_mfm2_vs_tfm", rel(stats["mfm2"]["h"][0], stats["tfm"]["h"][0]), "-"),
            ("h_pb_mfm1_vs_tfm", rel(stats["mfm1"]["h"][0], stats["tfm"]["h"][0]), "-"),
            ("dp_pb_mfm2", stats["mfm2"]["dp"][0], "Pa"), ("dp_pb_mfm1", stats["mfm1"]["dp"][0], "Pa"),
            ("dp_pb_tfm", stats["tfm"]["dp"][0], "Pa"),
            ("dp_pb_mfm2_vs_tfm", rel(stats["mfm2"]["dp"][0], stats["tfm"]["dp"][0]), "-"),
            ("pb_t_min", t_min, "s"), ("pb_bed_time", t_end, "s")]
    os.makedirs(a.results, exist_ok=True)
    with open(os.path.join(a.results, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "value", "unit"])
        for q, v, u in rows:
            w.writerow([q, "%.6g" % v, u])
    with open(os.path.join(a.results, "series_pseudoBidisperse.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t[s]", "h_mfm2[m]", "h_a[m]", "h_b[m]", "dp_mfm2[Pa]", "h_mfm1[m]", "dp_mfm1[Pa]", "h_tfm[m]",
                    "dp_tfm[Pa]"])
        n = min(len(d) for d in data.values())
        for i in range(n):
            w.writerow(["%.6g" % m2[i, 0]] + ["%.8g" % v for v in (m2[i, 1], m2[i, 3], m2[i, 4], m2[i, 2],
                                                                     data["mfm1"][i, 1], data["mfm1"][i, 2],
                                                                     data["tfm"][i, 1], data["tfm"][i, 2])])
    print("pseudo-bidisperse, %.3g s of bed time, means from %.3g s (+- standard error of 4 block means):" % (t_end, t_min))
    for k, label in (("a", "MFM species a (25%)"), ("b", "MFM species b (75%)"), ("mfm2", "MFM, N = 2 identical"),
                     ("mfm1", "MFM, N = 1"), ("tfm", "denseTfmFoam")):
        s = stats[k]
        line = "  %-22s <h> %.5f +- %.5f m" % (label, s["h"][0], s["h"][1])
        if "dp" in s:
            line += "   dp %.1f +- %.1f Pa" % s["dp"]
        print(line)
    print("  species a vs b: %+.2e (largest gap at one time, relative to <h>: %.2e)" % (rows[5][1], species_gap))
    print("  <h> MFM(N=2) vs TFM %+.4f, MFM(N=1) vs TFM %+.4f; dp MFM(N=2) vs TFM %+.4f"
          % (rows[7][1], rows[8][1], rows[12][1]))
    if a.check is not None:
        worst = max(abs(rows[i][1]) for i in (5, 6, 7, 8, 12))
        print("pseudo-bidisperse check: largest relative difference %.3e, tolerance %.3g: %s"
              % (worst, a.check, "PASS" if worst < a.check else "FAIL"))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("pseudoBidisperse.py: matplotlib not found (apt-get install python3-matplotlib): no PNG written")
        return
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for k, label, style in (("mfm2", "MFM, 2 identical species", "-"), ("mfm1", "MFM, 1 species", "--"),
                            ("tfm", "denseTfmFoam", ":")):
        a1.plot(data[k][:, 0], data[k][:, 1], style, label=label)
        a2.plot(data[k][:, 0], data[k][:, 2], style, label=label)
    a1.plot(m2[:, 0], m2[:, 3], ".", ms=2, label="MFM species a (25%)")
    for ax in (a1, a2):
        ax.axvline(t_min, color="grey", lw=0.5)
        ax.set_xlabel("t [s]"); ax.grid(alpha=0.3); ax.legend(fontsize=7)
    a1.set_ylabel("average height of the solids [m]"); a2.set_ylabel("pressure drop [Pa]")
    fig.suptitle("ch2-mfm-binary, pseudo-bidisperse 1.5 mm bed (thesis C2.1)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.results, "pseudoBidisperse.png"), dpi=120)
    print("wrote %s" % os.path.join(a.results, "pseudoBidisperse.png"))


if __name__ == "__main__":
    main()
