#!/usr/bin/env bash
# Coupling overhead of denseDemFoam: the 20,000-particle pseudo-2D bed of the thesis Ch2 (0.15 x 0.40 x
# 0.01 m, 45 x 120 x 1 cells, U = 1.2 m/s), 0.05 s coupled (500 flow steps of 1e-4 s, 40 DEM steps of
# 2.5e-6 s each), against the same particles and 20,000 DEM steps in pure DEM with a frozen uniform gas
# (denseLiggghts + fix drag/dense). Both serial, in one script. Target: coupled <= 1.3x pure DEM.
# Usage: bench/cfdDem/run_coupling_overhead.sh   (after ./Allwmake; results in docs/benchmarks.md)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/setup/environment.sh"
work="$root/build/bench-coupling"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp -r "$here/bubblingBed" . && cp "$here/in.frozenGas" .
packing="$root/build/bench-contact/packing.data"
if [ ! -f "$packing" ]; then
  mkdir -p "$root/build/bench-contact" && (cd "$root/build/bench-contact" && cp "$root/bench/liggghts/in.packing" . &&
    echo "settling the packing (60,000 steps, about 1.5 min) ..." && denseLiggghts -in in.packing -log none -screen none)
fi
cp "$packing" bubblingBed/packing.data && cp "$packing" packing.data
(cd bubblingBed && blockMesh > log.blockMesh 2>&1)
# Wall and CPU (user + system) seconds of each run: on a shared machine the CPU ratio is the steadier one.
/usr/bin/time -f "%e %U %S" -o time.coupled bash -c 'cd bubblingBed && denseDemFoam > log.denseDemFoam 2>&1'
/usr/bin/time -f "%e %U %S" -o time.frozen denseLiggghts -in in.frozenGas -log none -screen none  # read_data packing.data here
split=$(grep '^DEM:' bubblingBed/log.denseDemFoam | tail -1 | sed 's/.*time //')
read -r wc uc sc < time.coupled
read -r wf uf sf < time.frozen
awk -v wc="$wc" -v uc="$uc" -v sc="$sc" -v wf="$wf" -v uf="$uf" -v sf="$sf" 'BEGIN{ cc = uc + sc; cf = uf + sf
  printf "coupled (denseDemFoam) %.1f s wall, %.1f s CPU; pure DEM with frozen gas %.1f s wall, %.1f s CPU\n", wc, cc, wf, cf
  printf "ratio coupled / pure DEM: wall %.3f, CPU %.3f\n", wc / wf, cc / cf }'
echo "coupled run split: $split"
