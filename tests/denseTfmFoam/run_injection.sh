#!/usr/bin/env bash
# Short chapter-4 injection in denseTfmFoam (tests/denseTfmFoam/injection, check_injection.py): a 14 mm
# orifice at 10 m/s for 0.1 s into a 2 mm bed held below U_mf by orificeInletVelocity.
# Usage: run_injection.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_injection.sh <bin dir>}
here=$(cd "$(dirname "$0")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam PYTHONDONTWRITEBYTECODE=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case="$work/injection"
cp -r "$here/injection" "$case"
(cd "$case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 && "$bin/denseTfmFoam" > log.denseTfmFoam 2>&1) || {
  echo "FAIL: denseTfmFoam failed"; tail -20 "$case/log.denseTfmFoam"; exit 1; }
grep -q "^End" "$case/log.denseTfmFoam" || { echo "FAIL: no End"; exit 1; }
cd "$here" && python3 check_injection.py "$case" "$bin"
