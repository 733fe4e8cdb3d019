#!/usr/bin/env bash
# Mass conservation per phase: the column closed at the top (walls everywhere), a bed released at
# alpha = 0.45 above an empty region so that it falls and collapses; 1000 fixed steps of 1e-4 s.
# Solids and gas volumes (logged each step) must stay at their initial values to 1e-10 relative, and
# alpha.solids within [0, maxPacking] (to round-off, 1e-14) in every step. Usage: run_conservation.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_conservation.sh <bin dir>}
here=$(cd "$(dirname "$0")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam PYTHONDONTWRITEBYTECODE=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case="$work/closed"
cp -r "$here/column" "$case"
cd "$case"
sed -i 's/outlet    { type patch;/outlet    { type wall;/' system/blockMeshDict
sed -i 's/^    outlet .*/    outlet    { type fixedFluxPressure; value uniform 0; }/' 0/p
sed -i 's/^    outlet .*/    outlet    { type slip; }/' 0/U.gas 0/U.solids
sed -i 's/^    outlet .*/    outlet    { type zeroGradient; }/' 0/alpha.solids
sed -i 's/^endTime .*/endTime 0.1;/; s/^adjustTimeStep .*/adjustTimeStep no;/; s/^writeInterval .*/writeInterval 0.1;/' system/controlDict
sed -i 's/box (-1 -1 -1) (1 0.10 1); fieldValues ( volScalarFieldValue alpha.solids 0.55 )/box (-1 0.05 -1) (1 0.15 1); fieldValues ( volScalarFieldValue alpha.solids 0.45 )/' system/setFieldsDict
(blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 && "$bin/denseTfmFoam" > log.denseTfmFoam 2>&1) || {
  echo "FAIL: denseTfmFoam failed"; tail -20 log.denseTfmFoam; exit 1; }
python3 - "$here" log.denseTfmFoam <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from foamfield import log_values
log = sys.argv[2]
vs, vg = log_values(log, "solids volume "), log_values(log, "gas volume ")
lines = [l.split() for l in open(log) if l.startswith("alpha.solids: min ")]
amin, amax = [float(l[2]) for l in lines], [float(l[4]) for l in lines]
vs0 = 0.45 * 0.10 * 0.01 * 0.01    # setFieldsDict box: alpha 0.45 over 0.10 m of the 0.01 x 0.01 column
vtot = 0.30 * 0.01 * 0.01
ds = max(abs(v - vs0) for v in vs) / vs0
dg = max(abs(v - (vtot - vs0)) for v in vg) / (vtot - vs0)
umax = max(log_values(log, "max|U.solids| "))
print(f"{len(vs)} steps: solids volume {vs0:.6e} m3, largest relative change {ds:.3e}; "
      f"gas volume {vtot - vs0:.6e} m3, largest relative change {dg:.3e}")
print(f"alpha.solids in [{min(amin):.6g}, {max(amax):.6g}] over all steps; largest |U.solids| {umax:.3g} m/s")
ok = len(vs) >= 1000 and ds < 1e-10 and dg < 1e-10 and min(amin) >= -1e-14 and max(amax) <= 0.60 and umax > 0.05
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
