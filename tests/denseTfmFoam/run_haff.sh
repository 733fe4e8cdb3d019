#!/usr/bin/env bash
# Homogeneous cooling in a periodic box with no gas (tests/denseTfmFoam/haff): Theta against Haff's law
# within 1% (check_haff.py). Usage: run_haff.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_haff.sh <bin dir>}
here=$(cd "$(dirname "$0")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam PYTHONDONTWRITEBYTECODE=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case="$work/haff"
cp -r "$here/haff" "$case"
(cd "$case" && blockMesh > log.blockMesh 2>&1 && "$bin/denseTfmFoam" > log.denseTfmFoam 2>&1) || {
  echo "FAIL: denseTfmFoam failed"; tail -20 "$case/log.denseTfmFoam"; exit 1; }
grep -q "^End" "$case/log.denseTfmFoam" || { echo "FAIL: no End"; exit 1; }
# dt alpha theta0 e d alphaMax tolerance: as in haff/system/controlDict, 0/, constant/tfmProperties
python3 "$here/check_haff.py" "$case/log.denseTfmFoam" 2e-5 0.3 0.01 0.9 1e-3 0.60 0.01
