#!/usr/bin/env bash
# U_mf from a velocity ramp in a small pseudo-2D bed of 2.5 mm glass (5 x 1.5 x 15 cm, ~2200 particles,
# denseDemFoam): the inlet superficial velocity rises as 2 t m/s to 1.4 m/s (1.14 U_mf) at 0.7 s and is
# then held until 1.5 s. The pressure at the distributor is extrapolated from the mean pressures of the
# two lowest cell rows (the inlet face value misses the pressure drop over half a cell of bed).
#  - the time-averaged pressure drop over the hold (t = 0.8 .. 1.5 s) is compared with the bed weight per
#    area. The issue's target is 2%; measured -6.5% (extrapolated to the distributor) / -12.9% (inlet face):
#    in this 20-diameter-wide slugging column the floor wall carries 12.7% of the weight (measured with
#    fix wall/pseudo2d's load output), so the script reports the plateau, fails only beyond 10%, and checks
#    the momentum balance below instead;
#  - the vertical momentum balance of the bed over the hold must close within 2%: pressure drop from the
#    inlet face (the pressure the discrete gas momentum balance uses) + (load on the floor wall + load on
#    the lid) / area = bed weight per area;
#  - U_mf, where the packed-bed branch (Ergun form a U + b U^2 fitted below 0.7 of the weight) meets
#    the plateau, must be within 10% of Ergun's 1.23 m/s (eps_mf = 0.40; the thesis rounds it to 1.25).
# Writes the (U, dP) series to umf_ramp.csv in the directory given as the second argument, if any.
# Usage: run_umf_ramp.sh <build/bin> [results dir]
set -euo pipefail
bin=${1:?usage: run_umf_ramp.sh <bin dir> [results dir]}
out=${2:-}
. "$(dirname "$0")/caseEnvironment.sh"
cp -r "$here/umfRamp" "$work/case"
cd "$work/case"
blockMesh > log.blockMesh 2>&1
"$bin/denseDemFoam" > log.denseDemFoam 2>&1 || { tail -20 log.denseDemFoam; echo FAIL; exit 1; }
mass=$(awk '/^BED /{print $5}' log.liggghts)
# Mean wall load over the hold: DEM time runs 0.25 s (the settling) ahead of the gas time.
walls=$(awk '!/^#/ && NF == 3 && $1 >= 0.25 + 0.8 { s += $2 + $3; n++ } END { printf "%.10g", s / n }' wallLoad.dat)
face=$(awk '!/^#/ && NF >= 2 && $1 >= 0.8 { s += $2 - 1.2 * 9.81 * 0.15; n++ } END { printf "%.10g", s / n }' \
       postProcessing/inletPressure/0/surfaceFieldValue.dat)
awk -v mass="$mass" -v walls="$walls" -v face="$face" -v out="$out" '
  !/^#/ && NF >= 21 {
    p1 = 0; p2 = 0; for (k = 2; k <= 11; k++) { p1 += $k; p2 += $(k + 10) }; p1 /= 10; p2 /= 10
    t = $1; U = t < 0.7 ? 2 * t : 1.4; dp = 1.5 * p1 - 0.5 * p2 - 1.2 * 9.81 * 0.15   # minus the gas head
    n++; u[n] = U; p[n] = dp; time[n] = t
    if (out != "") print U "," dp > (out "/umf_ramp.csv")
  }
  END {
    W = mass * 9.81 * (1 - 1.2 / 2526) / (0.05 * 0.015)   # bed weight per area, buoyancy removed [Pa]
    for (i = 1; i <= n; i++) if (time[i] >= 0.8) { s += p[i]; c++ }
    plateau = s / c
    # least squares dp = a U + b U^2 over the packed branch (U > 0.05, dp < 0.7 W)
    for (i = 1; i <= n; i++) if (time[i] < 0.7 && u[i] > 0.05 && p[i] < 0.7 * W) {
      s11 += u[i]^2; s12 += u[i]^3; s22 += u[i]^4; r1 += u[i] * p[i]; r2 += u[i]^2 * p[i] }
    det = s11 * s22 - s12^2; a = (r1 * s22 - r2 * s12) / det; b = (s11 * r2 - s12 * r1) / det
    umf = (-a + sqrt(a^2 + 4 * b * plateau)) / (2 * b)
    ep = (plateau - W) / W; eu = (umf - 1.228) / 1.228
    wallShare = walls / (0.05 * 0.015); eb = (face + wallShare - W) / W
    printf "bed weight / area %.2f Pa, plateau %.2f Pa (%+.2f%%); packed branch dP = %.1f U + %.1f U^2; U_mf %.3f m/s (Ergun 1.228, %+.1f%%)\n", W, plateau, 100 * ep, a, b, umf, 100 * eu
    printf "walls carry %.2f Pa of the weight; inlet-face pressure drop %.2f Pa + wall load = %.2f Pa (%+.2f%% of the weight)\n", wallShare, face, face + wallShare, 100 * eb
    if (ep > 0.02 || ep < -0.02) printf "NOTE: plateau outside the 2%% target of the issue\n"
    if (ep > 0.10 || ep < -0.10 || eb > 0.02 || eb < -0.02 || eu > 0.10 || eu < -0.10) { print "FAIL"; exit 1 }
    print "PASS" }' postProcessing/bottomRows/0/p
