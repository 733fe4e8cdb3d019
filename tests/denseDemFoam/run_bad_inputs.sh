#!/usr/bin/env bash
# Malformed denseDemFoam cases: each must stop with a non-zero exit and a message naming the file or key
# and what was expected (never a crash or a hang). Each case is the packed-bed case with one edit.
# Usage: run_bad_inputs.sh <build/bin>
set -uo pipefail
bin=${1:?usage: run_bad_inputs.sh <bin dir>}
. "$(dirname "$0")/caseEnvironment.sh"
failures=0
# name | file to edit | sed expression | regex the output must contain
while IFS='|' read -r name file edit expect; do
  [ -z "$name" ] && continue
  case="$work/$name"
  cp -r "$here/packedBedErgun" "$case"
  sed -i "$edit" "$case/$file"
  (cd "$case" && blockMesh > log.blockMesh 2>&1)
  (cd "$case" && timeout 120 "$bin/denseDemFoam" > log 2>&1); rc=$?
  if [ "$rc" -eq 0 ] || [ "$rc" -eq 124 ] || [ "$rc" -ge 128 ] || ! grep -Eq "$expect" "$case/log"; then
    echo "FAIL $name (exit $rc): expected /$expect/"; tail -15 "$case/log"; failures=$((failures + 1))
  else
    echo "ok   $name: $(grep -Eo "$expect" "$case/log" | head -1)"
  fi
done <<'CASES'
unknown_kernel|constant/couplingProperties|s/voidFractionKernel  divided;/voidFractionKernel  gaussian;/|voidFractionKernel: void-fraction kernel: unknown kernel 'gaussian' \(valid: centre, divided, diffused\)
unknown_drag|constant/couplingProperties|s/dragModel           ErgunWenYu;/dragModel           Beetstraa;/|dragModel: drag: unknown drag law 'Beetstraa' \(valid: ErgunWenYu, Ergun, WenYu
missing_gas_density|constant/couplingProperties|/gasDensity/d|Entry 'gasDensity' not found in dictionary "[^"]*constant/couplingProperties"
negative_viscosity|constant/couplingProperties|s/gasViscosity        1.8e-5;/gasViscosity        -1e-5;/|gasViscosity = -1e-05 is outside \(0, inf\) Pa s
unknown_momentum_exchange|constant/couplingProperties|s/^minVoidFraction     0.3;/minVoidFraction     0.3;\nmomentumExchange    implicit;/|momentumExchange: unknown mode 'implicit' \(valid: conservative, semiImplicit\) in [^ ]*constant/couplingProperties
unknown_dem_setup|constant/couplingProperties|s/^minVoidFraction     0.3;/minVoidFraction     0.3;\ndemSetup            partial;/|demSetup: unknown mode 'partial' \(valid: minimal, full\) in [^ ]*constant/couplingProperties
void_fraction_limit|constant/couplingProperties|s/minVoidFraction     0.3;/minVoidFraction     1.2;/|minVoidFraction = 1.2 is outside \(0.05, 0.9\]
missing_script|constant/couplingProperties|s/in.liggghts/in.missing/|cannot open the LIGGGHTS input script '.*constant/liggghts/in.missing'
step_not_a_multiple|system/controlDict|s/^deltaT          1e-4;/deltaT          1.5e-5;/|flow time step \(1.5e-05 s\) is not an integer multiple of the DEM time step \(1e-05 s\)
particle_outside_mesh|constant/liggghts/in.liggghts|s/0 0.05 0 0.10 0 0.015 units box/0 0.08 0 0.10 0 0.015 units box/;s/^set group all diameter/create_atoms 1 single 0.07 0.05 0.0075 units box\nset group all diameter/|particle [0-9]+ at \(0.07, 0.05, 0.0075\) is outside the gas mesh
liggghts_script_error|constant/liggghts/in.liggghts|s/coefficientRestitution peratomtypepair 1 0.97/coefficientRestitution peratomtypepair 1 1.5/|LIGGGHTS stopped the run: ERROR: Pair gran/springdashpot: coefficientRestitution for types 1 1 is 1.5, expected a value in \(0, 1\]
CASES
[ "$failures" -eq 0 ] && echo PASS || echo "FAIL: $failures case(s)"
exit "$failures"
