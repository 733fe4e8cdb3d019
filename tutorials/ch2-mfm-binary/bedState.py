#!/usr/bin/env python3
"""Is the ch2 bed fluidized?  For every time directory of a denseMfmFoam run of this tutorial, the share of
the bed weight that the gas carries, Delta p / W, and the state of the bed: its mean solids fraction, its
height and the median granular temperature in it.

  Delta p = p of the bottom cell row - p of the top row (row means), W = sum over cells of
  (alpha_s rho_s + (1 - alpha_s) rho_g) g V / A between the same row centres (the gas column cancels).
  A fluidized bed has Delta p / W = 1; below 1 the rest of the weight rests on the distributor through the
  solids stress (a packed bed, README "Why the bed segregates within seconds").

Usage: bedState.py <case> [--nx 45 --ny 120] [--csv out.csv]   (reads ascii or binary fields; numpy)"""
import argparse
import os
import re
import sys

import numpy as np

RHO_S, RHO_G, G = 2526.0, 1.2, 9.81
HEIGHT = 0.40


def internal_field(path):
    """internalField of an OpenFOAM volScalarField, ascii or binary, as an array (uniform: one value)."""
    raw = open(path, "rb").read()
    start = raw.index(b"internalField")
    m = re.compile(rb"nonuniform\s+List<scalar>\s*(\d+)\s*\(").search(raw, start)
    if m is None:
        return np.array([float(re.compile(rb"uniform\s+([-+\deE.]+)").search(raw, start).group(1))])
    n = int(m.group(1))
    if re.search(rb"format\s+binary", raw[:start]):
        return np.frombuffer(raw[m.end():m.end() + 8 * n], dtype="<f8").copy()
    return np.array(raw[m.end():].split(b")", 1)[0].split(), float)


def times(case):
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if t > 0 and os.path.exists(os.path.join(case, d, "p")):
            out.append((t, d))
    return sorted(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--nx", type=int, default=45)
    ap.add_argument("--ny", type=int, default=120)
    ap.add_argument("--csv")
    a = ap.parse_args()
    dy = HEIGHT / a.ny
    rows = []
    for t, d in times(a.case):
        shape = (a.ny, a.nx)
        p = internal_field(os.path.join(a.case, d, "p")).reshape(shape)
        alpha = internal_field(os.path.join(a.case, d, "alpha.solids")).reshape(shape)
        theta = internal_field(os.path.join(a.case, d, "Theta"))
        theta = np.broadcast_to(theta, (a.ny * a.nx,)).reshape(shape)
        dp = p[0].mean() - p[-1].mean()
        dens = (alpha * RHO_S + (1 - alpha) * RHO_G).mean(axis=1)
        weight = G * dy * (dens[1:-1].sum() + 0.5 * (dens[0] + dens[-1]))
        bed = np.where(alpha.mean(axis=1) > 0.3)[0]
        top = bed.max() + 1 if len(bed) else 0
        rows.append((t, dp, weight, dp / weight, alpha[:top].mean() if top else 0.0, top * dy,
                     float(np.median(theta[:top])) if top else 0.0))
    if not rows:
        sys.exit("bedState.py: no time directory with p in %s" % a.case)
    header = "time,dp_over_weight,dp,weight,alpha_bed_mean,bed_height,theta_median_bed"
    lines = ["%.6g,%.5f,%.2f,%.2f,%.5f,%.5f,%.4e" % (t, r, dp, w, ab, h, th) for t, dp, w, r, ab, h, th in rows]
    print("%8s %9s %10s %10s %8s %8s %12s" % ("time[s]", "dp/W", "dp[Pa]", "W[Pa]", "alpha", "h[m]", "theta[J]"))
    for t, dp, w, r, ab, h, th in rows:
        print("%8.3f %9.4f %10.1f %10.1f %8.4f %8.4f %12.3e" % (t, r, dp, w, ab, h, th))
    late = [r[3] for r in rows if r[0] >= min(1.0, rows[-1][0])]
    print("mean dp/W from %.3g s: %.4f" % (min(1.0, rows[-1][0]), sum(late) / len(late)))
    if a.csv:
        with open(a.csv, "w") as f:
            f.write(header + "\n" + "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
