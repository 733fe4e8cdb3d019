#!/usr/bin/env bash
# Cost of the LIGGGHTS set-up before each sub-cycle: demSetup full against minimal (docs/cfd-dem.md, "One
# flow step"; docs/benchmarks.md, "DEM set-up per flow step"). The restart test case
# (tests/denseDemFoam/restartBubbling: 2185 spheres of 2.5 mm, 1.4 m/s, 20 DEM steps per flow step) runs
# for T s of bed (default 0.5) both ways at the same time, so that both see the same load; prints their CPU
# seconds (ExecutionTime), the DEM share of each, the ratio, and the largest particle position difference.
# Usage: bench/cfdDem/run_dem_setup.sh [T]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd); root=$here/../..
. "$root/tools/setup/environment.sh" >/dev/null
T=${1:-0.5}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
for m in full minimal; do
  cp -r "$root/tests/denseDemFoam/restartBubbling" "$work/$m"
  echo "demSetup            $m;" >> "$work/$m/constant/couplingProperties"
  steps=$(awk -v t="$T" 'BEGIN { printf "%d", t / 1e-4 + 0.5 }')   # one write, at the end (flow step 1e-4 s)
  sed -i "s/^endTime .*/endTime         $T;/; s/^writeInterval .*/writeInterval   $steps;/" "$work/$m/system/controlDict"
  (cd "$work/$m" && blockMesh > log.blockMesh 2>&1)
done
for m in full minimal; do (cd "$work/$m" && denseDemFoam > log.denseDemFoam 2>&1) & done
wait
for m in full minimal; do
  cpu=$(awk '/^ExecutionTime/{c=$3} END{print c}' "$work/$m/log.denseDemFoam")
  dem=$(grep '^DEM:' "$work/$m/log.denseDemFoam" | tail -1 | sed 's/.*time DEM \([0-9.]*\)%.*/\1/')
  echo "$m $cpu $dem $(grep -c 'Setting up run' "$work/$m/log.liggghts")"
done | awk '{ cpu[$1] = $2; dem[$1] = $2 * $3 / 100
              printf "demSetup %-8s CPU %7.2f s, DEM %7.2f s (%s%%), full LIGGGHTS set-ups %d\n", $1, $2, $2 * $3 / 100, $3, $4 }
            END { printf "full / minimal: whole run %.2fx, DEM %.2fx\n", cpu["full"] / cpu["minimal"], dem["full"] / dem["minimal"] }'
t=$(ls -d "$work/full"/[0-9]* | sort -g | tail -1); t=${t##*/}
/usr/bin/python3 - "$work/full/$t/particles.dump" "$work/minimal/$t/particles.dump" <<'PY'
import sys
def rd(f):
    L = open(f).read().split("ITEM: ATOMS")[1].splitlines()[1:]
    return {int(l.split()[0]): list(map(float, l.split()[2:5])) for l in L if l.strip()}
a, b = rd(sys.argv[1]), rd(sys.argv[2])
print("particles %d / %d; max |dx| full - minimal at the end: %.3e m" % (len(a), len(b),
      max(max(abs(p - q) for p, q in zip(a[k], b[k])) for k in a)))
PY
