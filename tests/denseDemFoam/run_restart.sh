#!/usr/bin/env bash
# Restart of denseDemFoam: a run to 0.02 s, and a run to 0.01 s restarted from its 0.01 time directory
# (gas fields in binary + liggghts.restart) to 0.02 s, must give the same particles: same count and
# total mass, positions within 1e-10 relative (issue "Reliability" item 1), velocities reported.
# With a momentumExchange mode (docs/cfd-dem.md) the case runs in it; conservative: the resumed run must
# also freeze the drag from the restored K at once (no semi-implicit first flow step). idealGas: the case
# runs with equationOfState idealGas at 101325 Pa (the density is rebuilt from the written p).
# Usage: run_restart.sh <build/bin> [conservative|semiImplicit|idealGas]
set -euo pipefail
bin=${1:?usage: run_restart.sh <bin dir> [momentumExchange]}
mode=${2:-}
. "$(dirname "$0")/caseEnvironment.sh"
run() { (cd "$1" && "$bin/denseDemFoam" > "log.denseDemFoam.$2" 2>&1) || { tail -20 "$1/log.denseDemFoam.$2"; echo FAIL; exit 1; }; }
cp -r "$here/restartBubbling" "$work/straight"
if [ "$mode" = idealGas ]; then  # equationOfState idealGas (rho from the restart's p) at 1 atm
  sed -i "s/^gasDensity .*/equationOfState     idealGas;/" "$work/straight/constant/couplingProperties"
  sed -i "s/uniform 0;/uniform 101325;/g" "$work/straight/0/p"
elif [ -n "$mode" ]; then
  echo "momentumExchange    $mode;" >> "$work/straight/constant/couplingProperties"
fi
(cd "$work/straight" && blockMesh > log.blockMesh 2>&1)
cp -r "$work/straight" "$work/restarted"
run "$work/straight" all
sed -i 's/^endTime         0.02;/endTime         0.01;/' "$work/restarted/system/controlDict"
run "$work/restarted" first
sed -i 's/^endTime         0.01;/endTime         0.02;/; s/^startFrom       startTime;/startFrom       latestTime;/' "$work/restarted/system/controlDict"
run "$work/restarted" second
grep -q "DEM resumed from" "$work/restarted/log.denseDemFoam.second" || { echo "FAIL: the second run did not resume the DEM"; exit 1; }
if [ "$mode" = conservative ]; then
  grep -q "momentum exchange conservative," "$work/restarted/log.denseDemFoam.second" || { echo "FAIL: not conservative"; exit 1; }
  if grep -q "semi-implicit in this flow step" "$work/restarted/log.denseDemFoam.second"; then
    echo "FAIL: the resumed conservative run did not freeze the drag from the restored K"; exit 1
  fi
  echo "conservative: the resumed run froze the drag from the restored K in all its flow steps"
fi
awk 'FNR == 1 { file++ }
     NF == 9 && $1 ~ /^[0-9]+$/ {
       if (file == 1) { x[$1] = $3; y[$1] = $4; z[$1] = $5; r[$1] = $9; n1++; m1 += $9^3 }
       else { n2++; m2 += $9^3
              if (!($1 in x)) { print "FAIL: particle " $1 " only in the restarted run"; bad = 1; exit }
              d = sqrt(($3 - x[$1])^2 + ($4 - y[$1])^2 + ($5 - z[$1])^2) / sqrt(x[$1]^2 + y[$1]^2 + z[$1]^2)
              if (d > dmax) dmax = d } }
     END { if (bad) exit 1
           printf "particles %d / %d, sum d^3 equal: %s, max relative position difference %.3e\n", n1, n2, (m1 == m2 ? "yes" : "no"), dmax
           if (n1 != n2 || m1 != m2 || dmax > 1e-10) { print "FAIL"; exit 1 }
           print "PASS" }' "$work/straight/0.02/particles.dump" "$work/restarted/0.02/particles.dump"
