#!/usr/bin/python3
"""PNG plot of columns of a CSV table, as `denseBed analyse <what> --plot f.png` asks for it.

  /usr/bin/python3 tools/plot/plot_series.py --csv table.csv --x COLUMN --y COL[,COL...] --out f.png
        [--group COLUMN] [--style line|points] [--xlabel T] [--ylabel T] [--title T] [--logy]

--group draws one curve per distinct value of that column (e.g. one per particle type). Cells that are
not numbers (nan, text) are left out of the curves. Exit 3 when matplotlib is missing (python3-matplotlib
is installed by tools/setup/setup-debian.sh for /usr/bin/python3), 2 for a bad column name.
"""
import argparse
import csv
import math
import sys


def number(text):
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csv", required=True)
    ap.add_argument("--x", required=True)
    ap.add_argument("--y", required=True, help="comma-separated column names")
    ap.add_argument("--out", required=True)
    ap.add_argument("--group")
    ap.add_argument("--style", choices=["line", "points"], default="line")
    ap.add_argument("--xlabel")
    ap.add_argument("--ylabel")
    ap.add_argument("--title", default="")
    ap.add_argument("--logy", action="store_true")
    a = ap.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_series.py: matplotlib is not installed for %s (install python3-matplotlib)" % sys.executable,
              file=sys.stderr)
        return 3
    with open(a.csv, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        print("plot_series.py: %s is empty" % a.csv, file=sys.stderr)
        return 2
    header, body = rows[0], rows[1:]
    ys = a.y.split(",")
    for name in [a.x] + ys + ([a.group] if a.group else []):
        if name not in header:
            print("plot_series.py: %s has no column '%s' (columns: %s)" % (a.csv, name, ", ".join(header)),
                  file=sys.stderr)
            return 2
    ix = header.index(a.x)
    groups = {}
    for r in body:
        key = r[header.index(a.group)] if a.group else ""
        groups.setdefault(key, []).append(r)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    drawn = 0
    for key, rs in groups.items():
        for y in ys:
            iy = header.index(y)
            pts = [(number(r[ix]), number(r[iy])) for r in rs]
            pts = [(u, v) for u, v in pts if u is not None and v is not None and (v > 0 or not a.logy)]
            if not pts:
                continue
            label = y if not a.group else ("%s = %s" % (a.group, key) + ("" if len(ys) == 1 else ", " + y))
            u, v = zip(*pts)
            if a.style == "points":
                ax.plot(u, v, "o", ms=3, label=label)
            else:
                ax.plot(u, v, "-", lw=1.2, label=label)
            drawn += 1
    if drawn == 0:
        print("plot_series.py: no finite values to plot in %s" % a.csv, file=sys.stderr)
        return 2
    if a.logy:
        ax.set_yscale("log")
    ax.set_xlabel(a.xlabel or a.x)
    ax.set_ylabel(a.ylabel or (ys[0] if len(ys) == 1 else ""))
    ax.set_title(a.title)
    ax.grid(True, alpha=0.3)
    if drawn > 1:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
