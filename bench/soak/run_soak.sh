#!/usr/bin/env bash
# Soak runs of the quick tutorial beds (issue #10 item 5; docs/stability.md "Load"): 10,000 flow steps
# of denseTfmFoam (ch4-bubble-tfm quick bed, injection included), denseMfmFoam (ch2-mfm-binary quick bed)
# and denseDemFoam (the 2185-particle bubbling bed of tests/denseDemFoam/restartBubbling), one after the
# other, RSS sampled every 0.2 s. Not in CI (about 10 CPU-minutes). Results in bench/soak/results/.
#   bench/soak/run_soak.sh [steps]     (default 10000)
#   bench/soak/run_soak.sh dem-settled [steps]
#       denseDemFoam only, from a formed bed: the same case run 0.3 s (3000 flow steps: the particles
#       dropped from the loose lattice have formed a bubbling bed), then the soak resumed from there, so
#       that the per-step cost does not include the bed forming (docs/stability.md)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$root/tools/setup/environment.sh"
mode=all
[ "${1:-}" = dem-settled ] && { mode=dem-settled; shift; }
steps=${1:-10000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
res=$here/results
mkdir -p "$res"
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
