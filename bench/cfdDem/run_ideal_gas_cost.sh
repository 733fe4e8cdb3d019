#!/usr/bin/env bash
# Cost of equationOfState idealGas against constant in denseDemFoam (docs/benchmarks.md "Gas density"):
# the restartBubbling test bed (2185 particles, 10 x 20 cells, 1.4 m/s) for 100 flow steps (2000 DEM steps)
# with each equation of state, counted in instructions (valgrind --tool=callgrind: exact and independent of
# the machine's load; perf's counter is not available on this virtual machine), whole run and the gas
# solve (UEqn + pEqn, the solver's main() less the coupling calls).
#   bench/cfdDem/run_ideal_gas_cost.sh      prints the table
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$root/tools/setup/environment.sh"
work=$(mktemp -d /tmp/idealgas_cost.XXXXXX)
trap 'rm -rf "$work"' EXIT
for eos in constant idealGas; do
  c="$work/$eos"
  cp -r "$root/tests/denseDemFoam/restartBubbling" "$c"
  sed -i 's/^endTime .*/endTime         0.01;/' "$c/system/controlDict"
  if [ $eos = idealGas ]; then
    sed -i "s/^gasDensity .*/equationOfState     idealGas;/" "$c/constant/couplingProperties"
    sed -i "s/uniform 0;/uniform 101325;/g" "$c/0/p"
  fi
  (cd "$c" && blockMesh > log.blockMesh 2>&1 &&
   valgrind --tool=callgrind --callgrind-out-file=callgrind.out denseDemFoam > log.denseDemFoam 2> log.valgrind)
  total=$(callgrind_annotate "$c/callgrind.out" 2>/dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }')
  dem=$(callgrind_annotate --inclusive=yes "$c/callgrind.out" 2>/dev/null |
        awk '/cfdDemCoupling::(evolveDem|mapParticles|setGasAtParticles|report)/ { gsub(",", "", $1); s += $1 } END { print s + 0 }')
  echo "$eos $total $dem" >> "$work/counts"
done
awk '{ t[$1] = $2; g[$1] = $2 - $3 }
     END { printf "| equationOfState | instructions, whole run | gas solve (run less coupling calls) |\n|---|---|---|\n";
           printf "| constant | %.4g | %.4g |\n| idealGas | %.4g (x%.3f) | %.4g (x%.3f) |\n",
                  t["constant"], g["constant"], t["idealGas"], t["idealGas"] / t["constant"], g["idealGas"], g["idealGas"] / g["constant"] }' \
    "$work/counts"
