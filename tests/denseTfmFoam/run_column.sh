#!/usr/bin/env bash
# One-column bed of 1.5 mm glass in denseTfmFoam (tests/denseTfmFoam/column, check_column.py).
# Usage: run_column.sh <build/bin> <U0 [m/s]> <endTime [s]> <mode: rest|ergun|fluid> [check from time]
set -euo pipefail
bin=${1:?usage: run_column.sh <bin dir> <U0> <endTime> <mode> [t]}; U0=$2; endTime=$3; mode=$4; from=${5:-$3}
here=$(cd "$(dirname "$0")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam PYTHONDONTWRITEBYTECODE=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case="$work/column"
cp -r "$here/column" "$case"
sed -i "s/inlet     { type fixedValue; value uniform (0 0 0); }/inlet     { type fixedValue; value uniform (0 $U0 0); }/" "$case/0/U.gas"
sed -i "s/^endTime .*/endTime $endTime;/" "$case/system/controlDict"
if [ "$mode" = fluid ]; then sed -i "s/^writeInterval .*/writeInterval 0.02;/" "$case/system/controlDict"; fi
(cd "$case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 && "$bin/denseTfmFoam" > log.denseTfmFoam 2>&1) || {
  echo "FAIL: denseTfmFoam failed"; tail -20 "$case/log.denseTfmFoam"; exit 1; }
grep -q "^End" "$case/log.denseTfmFoam" || { echo "FAIL: no End"; exit 1; }
python3 "$here/check_column.py" "$case" "$from" "$U0" "$mode"
