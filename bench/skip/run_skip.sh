#!/usr/bin/env bash
# Issue 9 §2 "Skip what a scene doesn't need": for each skip, the work of a case that triggers it with
# the skip and without it (or, where the skip lives in code this benchmark cannot switch, the nearest
# case that forces the other path), and whether the results are unchanged.
#
#   bench/skip/run_skip.sh            writes bench/skip/results/skip.csv and skip.md, prints the table
#
# Work is counted two ways: instructions (valgrind --tool=callgrind on a shortened run: exact, independent
# of the machine's load; perf's instruction counter is not available on this virtual machine) and CPU
# time (perf stat task-clock of the full run, noisy on a shared machine). Function-level instruction
# counts (callgrind_annotate, inclusive) give the cost of the part a skip concerns.
# Results: the full runs' last time directories compared with bench/skip/compare.py (cmp first).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$root/tools/setup/environment.sh"
here=$root/bench/skip
res=$here/results
work=${SKIP_WORK:-$(mktemp -d /tmp/skip_bench.XXXXXX)}
mkdir -p "$res" "$work"
py() { python3 "$here/compare.py" "$@"; }
# SKIP_REUSE=1 with SKIP_WORK of an earlier run: only the comparisons, CSV and tables again.
reuse=${SKIP_REUSE:-0}
# Others rebuild the tree while this runs: every case runs the same snapshot of the build.
if [ "$reuse" != 1 ]; then
mkdir -p "$work/snap/bin" "$work/snap/lib"
cp -a "$DENSEBED_BUILD/bin/denseDemFoam" "$DENSEBED_BUILD/bin/denseTfmFoam" "$work/snap/bin/"
cp -a "$DENSEBED_BUILD"/lib/*.so "$work/snap/lib/"
export PATH="$work/snap/bin:$PATH" LD_LIBRARY_PATH="$work/snap/lib:$LD_LIBRARY_PATH"
(cd "$work/snap" && md5sum bin/* lib/*) > "$res/build_snapshot.md5"
git -C "$root" rev-parse HEAD > "$res/build_commit.txt"
git -C "$root" status --short >> "$res/build_commit.txt"
fi
export PATH="$work/snap/bin:$PATH" LD_LIBRARY_PATH="$work/snap/lib:$LD_LIBRARY_PATH"
echo "work directory $work"

machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(uname -sr), $(date -u +%Y-%m-%d)"
echo "machine: $machine"

# cpu <case dir> <solver>: full run under perf stat; CPU seconds to $1/cpu.txt
cpu() {
  [ "$reuse" = 1 ] && [ -s "$1/cpu.txt" ] && return
  (cd "$1" && perf stat -x, -e task-clock -o perf.txt "$2" > log 2>&1) || { tail -20 "$1/log"; echo "FAIL: $1"; exit 1; }
  awk -F, '/task-clock/ { printf "%.2f\n", $1/1000 }' "$1/perf.txt" > "$1/cpu.txt"
}
# ir <case dir> <solver> <short endTime>: callgrind on a copy run to the short endTime; total in $1.cg/total
ir() {
  local c=$1.cg
  [ "$reuse" = 1 ] && [ -s "$c/total" ] && return
  rm -rf "$c"; mkdir -p "$c"; cp -r "$1/constant" "$1/system" "$1/0" "$c/"
  sed -i "s/^endTime .*/endTime         $3;/" "$c/system/controlDict"
  (cd "$c" && valgrind --tool=callgrind --callgrind-out-file=cg.out "$2" > log 2> log.vg) || { tail -20 "$c/log"; echo "FAIL: callgrind $c"; exit 1; }
  sed -n 's/^totals: *//p; s/^summary: *//p' "$c/cg.out" | head -1 > "$c/total"
  callgrind_annotate --inclusive=yes --threshold=100 "$c/cg.out" 2> /dev/null > "$c/inclusive.txt" || true
}
# fn <case dir> <pattern>: inclusive instructions of the functions whose name matches (largest match)
fn() { awk -v p="$2" 'index($0, p) { gsub(",", "", $1); if ($1 + 0 > m) m = $1 + 0 } END { print m + 0 }' "$1.cg/inclusive.txt"; }
tot() { cat "$1.cg/total"; }
sec() { cat "$1/cpu.txt"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a > 0) printf "%.3f", b/a; else print "n/a" }'; }
gi() { awk -v a="$1" 'BEGIN { printf "%.3f", a/1e9 }'; }

csv=$res/skip.csv
echo "item,case,part,instructions_with_skip,instructions_without,cpu_s_with,cpu_s_without,speedup_instructions,results" > "$csv"
row() { echo "$1,$2,$3,$4,$5,$6,$7,$(ratio "$4" "$5"),$8" >> "$csv"; }

# ---------------------------------------------------------------------------------------------------
# DEM cases: tests/denseDemFoam/restartBubbling (2185 particles, 10 x 30 cells, 0.02 s = 200 flow steps,
# 4000 DEM steps; writes at 0.01, 0.02). Callgrind runs to 0.005 s (50 flow steps).
dem=$root/tests/denseDemFoam/restartBubbling
mk() { rm -rf "$work/$1"; cp -r "$dem" "$work/$1"; }
mesh() { (cd "$work/$1" && blockMesh > log.blockMesh 2>&1); }
short=0.005

if [ "$reuse" != 1 ]; then
# base: monodisperse, as in the test
mk base; mesh base
# poly: particle 1's diameter 1e-9 relative larger: the Sauter-mean (polydisperse) path of
# cfdDemCoupling::setGasAtParticles runs (it is skipped only when all radii agree to 1e-12).
mk poly; mesh poly
sed -i 's/^set group all diameter 0.0025 density 2526$/&\nset atom 1 diameter 0.0025000000025 density 2526/' "$work/poly/constant/liggghts/in.liggghts"
grep -q "set atom 1 diameter" "$work/poly/constant/liggghts/in.liggghts"
# packed / packedPoly: tests/denseDemFoam/packedBedErgun (2400 fixed spheres, no collisions to amplify
# the perturbation; ascii fields): the same 1e-9 perturbation of particle 1
pk=$root/tests/denseDemFoam/packedBedErgun
for c in packed packedPoly; do rm -rf "$work/$c"; cp -r "$pk" "$work/$c"; mesh $c; done
sed -i 's/^set group all diameter 0.0025 density 2526$/&\nset atom 1 diameter 0.0025000000025 density 2526/' "$work/packedPoly/constant/liggghts/in.liggghts"
grep -q "set atom 1 diameter" "$work/packedPoly/constant/liggghts/in.liggghts"
# freeboard: the same bed in a 0.6 m tall mesh (10 x 120 cells): 3/4 of the cells never see a particle
mk freeboard
sed -i 's/(0.05 0.15 0) (0 0.15 0)/(0.05 0.6 0) (0 0.6 0)/; s/(0.05 0.15 0.015) (0 0.15 0.015)/(0.05 0.6 0.015) (0 0.6 0.015)/; s/(10 30 1)/(10 120 1)/' "$work/freeboard/system/blockMeshDict"
mesh freeboard
# writeAll: output every flow step instead of every 100 (what the write-time test in
# cfdDemCoupling::write and runTime.write() skip)
mk writeAll; mesh writeAll
sed -i 's/^writeInterval .*/writeInterval   1;/' "$work/writeAll/system/controlDict"

# wallsAll: fix wall/pseudo2d tests every particle every step ('nearWallList no', the code before the
# near-wall list)
mk wallsAll; mesh wallsAll
sed -i 's/friction 0.1$/friction 0.1 nearWallList no/' "$work/wallsAll/constant/liggghts/in.liggghts"
[ "$(grep -c 'nearWallList no' "$work/wallsAll/constant/liggghts/in.liggghts")" = 3 ]

fi
for c in base poly freeboard writeAll wallsAll; do
  echo "== $c"; cpu "$work/$c" denseDemFoam; ir "$work/$c" denseDemFoam $short
done
for c in packed packedPoly; do
  echo "== $c"; cpu "$work/$c" denseDemFoam; ir "$work/$c" denseDemFoam 0.01
done

W=$work
mapfns() { echo $(( $(fn "$1" "cfdDemCoupling::mapParticles") + $(fn "$1" "cfdDemCoupling::setGasAtParticles") )); }
# 1. monodisperse skips the Sauter mean
row "1 monodisperse skips Sauter mean" restartBubbling "whole run" "$(tot $W/base)" "$(tot $W/poly)" "$(sec $W/base)" "$(sec $W/poly)" \
    "$(py dump $W/base/0.02/particles.dump $W/poly/0.02/particles.dump) (poly run has one radius +1e-9 rel.)"
row "1 monodisperse skips Sauter mean" packedBedErgun "whole run" "$(tot $W/packed)" "$(tot $W/packedPoly)" "$(sec $W/packed)" "$(sec $W/packedPoly)" \
    "$(py dirs $W/packed/0.04 $W/packedPoly/0.04) (poly run has one radius +1e-9 rel.)"
row "1 monodisperse skips Sauter mean" packedBedErgun "setGasAtParticles" "$(fn $W/packed cfdDemCoupling::setGasAtParticles)" \
    "$(fn $W/packedPoly cfdDemCoupling::setGasAtParticles)" "" "" "same"
row "1 monodisperse skips Sauter mean" restartBubbling "setGasAtParticles" "$(fn $W/base cfdDemCoupling::setGasAtParticles)" \
    "$(fn $W/poly cfdDemCoupling::setGasAtParticles)" "" "" "same"
# 2. empty cells: mapping cost with 300 cells vs 1200 cells (900 empty)
row "2 empty cells skip the mapping" "restartBubbling 300 cells (with) vs +0.45 m empty freeboard 1200 cells (without)" "mapParticles+setGasAtParticles" \
    "$(mapfns $W/base)" "$(mapfns $W/freeboard)" "" "" "n/a (different mesh)"
row "2 empty cells skip the mapping" "restartBubbling 300 cells (with) vs +0.45 m empty freeboard 1200 cells (without)" "ParticleCellMap::update" \
    "$(fn $W/base ParticleCellMap::update)" "$(fn $W/freeboard ParticleCellMap::update)" "" "" "n/a (different mesh)"
row "2 empty cells skip the mapping" "restartBubbling 300 cells (with) vs +0.45 m empty freeboard 1200 cells (without)" "limitSolidsFraction" \
    "$(fn $W/base limitSolidsFraction)" "$(fn $W/freeboard limitSolidsFraction)" "" "" "n/a (different mesh)"
# 3. wall contacts: fix wall/pseudo2d with its near-wall list (default) vs every particle every step
row "3 wall contacts only near walls" restartBubbling "whole run" "$(tot $W/base)" "$(tot $W/wallsAll)" \
    "$(sec $W/base)" "$(sec $W/wallsAll)" "$(py dirs $W/base/0.02 $W/wallsAll/0.02)"
row "3 wall contacts only near walls" restartBubbling "FixWallPseudo2d::applyWalls (3 fixes)" "$(fn $W/base FixWallPseudo2d::applyWalls)" \
    "$(fn $W/wallsAll FixWallPseudo2d::applyWalls)" "" "" "same"
# 5. output only when due
row "5 output only when due" restartBubbling "whole run (write every 100 vs every step)" "$(tot $W/base)" "$(tot $W/writeAll)" \
    "$(sec $W/base)" "$(sec $W/writeAll)" "$(py dirs $W/base/0.02 $W/writeAll/0.02)"
row "5 output only when due" restartBubbling "cfdDemCoupling::write" "$(fn $W/base cfdDemCoupling::write)" \
    "$(fn $W/writeAll cfdDemCoupling::write)" "" "" "same"

# ---------------------------------------------------------------------------------------------------
# 4. closures selected once: fix drag/dense's drag law as a function pointer, vs looked up by name per
# particle (bench/skip/dragSelection.cpp: the same per-particle evaluation over 2185 particles x 4000 steps).
if [ "$reuse" != 1 ]; then
g++ -O3 -DNDEBUG -std=c++17 -I"$root/coupling/closures/include" "$here/dragSelection.cpp" -L"$work/snap/lib" \
    -ldenseClosures -Wl,-rpath,"$work/snap/lib" -o "$work/dragSelection"
for m in once perParticle; do
  mkdir -p "$work/drag_$m"
  (cd "$work/drag_$m" && perf stat -x, -e task-clock -o perf.txt "$work/dragSelection" $m ErgunWenYu 2185 4000 > out.txt 2>&1)
  awk -F, '/task-clock/ { printf "%.2f\n", $1/1000 }' "$work/drag_$m/perf.txt" > "$work/drag_$m/cpu.txt"
  mkdir -p "$work/drag_$m.cg"
  (cd "$work/drag_$m.cg" && valgrind --tool=callgrind --callgrind-out-file=cg.out "$work/dragSelection" $m ErgunWenYu 2185 200 > out.txt 2> log.vg)
  sed -n 's/^totals: *//p; s/^summary: *//p' "$work/drag_$m.cg/cg.out" | head -1 > "$work/drag_$m.cg/total"
done
fi
same=$(cmp -s "$work/drag_once/out.txt" "$work/drag_perParticle/out.txt" && echo "bitwise (checksum of K)" || echo "DIFFER")
row "4 closures selected outside the loop" "fix drag/dense loop (2185 particles; Ir 200 steps; CPU 4000 steps)" \
    "drag evaluation" "$(tot $W/drag_once)" "$(tot $W/drag_perParticle)" "$(sec $W/drag_once)" "$(sec $W/drag_perParticle)" "$same"

# ---------------------------------------------------------------------------------------------------
# 6. TFM with an algebraic theta: no theta transport equation, no conductivity closure
# (tests/denseTfmFoam/injection: 15 x 60 cells, orifice jet into a bed). benchmarkDisableSkips yes
# (tfmProperties, benchmarking only) assembles and solves the theta equation and evaluates kappa_s,
# then discards them.
tfm=$root/tests/denseTfmFoam/injection
tend=0.15
if [ "$reuse" != 1 ]; then
for c in tfm tfmNoSkip; do
  rm -rf "$work/$c"; cp -r "$tfm" "$work/$c"
  sed -i "s/^endTime .*/endTime         $tend;/" "$work/$c/system/controlDict"
  (cd "$work/$c" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1)
done
echo "benchmarkDisableSkips yes;" >> "$work/tfmNoSkip/constant/tfmProperties"
fi
for c in tfm tfmNoSkip; do
  echo "== $c"; cpu "$work/$c" denseTfmFoam
  # the callgrind copy needs the setFields result: run it from the case's 0 (already set)
  ir "$work/$c" denseTfmFoam 0.03
done
grep -q "benchmarkDisableSkips yes" "$work/tfmNoSkip/log"
row "6 algebraic theta: no transport equation" "injection TFM ($tend s)" "whole run" "$(tot $W/tfm)" "$(tot $W/tfmNoSkip)" \
    "$(sec $W/tfm)" "$(sec $W/tfmNoSkip)" "$(py dirs $W/tfm/$tend $W/tfmNoSkip/$tend)"
row "4/6 conductivity closure not evaluated" "injection TFM" "conductivity closure (per cell)" "$(fn $W/tfm 'Conductivity(denseBed::closures::kineticTheory::GranularState')" \
    "$(fn $W/tfmNoSkip 'Conductivity(denseBed::closures::kineticTheory::GranularState')" "" "" "same"

# ---------------------------------------------------------------------------------------------------
python3 "$here/write_md.py" "$csv" "$res/skip.md" "$machine"
