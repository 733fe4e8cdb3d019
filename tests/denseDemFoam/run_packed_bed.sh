#!/usr/bin/env bash
# Packed bed (2400 fixed 2.5 mm spheres, simple-cubic lattice, eps = 1 - pi/6) in denseDemFoam: the
# pressure gradient between two taps inside the bed must follow Ergun (1952) plus the gas hydrostatic
# rho_g g within 3% at superficial velocities below U_mf (1.23 m/s for 2.5 mm glass), and the mapped
# solid volume must equal the particle volume to 1e-12 in every flow step.
# Usage: run_packed_bed.sh <build/bin> <U0> [U0 ...]
set -euo pipefail
bin=${1:?usage: run_packed_bed.sh <bin dir> <U0>...}; shift
. "$(dirname "$0")/caseEnvironment.sh"
status=0
for U0 in "$@"; do
  case="$work/U$U0"
  cp -r "$here/packedBedErgun" "$case"
  sed -i "s/inlet  { type fixedValue; value uniform (0 0.5 0); }/inlet  { type fixedValue; value uniform (0 $U0 0); }/" "$case/0/U"
  (cd "$case" && blockMesh > log.blockMesh 2>&1 && "$bin/denseDemFoam" > log.denseDemFoam 2>&1) || {
    echo "FAIL: U0 = $U0: denseDemFoam failed"; tail -20 "$case/log.denseDemFoam"; exit 1; }
  # Mapped solid volume = particle volume every flow step (issue "CFD-DEM" test 4).
  awk '/mapped\/particle volume - 1 =/{ for (i = 1; i <= NF; i++) if ($i == "=") v = $(i + 1) + 0; if (v > m) m = v }
       END { printf "max |mapped / particle volume - 1| over the run: %.2e\n", m; if (m > 1e-12) exit 1 }' \
      "$case/log.denseDemFoam" || status=1
  tail -1 "$case/postProcessing/taps/0/p" | awk -v U="$U0" '{
    mu = 1.8e-5; rho = 1.2; d = 2.5e-3; pi = atan2(0, -1); phi = pi / 6; e = 1 - phi
    ergun = 150 * phi^2 * mu * U / (e^3 * d^2) + 1.75 * phi * rho * U^2 / (e^3 * d)   # Ergun (1952) [Pa/m]
    expected = ergun + rho * 9.81
    measured = ($2 - $3) / 0.035
    err = (measured - expected) / expected
    printf "U0 = %s m/s: dP/dy = %.2f Pa/m, Ergun + rho_g g = %.2f Pa/m, error %+.3f%%\n", U, measured, expected, 100 * err
    if (err > 0.03 || err < -0.03) exit 1 }' || status=1
done
[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
