#!/usr/bin/env bash
# Soak runs of the quick tutorial beds (issue #10 item 5; docs/stability.md "Load"): 10,000 flow steps
# of denseTfmFoam (ch4-bubble-tfm quick bed, injection included), denseMfmFoam (ch2-mfm-binary quick bed)
# and denseDemFoam (the 2185-particle bubbling bed of tests/denseDemFoam/restartBubbling), one after the
# other, RSS sampled every 0.2 s. Not in CI (about 10 CPU-minutes). Results in bench/soak/results/.
#   bench/soak/run_soak.sh [steps]     (default 10000)
#   bench/soak/run_soak.sh dem-tutorial [steps]
#       denseDemFoam only, on the ch5-segregation-dem quick bed (1,100 + 401 particles of 2.5/3.5 mm,
#       BeetstraPolydisperse, 2.57 m/s, flow step 2e-4 s: 10,000 steps = 2 s of a slugging bed)
#   bench/soak/run_soak.sh dem-settled [steps]
#       denseDemFoam only, from a formed bed: the same case run 0.3 s (3000 flow steps: the particles
#       dropped from the loose lattice have formed a bubbling bed), then the soak resumed from there, so
#       that the per-step cost does not include the bed forming (docs/stability.md)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/setup/environment.sh"
mode=all
case "${1:-}" in dem-settled|dem-tutorial) mode=$1; shift ;; esac
steps=${1:-10000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
res=$here/results
mkdir -p "$res"
if [ "$mode" = dem-tutorial ]; then
  # the quick variant's bed, contact and steps of tutorials/ch5-segregation-dem/Allrun
  python3 "$root/tutorials/ch2-equipartition/makeCase.py" "$work/dem" --diameters 2.5e-3,3.5e-3 --fractions 0.5,0.5 \
      --U 2.57 --drag BeetstraPolydisperse --width 0.05 --h0 0.04 --column 0.3 --cells 5,30 \
      --kn 300 --dem-dt 3.333333333e-5 --flow-dt 2e-4 --end 2 --dump 2 > /dev/null
  (cd "$work/dem" && blockMesh > /dev/null)
  python3 "$here/soak.py" "$DENSEBED_BUILD/bin/denseDemFoam" "$work/dem" "$steps" 2e-4 \
      "$res/rss_denseDemFoam_ch5quick.csv" | tee "$res/soak_dem_ch5quick.txt"
  exit 0
fi
if [ "$mode" = dem-settled ]; then
  cp -r "$root/tests/denseDemFoam/restartBubbling" "$work/dem"
  cd "$work/dem"
  blockMesh > /dev/null
  sed -i 's/^endTime .*/endTime 0.3;/; s/^writeInterval .*/writeInterval 3000;/' system/controlDict
  echo "dem-settled: forming the bed, 0 -> 0.3 s ($(date -u +%FT%TZ))"
  denseDemFoam > log.formBed 2>&1 || { tail -20 log.formBed; exit 1; }
  grep -q "^End" log.formBed && [ -f 0.3/liggghts.restart ] || { echo "no 0.3/liggghts.restart"; exit 1; }
  python3 "$here/soak.py" "$DENSEBED_BUILD/bin/denseDemFoam" "$work/dem" "$steps" 1e-4 \
      "$res/rss_denseDemFoam_settled.csv" 0.3 | tee "$res/soak_dem_settled.txt"
  exit 0
fi
: > "$res/soak.txt"

python3 "$root/tutorials/ch4-bubble-tfm/makeCase.py" "$work/tfm" --velocity 10 --nx 30 --ny 85 > /dev/null
(cd "$work/tfm" && blockMesh > /dev/null && setFields > /dev/null)
python3 "$here/soak.py" "$DENSEBED_BUILD/bin/denseTfmFoam" "$work/tfm" "$steps" 5e-5 "$res/rss_denseTfmFoam.csv" | tee -a "$res/soak.txt"

python3 "$root/tutorials/ch2-mfm-binary/makeCase.py" "$work/mfm" --nx 15 --ny 40 > /dev/null
(cd "$work/mfm" && blockMesh > /dev/null && setFields > /dev/null)
python3 "$here/soak.py" "$DENSEBED_BUILD/bin/denseMfmFoam" "$work/mfm" "$steps" 1e-4 "$res/rss_denseMfmFoam.csv" | tee -a "$res/soak.txt"

cp -r "$root/tests/denseDemFoam/restartBubbling" "$work/dem"
(cd "$work/dem" && blockMesh > /dev/null)
python3 "$here/soak.py" "$DENSEBED_BUILD/bin/denseDemFoam" "$work/dem" "$steps" 1e-4 "$res/rss_denseDemFoam.csv" | tee -a "$res/soak.txt"
