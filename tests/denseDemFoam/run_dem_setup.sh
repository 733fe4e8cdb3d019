#!/usr/bin/env bash
# demSetup minimal (the default) against demSetup full (docs/cfd-dem.md, "One flow step"): the restart case
# (2185 spheres of 2.5 mm in a 1.4 m/s upflow) to 0.02 s (200 flow steps) both ways. minimal evaluates only
# the forces before each sub-cycle; full sets LIGGGHTS up again (init, box, sort, neighbour lists). The
# physics is the same, so the particles must agree to the round-off that the chaotic DEM amplifies (the
# atom order and the neighbour-list age differ): max |dx| <= 1e-8 m, the tolerance of np = 1 against np = 2
# (tests/mpi/run_mpi_dem.py). A set-up that skipped the forces ("run N pre no" alone) is 4.6e-4 m off after
# 0.02 s (docs/benchmarks.md). Also: particle count and sum d^3 equal, and the solver's CPU time of both.
# Usage: run_dem_setup.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_dem_setup.sh <bin dir>}
. "$(dirname "$0")/caseEnvironment.sh"
for mode in full minimal; do
  cp -r "$here/restartBubbling" "$work/$mode"
  echo "demSetup            $mode;" >> "$work/$mode/constant/couplingProperties"
  (cd "$work/$mode" && blockMesh > log.blockMesh 2>&1 && "$bin/denseDemFoam" > log.denseDemFoam 2>&1) ||
    { tail -20 "$work/$mode/log.denseDemFoam"; echo FAIL; exit 1; }
  grep -q "DEM set-up $mode" "$work/$mode/log.denseDemFoam" || { echo "FAIL: the log does not name demSetup $mode"; exit 1; }
  echo "demSetup $mode: $(grep '^ExecutionTime' "$work/$mode/log.denseDemFoam" | tail -1)"
done
awk 'FNR == 1 { file++ }
     NF == 9 && $1 ~ /^[0-9]+$/ {
       if (file == 1) { x[$1] = $3; y[$1] = $4; z[$1] = $5; n1++; m1 += $9^3 }
       else { n2++; m2 += $9^3
              if (!($1 in x)) { print "FAIL: particle " $1 " only in the minimal run"; bad = 1; exit }
              d = sqrt(($3 - x[$1])^2 + ($4 - y[$1])^2 + ($5 - z[$1])^2)
              if (d > dmax) dmax = d } }
     END { if (bad) exit 1
           printf "particles %d / %d, sum d^3 equal: %s, max |dx| minimal - full %.3e m (limit 1e-8)\n", n1, n2, (m1 == m2 ? "yes" : "no"), dmax
           if (n1 != n2 || m1 != m2 || dmax > 1e-8) { print "FAIL"; exit 1 }
           print "PASS" }' "$work/full/0.02/particles.dump" "$work/minimal/0.02/particles.dump"
