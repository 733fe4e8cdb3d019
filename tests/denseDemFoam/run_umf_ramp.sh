#!/usr/bin/env bash
# U_mf ramp and pressure-drop plateau (issue #4 Test 3) in a small pseudo-2D bed of 2.5 mm glass
# (5 x 1.5 x 15 cm, 2185 particles, 2.5 mm gas cells, denseDemFoam): the inlet superficial velocity rises as 2 t m/s to 2.4 m/s
# (1.95 U_mf) at 1.2 s and is held until 2.4 s. Why this procedure, and the runs behind it: umfRamp/README.md.
#  - pressure at the distributor: the area average on the inlet face. The face pressure includes the
#    pressure drop over the lowest half cell (pEqn.H: the face momentum balance with the cell's drag), so
#    the lowest cell row gets its full gas support; on 5 mm cells the floor still carried 3.7% of the
#    weight against 1.4% on these 2.5 mm cells (README; 1.8% with the contact history kept). The
#    pressure extrapolated from the two lowest
#    cell rows is printed as a cross-check;
#  - plateau: the pressure drop averaged over t = 1.6 .. 2.4 s, less the two terms of the bed's vertical
#    momentum balance that are not its weight and that a long average in a tall column would remove: the
#    bed's momentum change over the window / (duration x area) (the slugging bed's inertia: +-4% of the
#    weight over this window) and the load of particles thrown against the lid / area. It must be within 2%
#    of the bed weight per area (buoyancy removed). The floor is not corrected for: near U_mf the gas
#    bypasses the emulsion through the slugs and the floor carries part of the bed (5 mm cells, before the
#    inlet-face balance: at 1.4 m/s, 1.14 U_mf,
#    the plateau is 6.6% low, at 1.9 m/s 3.0%), so the plateau is read at 1.95 U_mf;
#  - the vertical momentum balance of the bed over the window must close within 2%: inlet-face pressure
#    drop (the pressure the discrete gas momentum balance uses) + (floor load - lid load) / area = bed weight
#    per area + momentum change / (duration x area);
#  - U_mf, where the packed-bed branch (Ergun form a U + b U^2 fitted below 0.7 of the weight on the rising
#    ramp, U < 1.2 m/s) meets the plateau, must be within 10% of Ergun's 1.228 m/s (eps_mf = 0.40; the
#    thesis rounds it to 1.25).
# Prints the measured numbers, with the floor's share of the weight. Writes the (t, U, dP) series to
# umf_ramp.csv in the directory given as the second argument, if any.
# Usage: run_umf_ramp.sh <build/bin> [results dir]
set -euo pipefail
bin=${1:?usage: run_umf_ramp.sh <bin dir> [results dir]}
out=${2:-}
. "$(dirname "$0")/caseEnvironment.sh"
cp -r "$here/umfRamp" "$work/case"
cd "$work/case"
blockMesh > log.blockMesh 2>&1
"$bin/denseDemFoam" > log.denseDemFoam 2>&1 || { tail -20 log.denseDemFoam; echo FAIL; exit 1; }
t1=1.6; t2=2.4   # averaging window (gas time); the ramp ends at 1.2 s
mass=$(awk '/^BED /{print $5}' log.liggghts)
# Mean floor and lid loads [N] and the change of the bed's vertical centre-of-mass velocity [m/s] over the
# window: DEM time runs 0.25 s (the settling) ahead of the gas time.
walls=$(awk -v t1=$t1 -v t2=$t2 '!/^#/ && NF == 4 && $1 >= 0.25 + t1 - 1e-9 && $1 <= 0.25 + t2 + 1e-9 {
          f += $2; l += $3; n++; if (!n1) { v1 = $4; n1 = 1 }; v2 = $4 }
        END { printf "%.10g %.10g %.10g", f / n, l / n, v2 - v1 }' wallLoad.dat)
face=postProcessing/inletPressure/0/surfaceFieldValue.dat
# Cross-check: the distributor pressure extrapolated from the two lowest cell rows over the window.
extrap=$(awk -v t1=$t1 -v t2=$t2 '!/^#/ && NF >= 21 && $1 >= t1 - 1e-9 && $1 <= t2 + 1e-9 {
           p1 = 0; p2 = 0; for (k = 2; k <= 11; k++) { p1 += $k; p2 += $(k + 10) }
           s += (1.5 * p1 - 0.5 * p2) / 10 - 1.2 * 9.81 * 0.15; n++ }
         END { printf "%.10g", s / n }' postProcessing/bottomRows/0/p)
awk -v mass="$mass" -v walls="$walls" -v extrap="$extrap" -v out="$out" -v t1=$t1 -v t2=$t2 '
  !/^#/ && NF >= 2 {
    t = $1; U = t < 1.2 ? 2 * t : 2.4; dp = $2 - 1.2 * 9.81 * 0.15   # inlet face, minus the gas head
    n++; u[n] = U; p[n] = dp; time[n] = t
    if (out != "") print t "," U "," dp > (out "/umf_ramp.csv")
  }
  END {
    A = 0.05 * 0.015
    W = mass * 9.81 * (1 - 1.2 / 2526) / A   # bed weight per area, buoyancy removed [Pa]
    for (i = 1; i <= n; i++) if (time[i] >= t1 - 1e-9 && time[i] <= t2 + 1e-9) { s += p[i]; c++ }
    face = s / c
    split(walls, w, " "); floorP = w[1] / A; lidP = w[2] / A; dmom = mass * w[3] / (t2 - t1) / A
    plateau = face - dmom - lidP
    # least squares dp = a U + b U^2 over the packed branch (rising ramp, U > 0.05, dp < 0.7 W)
    for (i = 1; i <= n; i++) if (time[i] < 0.6 && u[i] > 0.05 && p[i] < 0.7 * W) {
      s11 += u[i]^2; s12 += u[i]^3; s22 += u[i]^4; r1 += u[i] * p[i]; r2 += u[i]^2 * p[i] }
    det = s11 * s22 - s12^2; a = (r1 * s22 - r2 * s12) / det; b = (s11 * r2 - s12 * r1) / det
    umf = (-a + sqrt(a^2 + 4 * b * plateau)) / (2 * b)
    ep = (plateau - W) / W; eu = (umf - 1.228) / 1.228
    eb = (face + floorP - lidP - W - dmom) / W
    printf "hold at 2.4 m/s (1.95 U_mf), window %.1f-%.1f s: bed weight / area %.2f Pa\n", t1, t2, W
    printf "pressure drop on the inlet face %.2f Pa (%+.2f%%), extrapolated from the two lowest cell rows %.2f Pa (%+.2f%%); bed momentum change %+.2f Pa, lid %.2f Pa, floor %.2f Pa (%.2f%% of the weight)\n", face, 100 * (face - W) / W, extrap, 100 * (extrap - W) / W, dmom, lidP, floorP, 100 * floorP / W
    printf "plateau (inlet face - momentum change - lid) %.2f Pa (%+.2f%% of the weight, limit 2%%)\n", plateau, 100 * ep
    printf "momentum balance: inlet face + floor - lid - momentum change = %.2f Pa (%+.2f%% of the weight, limit 2%%)\n", face + floorP - lidP - dmom, 100 * eb
    printf "packed branch dP = %.1f U + %.1f U^2; U_mf %.3f m/s (Ergun 1.228, %+.1f%%, limit 10%%)\n", a, b, umf, 100 * eu
    if (ep > 0.02 || ep < -0.02 || eb > 0.02 || eb < -0.02 || eu > 0.10 || eu < -0.10) { print "FAIL"; exit 1 }
    print "PASS" }' "$face"
