#!/usr/bin/env bash
# Momentum exchange of denseDemFoam (issue #4 Deliver 2, test 4: the momentum given to the particles equals
# the momentum taken from the gas). The restart case (2185 spheres of 2.5 mm in a 1.4 m/s upflow) for 0.01 s
# (100 flow steps of 20 DEM steps):
#   momentumExchange conservative: every flow step after the first logs |P - G_prev|/|G_prev| <= 1e-12, where
#     G is the gas's implicit drag impulse sum Ksl (U - Us) V deltaT and P the drag impulse the particles
#     received over the next sub-cycle (fix drag/dense, summed over the DEM steps); only the first flow step
#     (no K mapped before it) is semi-implicit;
#   momentumExchange semiImplicit: the same log; its mismatch (O(deltaT), reported) must be larger;
#   the same conservative check on 2 ranks (gas and particle cuts crossed), 0.005 s;
#   stability: one 10 um sphere in still air with a 1e-3 s flow step, K dt_flow/m = 18 mu dt/(rho_p d^2) = 1.28
#     > 1, must be integrated semi-implicitly with a log line naming K, m, dt_flow and the ratio.
# Usage: run_momentum_exchange.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_momentum_exchange.sh <bin dir>}
. "$(dirname "$0")/caseEnvironment.sh"
run() { (cd "$1" && "$bin/denseDemFoam" > log.denseDemFoam 2>&1) || { tail -20 "$1/log.denseDemFoam"; echo FAIL; exit 1; }; }
# The mismatch of every flow step (n/a: none), one a line.
mismatches() { grep -o '|P - G_prev|/|G_prev| = [^ ;]*' "$1/log.denseDemFoam" | awk '{ print $NF }'; }

for mode in conservative semiImplicit; do
  cp -r "$here/restartBubbling" "$work/$mode"
  sed -i 's/^endTime         0.02;/endTime         0.01;/' "$work/$mode/system/controlDict"
  echo "momentumExchange    $mode;" >> "$work/$mode/constant/couplingProperties"
  (cd "$work/$mode" && blockMesh > log.blockMesh 2>&1)
  run "$work/$mode"
  grep -q "momentum exchange $mode," "$work/$mode/log.denseDemFoam" || { echo "FAIL: $mode not selected"; exit 1; }
done

status=0
mismatches "$work/conservative" | awk -v limit=1e-12 '
  $1 == "n/a" { na++; next }
  { n++; if ($1 + 0 > max) max = $1 + 0; if ($1 + 0 > limit) bad++ }
  END { printf "conservative: %d flow steps with G_prev, max |P - G_prev|/|G_prev| = %.3e (limit %g), %d without G_prev\n", n, max, limit, na
        if (n != 99 || na != 1 || bad) { print "FAIL: conservative exchange"; exit 1 } }' || status=1
semi=$(grep -c "semi-implicit in this flow step" "$work/conservative/log.denseDemFoam" || true)
first=$(grep -m1 "semi-implicit in this flow step" "$work/conservative/log.denseDemFoam" || true)
echo "conservative: flow steps with semi-implicit particles: $semi (the first, no K mapped before it)"
if [ "$semi" -ne 1 ] || ! echo "$first" | grep -q "2185 of 2185 particles semi-implicit.*no drag coefficients mapped"; then
  echo "FAIL: expected only the first flow step semi-implicit"; status=1
fi
consMax=$(mismatches "$work/conservative" | grep -v n/a | sort -g | tail -1)
mismatches "$work/semiImplicit" | grep -v n/a | sort -g | awk -v cons="$consMax" '
  { a[++n] = $1 + 0 }
  END { printf "semiImplicit: %d flow steps, |P - G_prev|/|G_prev| min %.3e, median %.3e, max %.3e (conservative max %.3e)\n", n, a[1], a[int((n + 1) / 2)], a[n], cons
        if (n != 99 || !(a[int((n + 1) / 2)] > 1e3 * cons)) { print "FAIL: the semi-implicit mismatch is not larger"; exit 1 } }' || status=1

# Parallel (np = 2: the gas cut at y = 0.03 m through the bed, the particles at x = 0.025 m; a particle's DEM
# rank and the gas ranks of its cells differ, and its gathers are partial sums added on its DEM rank),
# 0.005 s, conservative.
cp -r "$work/conservative" "$work/np2"
rm -rf "$work/np2"/0.0* "$work/np2"/log.denseDemFoam
sed -i 's/^endTime         0.01;/endTime         0.005;/' "$work/np2/system/controlDict"
sed -i 's/^region box block/processors 2 1 1\nregion box block/' "$work/np2/constant/liggghts/in.liggghts"
# blockMesh numbers the 10 x 30 cells i + 10 j; rows j >= 6 (y > 0.03 m) go to processor 1.
awk 'BEGIN { print "FoamFile { version 2.0; format ascii; class labelList; object cellDecomposition; }"
             print "300\n("; for (c = 0; c < 300; c++) print (int(c / 10) >= 6 ? 1 : 0); print ")" }' \
  > "$work/np2/constant/cellDecomposition"
printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod manual;\nmanualCoeffs { dataFile "cellDecomposition"; }\n' \
  > "$work/np2/system/decomposeParDict"
(cd "$work/np2" && decomposePar > log.decomposePar 2>&1 \
  && OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1 mpirun -np 2 "$bin/denseDemFoam" -parallel > log.denseDemFoam 2>&1) \
  || { tail -20 "$work/np2/log.denseDemFoam"; echo FAIL; exit 1; }
mismatches "$work/np2" | awk -v limit=1e-12 '
  $1 == "n/a" { na++; next }
  { n++; if ($1 + 0 > max) max = $1 + 0; if ($1 + 0 > limit) bad++ }
  END { printf "conservative, np = 2 (gas cut y, particles cut x): %d flow steps with G_prev, max |P - G_prev|/|G_prev| = %.3e (limit %g)\n", n, max, limit
        if (n != 49 || na != 1 || bad) { print "FAIL: conservative exchange in parallel"; exit 1 } }' || status=1
grep -q "parallel: 2 processors" "$work/np2/log.denseDemFoam" || { echo "FAIL: np = 2 did not run in parallel"; status=1; }

# Stability: 10 um, rho_p 2526, mu 1.8e-5, Stokes K = 3 pi mu d, K dt/m = 18 mu dt/(rho_p d^2).
cp -r "$here/singleParticleSettling" "$work/fine"
sed -i 's/^endTime         0.5;/endTime         0.005;/' "$work/fine/system/controlDict"
sed -i 's/^set atom 1 diameter 1e-4 density 2526/set atom 1 diameter 1e-5 density 2526/' "$work/fine/constant/liggghts/in.liggghts"
echo "momentumExchange    conservative;" >> "$work/fine/constant/couplingProperties"
(cd "$work/fine" && blockMesh > log.blockMesh 2>&1)
run "$work/fine"
expected=$(awk 'BEGIN { printf "%.4f", 18 * 1.8e-5 * 1e-3 / (2526 * 1e-5^2) }')
line=$(grep -m1 "K dt_flow/m >= 1" "$work/fine/log.denseDemFoam" || true)
steps=$(grep -c "1 of 1 particles semi-implicit in this flow step: K dt_flow/m >= 1" "$work/fine/log.denseDemFoam" || true)
ratio=$(echo "$line" | grep -o 'K dt_flow/m = [0-9.e+-]*' | awk '{ print $NF }')
echo "stability: K dt_flow/m = ${ratio:-none} (Stokes $expected), semi-implicit fallback in $steps of 4 flow steps after the first"
echo "  $(echo "$line" | sed 's/^ *//')"
if [ "$steps" -ne 4 ] || ! awk -v r="${ratio:-0}" -v e="$expected" 'BEGIN { exit !(r > 1 && (r - e) / e < 0.01 && (e - r) / e < 0.01) }' \
   || ! echo "$line" | grep -q "K = .* kg/s, m = .* kg, dt_flow = 0.001 s"; then
  echo "FAIL: the stability fallback"; status=1
fi
[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
