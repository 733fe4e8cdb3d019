#!/usr/bin/env python3
"""Read postProcessing/denseMfmFoam/0/bedSeries.dat of one or more ch2-mfm-binary runs and write the
results: series CSV (t, <h> per species, s), summary rows and a PNG of s(t) and the average heights.
Time averages from t_min = 3 s (thesis Eq. 2.46, L3881), or over the second half when a run is shorter.
Usage: analyse.py <results dir> <label>=<case dir> [...] [--summary]"""
import csv
import os
import sys


def read_series(case):
    path = os.path.join(case, "postProcessing", "denseMfmFoam", "0", "bedSeries.dat")
    rows, head = [], None
    for line in open(path):
        if line.startswith("#"):
            head = line[1:].split()
            continue
        rows.append([float(v) for v in line.split()])
    # restarted runs append to a new start-time folder: read those too
    base = os.path.join(case, "postProcessing", "denseMfmFoam")
    for d in sorted((x for x in os.listdir(base) if x != "0"), key=float):
        for line in open(os.path.join(base, d, "bedSeries.dat")):
            if not line.startswith("#"):
                r = [float(v) for v in line.split()]
                if not rows or r[0] > rows[-1][0]:
                    rows.append(r)
    if not rows:
        raise SystemExit("analyse.py: %s has no rows" % path)
    return head, rows


def mean_from(rows, col, t_min):
    sel = [r[col] for r in rows if r[0] >= t_min]
    return sum(sel) / len(sel)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    out, runs = args[0], [a.split("=", 1) for a in args[1:]]
    os.makedirs(out, exist_ok=True)
    summary = []
    curves = []
    for label, case in runs:
        head, rows = read_series(case)
        t_end = rows[-1][0]
        t_min = 3.0 if t_end > 4.0 else 0.5 * t_end
        with open(os.path.join(out, "series_%s.csv" % label), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t[s]", "h_avg_1.5mm[m]", "h_avg_2.5mm[m]", "h_avg_all[m]", "s[-]"])
            for r in rows:
                w.writerow(["%.6g" % r[0]] + ["%.8g" % v for v in r[1:5]])
        suffix = "" if label == "base" else "_" + label
        summary += [("h_avg_1.5mm" + suffix, mean_from(rows, 1, t_min), "m"),
                    ("h_avg_2.5mm" + suffix, mean_from(rows, 2, t_min), "m"),
                    ("s_final" + suffix, rows[-1][4], "-"),
                    ("s_mean" + suffix, mean_from(rows, 4, t_min), "-"),
                    ("bed_time" + suffix, t_end, "s")]
        curves.append((label, rows))
        print("%-10s %6.2f s of bed time; <h> 1.5 mm %.4f m, 2.5 mm %.4f m (mean from %.2f s); s(end) %.4f"
              % (label, t_end, summary[-5][1], summary[-4][1], t_min, rows[-1][4]))
    if "--summary" in sys.argv:
        with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["quantity", "value", "unit"])
            for q, v, u in summary:
                w.writerow([q, "%.6g" % v, u])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("analyse.py: matplotlib not found (apt-get install python3-matplotlib): no PNG written")
        return
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for label, rows in curves:
        t = [r[0] for r in rows]
        a1.plot(t, [r[4] for r in rows], label=label)
        l1, = a2.plot(t, [r[1] for r in rows], label="1.5 mm " + label)
        a2.plot(t, [r[2] for r in rows], "--", color=l1.get_color(), label="2.5 mm " + label)
    a1.set_xlabel("t [s]"); a1.set_ylabel("segregation index s [-]"); a1.legend(); a1.grid(alpha=0.3)
    a2.set_xlabel("t [s]"); a2.set_ylabel("average height [m]"); a2.legend(fontsize=7); a2.grid(alpha=0.3)
    fig.suptitle("ch2-mfm-binary: 25/75 1.5/2.5 mm glass, denseMfmFoam")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "segregation.png"), dpi=120)
    print("wrote %s" % os.path.join(out, "segregation.png"))


if __name__ == "__main__":
    main()
