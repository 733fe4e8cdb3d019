#!/usr/bin/env bash
# One 100 um glass sphere settling in still air (denseDemFoam, two-way coupled): after 0.5 s (8 relaxation
# times) its velocity must equal the terminal velocity of the drag law's force balance within 1%:
#   3 pi mu d F(Re) v = (m - rho_g V) g,  F = 1 + 0.15 Re^0.687 (Wen & Yu at eps -> 1, Schiller-Naumann),
# solved here by bisection, independently of the closures library.
# Usage: run_settling.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_settling.sh <bin dir>}
. "$(dirname "$0")/caseEnvironment.sh"
cp -r "$here/singleParticleSettling" "$work/case"
cd "$work/case"
blockMesh > log.blockMesh 2>&1
"$bin/denseDemFoam" > log.denseDemFoam 2>&1 || { tail -20 log.denseDemFoam; echo FAIL; exit 1; }
grep -q "^End" log.denseDemFoam || { echo "FAIL: no End"; exit 1; }
tail -2 particle.dat | awk '
  NR == 1 { previous = $2 }
  NR == 2 {
    pi = atan2(0, -1); d = 1e-4; rp = 2526; rg = 1.2; mu = 1.8e-5; g = 9.81
    V = pi * d^3 / 6; W = (rp - rg) * V * g
    lo = 0; hi = 5
    for (i = 0; i < 200; i++) { v = (lo + hi) / 2; Re = rg * v * d / mu
      if (3 * pi * mu * d * (1 + 0.15 * Re^0.687) * v > W) hi = v; else lo = v }
    measured = -$2; err = (measured - v) / v
    printf "settling velocity %.6f m/s, force balance %.6f m/s, error %+.4f%%; change over the last 0.01 s %.2e m/s\n", measured, v, 100 * err, $2 - previous
    if (err > 0.01 || err < -0.01) { print "FAIL"; exit 1 }
    if ($2 - previous > 1e-4 || previous - $2 > 1e-4) { print "FAIL: not terminal yet"; exit 1 }
    print "PASS" }'
