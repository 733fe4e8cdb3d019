#!/usr/bin/env bash
# Serial and mpirun -np 2 runs of in.settle (1000 particles, 10,000 steps) must agree:
#  - bitwise (max |dx| <= 1e-15 m) after 2000 steps: the decomposition changes no arithmetic until the
#    first contact that straddles the processor boundary sums its forces in another order;
#  - to 1e-10 m after 4000 steps: that first 1-ulp difference (~1e-17 m, near step 3000) grows ~40x per
#    1000 steps, the round-off bound of a chaotic granular flow (docs/liggghts/README.md);
#  - after 10,000 steps individual particles may differ by a diameter, so only what a user measures is
#    compared: the particle count (identical) and the mean height (to 1e-3 relative).
set -euo pipefail
exe=${1:?usage: compare_serial_np2.sh denseLiggghts}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
"$exe" -in "$here/in.settle" -var out serial -log none -screen none
mpirun -np 2 "$exe" -in "$here/in.settle" -var out np2 -log none -screen none
compare() {  # file1 file2 -> "maxdiff count"
  awk 'BEGIN{m=0} FNR==NR{if(NF==7){x[$1]=$2;y[$1]=$3;z[$1]=$4}; next}
       NF==7{ if(!($1 in x)){print "missing", $1; exit 1}
              d=sqrt(($2-x[$1])^2+($3-y[$1])^2+($4-z[$1])^2); if(d>m)m=d; n++ }
       END{printf "%.3e %d\n", m, n}' "$1" "$2"
}
read -r d2000 n2000 <<<"$(compare serial.2000 np2.2000)"
read -r d4000 n4000 <<<"$(compare serial.4000 np2.4000)"
read -r d10000 n10000 <<<"$(compare serial.10000 np2.10000)"
meanHeight() { awk 'NF==7{s+=$3; n++} END{printf "%.12e\n", s/n}' "$1"; }
h1=$(meanHeight serial.10000); h2=$(meanHeight np2.10000)
echo "max |x_serial - x_np2|: ${d2000} m after 2000 steps, ${d4000} m after 4000, ${d10000} m after 10000"
echo "mean height after 10000 steps: serial ${h1} m, np 2 ${h2} m; particles ${n10000}"
awk -v a="$d2000" -v b="$d4000" -v n="$n10000" -v h1="$h1" -v h2="$h2" 'BEGIN{
  if (n != 1000) { print "FAIL: particle count " n " != 1000"; exit 1 }
  if (a > 1e-15) { print "FAIL: serial and np 2 differ after 2000 steps"; exit 1 }
  if (b > 1e-10) { print "FAIL: divergence after 4000 steps above the round-off bound"; exit 1 }
  r = (h1 - h2) / h1; if (r < 0) r = -r
  if (r > 1e-3) { print "FAIL: mean height differs by " r; exit 1 }
  print "PASS" }'
