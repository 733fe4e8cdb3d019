#!/usr/bin/env bash
# Restart of denseTfmFoam (issue "Reliability" item 3): the one-column bed (tests/denseTfmFoam/column)
# fluidised at U0 = 1.2 m/s, run straight to T, and run to T/2, stopped and restarted from the T/2
# time directory (startFrom latestTime) to T. The end fields alpha.solids, U.solids, U.gas, p and Theta
# of the two runs must agree to round-off: max |difference| <= 1e-13 x the largest |value| of the field.
# The time directories are written in ASCII with 17 significant digits (writePrecision 17), which
# round-trips every double, so what is compared is the state the solver writes, not the precision of
# the written numbers. A second, informative pass uses the case's own writePrecision (12) and prints
# the difference that the precision of the written files alone makes (no pass/fail).
# Usage: run_restart.sh <build/bin> [T (default 0.2 s)] [fixed|adjustable time step (default fixed)]
set -euo pipefail
bin=$(cd "${1:?usage: run_restart.sh <bin dir> [T] [fixed|adjustable]}" && pwd)
T=${2:-0.2}
dtMode=${3:-fixed}
here=$(cd "$(dirname "$0")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam PYTHONDONTWRITEBYTECODE=1
export LD_LIBRARY_PATH="$bin/../lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
half=$(python3 -c "print(repr($T / 2))")
U0=1.2

# make_case <dir> <writePrecision>: the column, fluidised, meshed and filled.
make_case() {
  cp -r "$here/column" "$1"
  sed -i "s/inlet     { type fixedValue; value uniform (0 0 0); }/inlet     { type fixedValue; value uniform (0 $U0 0); }/" "$1/0/U.gas"
  sed -i "s/^writeInterval .*/writeInterval $half;/; s/^writePrecision .*/writePrecision $2;/; s/^timePrecision .*/timePrecision 8;/" \
    "$1/system/controlDict"
  if [ "$dtMode" = fixed ]; then sed -i "s/^adjustTimeStep .*/adjustTimeStep  no;/" "$1/system/controlDict"; fi
  (cd "$1" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1) || { echo "FAIL: blockMesh/setFields in $1"; exit 1; }
}
# run <dir> <endTime> <startFrom> <log>
run() {
  sed -i "s/^endTime .*/endTime $2;/; s/^startFrom .*/startFrom $3;/" "$1/system/controlDict"
  (cd "$1" && timeout 300 "$bin/denseTfmFoam" > "$4" 2>&1) || { echo "FAIL: denseTfmFoam in $1 ($4)"; tail -20 "$1/$4"; exit 1; }
  grep -q "^End" "$1/$4" || { echo "FAIL: no End in $1/$4"; exit 1; }
}
# compare <straight> <restarted> <tolerance or ->: prints the max difference per field.
compare() {
  python3 - "$here" "$1" "$2" "$T" "$3" <<'PY'
import os, sys
sys.path.insert(0, sys.argv[1])
from foamfield import read_internal
a, b, T, tol = sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5]
tname = lambda case: [d for d in os.listdir(case) if d.replace('.', '', 1).isdigit() and abs(float(d) - float(T)) < 1e-12][0]
ok = True
for f in ["alpha.solids", "U.solids", "U.gas", "p", "Theta", "phi.solids", "phi.gas"]:
    pa, pb = os.path.join(a, tname(a), f), os.path.join(b, tname(b), f)
    x, y = read_internal(pa, 60), read_internal(pb, 60)
    flat = lambda v: [c for e in v for c in (e if isinstance(e, tuple) else (e,))]
    x, y = flat(x), flat(y)
    if len(x) != len(y):
        print(f"{f}: {len(x)} against {len(y)} values"); ok = False; continue
    scale = max(max(abs(v) for v in x), 1e-300)
    d = max(abs(u - v) for u, v in zip(x, y))
    line = f"{f:13s} max |straight - restarted| = {d:.3e}  (max |value| {scale:.3e}, relative {d / scale:.3e})"
    if tol != "-" and f in ["alpha.solids", "U.solids", "U.gas", "p", "Theta"]:
        good = d <= float(tol) * scale
        ok = ok and good
        line += "  ok" if good else "  BAD"
    print(line)
if tol != "-":
    print("PASS" if ok else "FAIL")
    sys.exit(0 if ok else 1)
PY
}

for prec in 17 12; do
  make_case "$work/straight$prec" "$prec"
  cp -r "$work/straight$prec" "$work/restarted$prec"
  run "$work/straight$prec" "$T" startTime log.all
  run "$work/restarted$prec" "$half" startTime log.first
  run "$work/restarted$prec" "$T" latestTime log.second
  grep -q "^Time = $T\$" "$work/restarted$prec/log.second" || { echo "FAIL: the restarted run did not reach $T"; exit 1; }
  n1=$(grep -c "^Time = " "$work/straight$prec/log.all"); n2=$(( $(grep -c "^Time = " "$work/restarted$prec/log.first") + $(grep -c "^Time = " "$work/restarted$prec/log.second") ))
  echo "writePrecision $prec, $dtMode time step, T = $T s, restart at $half s: $n1 steps straight, $n2 steps restarted"
  [ "$n1" -eq "$n2" ] || { echo "FAIL: the restarted run took $n2 steps, the straight one $n1"; exit 1; }
  if [ "$prec" = 17 ]; then
    compare "$work/straight17" "$work/restarted17" 1e-13 > "$work/result" || true
    cat "$work/result"
  else
    echo "(informative: the case's own writePrecision 12)"
    compare "$work/straight12" "$work/restarted12" -
  fi
done
grep -q "^PASS" "$work/result"
