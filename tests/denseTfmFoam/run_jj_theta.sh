#!/usr/bin/env bash
# johnsonJacksonTheta granular-energy walls in denseTfmFoam (check_jj_theta.py): the injection bed with the
# transported Theta (from 1e-4 m2/s2) to 0.05 s, Theta walls zeroGradient, and johnsonJacksonTheta with
# (specularity, wallRestitution) = (0, 1), (0, 0.5) and (1, 1), the last with johnsonJacksonSlip solids walls
# of specularity 1 (the other runs: slip).
# Usage: run_jj_theta.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_jj_theta.sh <bin dir>}
here=$(cd "$(dirname "$0")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam PYTHONDONTWRITEBYTECODE=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for run in zg:- elastic:0:1 dissipating:0:0.5 producing:1:1; do
  name=${run%%:*}; spec=$(echo "$run" | cut -d: -f2); ew=$(echo "$run" | cut -d: -f3)
  case="$work/$name"
  cp -r "$here/injection" "$case"
  sed -i 's/^endTime .*/endTime         0.05;/' "$case/system/controlDict"
  sed -i 's/^granularTemperature .*/granularTemperature transport;/' "$case/constant/tfmProperties"
  sed -i 's/^internalField uniform 0;/internalField uniform 1e-4;/' "$case/0/Theta"
  if [ "$spec" != - ]; then
    sed -i "s/^    walls     { type zeroGradient; }/    walls     { type johnsonJacksonTheta; specularity $spec; wallRestitution $ew; value uniform 1e-4; }/" "$case/0/Theta"
    grep -q johnsonJacksonTheta "$case/0/Theta" || { echo "FAIL: could not set the wall condition"; exit 1; }
  fi
  if [ "$name" = producing ]; then   # the consistent pair: the solids slip of the same specularity
    sed -i "s/^    walls     { type slip; }/    walls     { type johnsonJacksonSlip; specularity $spec; value uniform (0 0 0); }/" "$case/0/U.solids"
    grep -q johnsonJacksonSlip "$case/0/U.solids" || { echo "FAIL: could not set the solids wall condition"; exit 1; }
  fi
  (cd "$case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 && "$bin/denseTfmFoam" > log.denseTfmFoam 2>&1) || {
    echo "FAIL: denseTfmFoam failed ($name)"; tail -20 "$case/log.denseTfmFoam"; exit 1; }
done
cd "$here" && python3 check_jj_theta.py "$work" 0.05
