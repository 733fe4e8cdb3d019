#!/usr/bin/env bash
# The denseBed contact law (pair gran/springdashpot + fix wall/pseudo2d) against LIGGGHTS' built-in
# pair gran hooke/stiffness and hooke with fix wall/gran planes: the same 20,000-particle pseudo-2D
# packing, 10,000 steps, serial, in one script. Prints particle-steps per second and the ratio.
# Usage: bench/liggghts/run_contact_benchmark.sh [repeats]   (after ./Allwmake; results in docs/benchmarks.md)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/setup/environment.sh"
repeats=${1:-2}
work="$root/build/bench-contact"
mkdir -p "$work" && cd "$work"
cp "$here"/in.* .
if [ ! -f packing.data ]; then
  echo "settling the packing (60,000 steps, about 1.5 min) ..."
  denseLiggghts -in in.packing -log none -screen none
fi
declare -A best
for r in $(seq "$repeats"); do
  for v in denseBed hookeStiffness hooke; do  # interleaved, so machine noise hits all alike
    t=$(denseLiggghts -in in.run.$v -log none | awk '/^Loop time/{print $4}')
    if [ -z "${best[$v]:-}" ] || awk -v a="$t" -v b="${best[$v]}" 'BEGIN{exit !(a<b)}'; then best[$v]=$t; fi
    echo "run $r: $v ${t} s"
  done
done
echo
printf "%-16s %10s %22s %10s\n" variant "time[s]" "particle-steps/s" "vs ours"
for v in denseBed hookeStiffness hooke; do
  awk -v v="$v" -v t="${best[$v]}" -v o="${best[denseBed]}" \
      'BEGIN{printf "%-16s %10.2f %22.3e %10.3f\n", v, t, 2e8/t, o/t}'
done
echo "(vs ours = our time / their time: below 1 means denseBed is faster; best of $repeats runs)"
