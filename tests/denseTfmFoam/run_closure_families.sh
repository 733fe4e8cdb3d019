#!/usr/bin/env bash
# The kinetic-theory families and the frictional viscosity selected by name (tfmProperties keys
# solidsPressureModel, viscosityModel, conductivityModel, dissipationModel, frictionalViscosity):
# the injection bed to 0.04 s once per selection (check_closure_families.py).
# Usage: run_closure_families.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_closure_families.sh <bin dir>}
here=$(cd "$(dirname "$0")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam PYTHONDONTWRITEBYTECODE=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# name | lines added to tfmProperties ("algebraic" runs use the algebraic theta, "transport" ones the
# transport equation, so that the conductivity is exercised)
runs=(
  "default|"
  "pressureSRO|solidsPressureModel SyamlalRogersOBrien;"
  "viscosityGidaspow|viscosityModel Gidaspow;"
  "viscositySyamlal|viscosityModel Syamlal;"
  "dissipationJS|dissipationModel JenkinsSavage;"
  "friction|frictionalViscosity Schaeffer; SchaefferCoeffs { angleOfInternalFriction 28.5; }"
  "transport|granularTemperature transport;"
  "conductivitySyamlal|granularTemperature transport; conductivityModel Syamlal;"
)
for run in "${runs[@]}"; do
  name=${run%%|*}; extra=${run#*|}
  case="$work/$name"
  cp -r "$here/injection" "$case"
  sed -i 's/^endTime .*/endTime         0.04;/' "$case/system/controlDict"
  if [[ $extra == *"granularTemperature transport"* ]]; then
    sed -i '/^granularTemperature/d' "$case/constant/tfmProperties"
    sed -i 's/^internalField uniform 0;/internalField uniform 1e-4;/' "$case/0/Theta"   # a start from 0 is refused
  fi
  [ -z "$extra" ] || echo "$extra" >> "$case/constant/tfmProperties"
  (cd "$case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 && "$bin/denseTfmFoam" > log.denseTfmFoam 2>&1) || {
    echo "FAIL: denseTfmFoam failed ($name)"; tail -20 "$case/log.denseTfmFoam"; exit 1; }
done
cd "$here" && python3 check_closure_families.py "$work" 0.04
