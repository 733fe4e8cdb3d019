#!/usr/bin/env bash
# johnsonJacksonSlip solids walls in denseTfmFoam (check_jj_walls.py): the injection bed to 0.06 s with
# the solids walls `slip`, and johnsonJacksonSlip at specularity 0, 0.1 and 1.
# Usage: run_jj_walls.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_jj_walls.sh <bin dir>}
here=$(cd "$(dirname "$0")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam PYTHONDONTWRITEBYTECODE=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for run in slip:- jj0:0 jj01:0.1 jj1:1; do
  name=${run%%:*}; spec=${run#*:}
  case="$work/$name"
  cp -r "$here/injection" "$case"
  sed -i 's/^endTime .*/endTime         0.06;/' "$case/system/controlDict"
  if [ "$spec" != - ]; then
    sed -i "s/^    walls     { type slip; }/    walls     { type johnsonJacksonSlip; specularity $spec; value uniform (0 0 0); }/" "$case/0/U.solids"
    grep -q johnsonJacksonSlip "$case/0/U.solids" || { echo "FAIL: could not set the wall condition"; exit 1; }
  fi
  (cd "$case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 && "$bin/denseTfmFoam" > log.denseTfmFoam 2>&1) || {
    echo "FAIL: denseTfmFoam failed ($name)"; tail -20 "$case/log.denseTfmFoam"; exit 1; }
done
cd "$here" && python3 check_jj_walls.py "$work" 0.06
