#!/usr/bin/env bash
# denseMfmFoam cost per flow step against the number of species N = 1, 2, 3 (issue 6 "Benchmark"): the
# ch2-mfm-binary bed (tutorials/ch2-mfm-binary/makeCase.py) on one grid, fixed time step 1e-4 s, the same
# total solids and bed height; N = 1 glass 2 mm, N = 2 1.5/2.5 mm 25/75, N = 3 1.5/2.0/2.5 mm 25/37.5/37.5.
# Each run: 100 warm-up steps, then the wall time of the next STEPS steps from the solver's ExecutionTime.
# Usage: run_species_scaling.sh <build/bin> [nx ny] [steps]   (serial, one core; run on a quiet machine)
set -euo pipefail
bin=${1:?usage: run_species_scaling.sh <bin dir> [nx ny] [steps]}
nx=${2:-45}; ny=${3:-120}; steps=${4:-300}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../tools/setup/environment.sh"
export PATH="$bin:$PATH"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
make="$here/../../tutorials/ch2-mfm-binary/makeCase.py"
end=$(awk -v s="$steps" 'BEGIN { printf "%.6g", (100 + s) * 1e-4 }')
echo "denseMfmFoam, ${nx} x ${ny} cells, fixed dt 1e-4 s, ${steps} timed steps after 100 warm-up; $(nproc) cores, $(date -u +%F)"
printf "%-3s %-28s %12s %10s\n" N species "s per step" "ratio"
base=""
for spec in "1 glass:2e-3 1.0" "2 small:1.5e-3,large:2.5e-3 0.25" "3 small:1.5e-3,medium:2.0e-3,large:2.5e-3 0.25"; do
    set -- $spec
    case=$work/N$1
    python3 "$make" "$case" --nx "$nx" --ny "$ny" --species "$2" --small "$3" --endTime "$end" --write 1 > /dev/null
    sed -i 's/^adjustTimeStep .*/adjustTimeStep  no;/; s/^deltaT .*/deltaT          1e-4;/' "$case/system/controlDict"
    (cd "$case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 && denseMfmFoam > log 2>&1)
    per=$(awk -v w=100 '/^ExecutionTime/ { n++; t[n] = $3 } END { printf "%.6g", (t[n] - t[w]) / (n - w) }' "$case/log")
    [ -n "$base" ] || base=$per
    printf "%-3s %-28s %12s %10.2f\n" "$1" "$2" "$per" "$(awk -v a="$per" -v b="$base" 'BEGIN { print a / b }')"
done
