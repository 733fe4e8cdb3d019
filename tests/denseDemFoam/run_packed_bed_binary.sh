#!/usr/bin/env bash
# Binary packed bed (issue "CFD-DEM": the local Sauter mean reaches the polydisperse drag): the
# packedBedErgun lattice with every other 2.5 mm column along x replaced by 1.5 mm spheres, so each 5 mm
# gas cell holds one column of each (volume fractions 0.178 / 0.822, Sauter mean <d> = 2.2353 mm,
# phi = (pi/6)(1 + 0.6^3)/2 = 0.31835). The polydisperse laws give every particle y_i = d_i/<d>, and
# their sum over the particles is then the monodisperse law at <d> (docs/models/drag.md), so the
# pressure gradient between the taps must equal beta(phi, <d>) U0/eps^2 + rho_g g within 2%, beta
# from `denseBed drag` at <d> (measured: -0.9% at 0.2 m/s, also -0.07% ... +0.14% in the monodisperse
# packedBedErgun). The sharper check is "--against-plain": the plain per-particle Ergun (y_i = 1, what
# the drag got before the Sauter mean was passed) carries the viscous term with <d>^2 sum x_i/d_i^2 =
# 1.052 instead of 1, so the ratio of the two measured gradients must equal the ratio predicted from
# Ergun's two terms within 0.3%; with y_i = 1 that ratio would be 1.
# Usage: run_packed_bed_binary.sh <build/bin> <ErgunModified|BeetstraPolydisperse|Ergun> <U0> [U0 ...]
#        run_packed_bed_binary.sh <build/bin> --against-plain <U0>
set -euo pipefail
bin=${1:?usage: run_packed_bed_binary.sh <bin dir> <drag law> <U0>...}; law=$2; shift 2
if [ "$law" = --against-plain ]; then
  U0=${1:?--against-plain needs U0}
  out=$("$0" "$bin" ErgunModified "$U0" | tee /dev/stderr | sed -n 's/.*dP\/dy = \([0-9.]*\) Pa\/m.*/\1/p')
  plain=$("$0" "$bin" Ergun "$U0" | tee /dev/stderr | sed -n 's/.*dP\/dy = \([0-9.]*\) Pa\/m.*/\1/p')
  awk -v U="$U0" -v m="$out" -v p="$plain" 'BEGIN {
    pi = atan2(0, -1); phi = pi / 6 * (1 + 0.216) / 2; e = 1 - phi; d = 0.0022352941176470588
    xs = 0.216 / 1.216; r = d * d * (xs / 1.5e-3^2 + (1 - xs) / 2.5e-3^2)      # <d>^2 sum x_i / d_i^2
    Re = 1.2 * U * d / 1.8e-5; Fv = 150 * phi / (18 * e * e); Fi = 1.75 * Re / (18 * e * e)
    drag = 18 * 1.8e-5 * phi * (Fv + Fi) * U / (e * d * d)                 # Ergun at <d> [Pa/m]
    predicted = (drag * (r * Fv + Fi) / (Fv + Fi) + 1.2 * 9.81) / (drag + 1.2 * 9.81)
    measured = p / m
    printf "plain Ergun / ErgunModified at U0 = %s m/s: measured %.5f, predicted %.5f (<d>^2 sum x/d^2 = %.4f), difference %+.3f%%\n", U, measured, predicted, r, 100 * (measured / predicted - 1)
    if (m == "" || p == "" || measured / predicted - 1 > 0.003 || measured / predicted - 1 < -0.003) { print "FAIL"; exit 1 }
    print "PASS" }'
  exit $?
fi
. "$(dirname "$0")/caseEnvironment.sh"
case $law in
  ErgunModified|Ergun) mono=Ergun ;;
  BeetstraPolydisperse) mono=Beetstra ;;
  *) echo "FAIL: run_packed_bed_binary.sh: no monodisperse reference for '$law'"; exit 1 ;;
esac
status=0
for U0 in "$@"; do
  case="$work/$law-U$U0"
  cp -r "$here/packedBedErgun" "$case"
  sed -i "s/inlet  { type fixedValue; value uniform (0 0.5 0); }/inlet  { type fixedValue; value uniform (0 $U0 0); }/" "$case/0/U"
  sed -i "s/^dragModel .*/dragModel           $law;/" "$case/constant/couplingProperties"
  script="$case/constant/liggghts/in.liggghts"
  sed -i 's/^create_box 1 box/create_box 2 box/
          s/peratomtypepair 1 5000/peratomtypepair 2 5000 5000 5000 5000/
          s/peratomtypepair 1 0.97/peratomtypepair 2 0.97 0.97 0.97 0.97/
          s/peratomtypepair 1 0.33/peratomtypepair 2 0.33 0.33 0.33 0.33/
          s/peratomtypepair 1 0.1$/peratomtypepair 2 0.1 0.1 0.1 0.1/
          /^set group all diameter/d' "$script"
  for k in 0 1 2 3 4 5 6 7 8 9; do   # the second 2.5 mm column of each 5 mm cell becomes 1.5 mm
    awk -v k=$k 'BEGIN { printf "region col%d block %.4f %.4f INF INF INF INF units box\nset region col%d type 2\n", k, 0.005 * k + 0.0025, 0.005 * k + 0.005, k }' >> "$script"
  done
  printf 'set type 1 diameter 0.0025 density 2526\nset type 2 diameter 0.0015 density 2526\n' >> "$script"
  grep -q "peratomtypepair 2 0.1 0.1 0.1 0.1" "$script" || { echo "FAIL: the binary edit of in.liggghts did not apply"; exit 1; }
  (cd "$case" && blockMesh > log.blockMesh 2>&1 && "$bin/denseDemFoam" > log.denseDemFoam 2>&1) || {
    echo "FAIL: $law U0 = $U0: denseDemFoam failed"; tail -20 "$case/log.denseDemFoam"; exit 1; }
  d=0.0022352941176470588  # <d> = 1 / (x_s/1.5 mm + x_l/2.5 mm)
  read -r phi eps Re < <(awk -v U="$U0" -v d=$d 'BEGIN { pi = atan2(0, -1); phi = pi / 6 * (1 + 0.216) / 2
                                                   printf "%.12g %.12g %.12g\n", phi, 1 - phi, 1.2 * U * d / 1.8e-5 }')
  beta=$("$bin/denseBed" drag --model $mono --phi "$phi" --Re "$Re" --diameter $d --csv | awk -F, 'NR == 2 { print $5 }')
  tail -1 "$case/postProcessing/taps/0/p" | awk -v U="$U0" -v b="$beta" -v e="$eps" -v law=$law -v mono=$mono '{
    expected = b * U / (e * e) + 1.2 * 9.81
    measured = ($2 - $3) / 0.035
    err = (measured - expected) / expected
    printf "%s, U0 = %s m/s: dP/dy = %.2f Pa/m, %s at <d> + rho_g g = %.2f Pa/m, error %+.3f%%\n", law, U, measured, mono, expected, 100 * err
    if (err > 0.02 || err < -0.02) exit 1 }' || status=1
done
[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
