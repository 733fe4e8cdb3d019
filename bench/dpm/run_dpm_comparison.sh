#!/usr/bin/env bash
# DPMFoam (OpenFOAM v1912 Goldschmidt tutorial) against denseDemFoam on the same bed (bench/dpm/README.md).
#   bench/dpm/run_dpm_comparison.sh [--time T] [--dem-long T2] [--dem-only] [--analyse-only] [--no-dt-check]
# 1. run/settle: the tutorial's 24,750-parcel lattice settled under gravity by LIGGGHTS alone (Hertz
#    law with the tutorial's E, nu, e, mu; no gas): the common packed start of both solvers.
# 2. run/dpm: the Debian tutorial (mesh, gas, drag, collision model, deltaT unchanged), parcels injected
#    at the settled positions, run to T; inlet pressure every 5 steps, parcel positions every 1 ms.
# 3. run/dem: the same bed in denseDemFoam (make_cases.py), run to T; then run/dem_dt2e-5, the same at
#    DPMFoam's flow step (skipped with --no-dt-check); then run/dem_long, denseDemFoam alone to T2 (default
#    0.5 s, 0 skips it): how its bed develops past the short common window; and run/dem_lattice, denseDemFoam
#    from the tutorial's own lattice start to T2 (the tutorial's protocol, for a later long DPMFoam run).
# 4. analyse.py: results/dpm_comparison.csv, results/series_*.csv, results/dpm_comparison.png.
# Serial, one solver at a time. Default T = 0.02 s: DPMFoam costs ~0.9 CPU-s per 2e-5 s step here
# (~15 CPU-minutes for 0.02 s; ~12 CPU-hours per simulated second).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../tools/setup/environment.sh" >/dev/null
run=$here/run
res=$here/results
T=0.02; T2=0.5; demOnly=0; analyseOnly=0; dtCheck=1
while [ $# -gt 0 ]; do
    case $1 in
        --time) T=$2; shift ;;
        --dem-long) T2=$2; shift ;;
        --dem-only) demOnly=1 ;;
        --analyse-only) analyseOnly=1 ;;
        --no-dt-check) dtCheck=0 ;;
        -h|--help) sed -n 2,14p "$0"; exit 0 ;;
        *) echo "run_dpm_comparison.sh: unknown option '$1'" >&2; exit 2 ;;
    esac
    shift
done
py=/usr/bin/python3
mkdir -p "$run" "$res"
timed() {   # timed <log> <cmd...>: run, with /usr/bin/time -v appended to <log>.time
    local log=$1; shift
    /usr/bin/time -v -o "$log.time" "$@" > "$log" 2>&1
}
if [ $analyseOnly = 0 ]; then
    echo "denseDemFoam binary: $(ls -l --time-style=full-iso "$(command -v denseDemFoam)")" | tee "$run/binary.txt"
    uptime | tee "$run/uptime_start.txt"
    if [ ! -f "$run/settle/settled.dump" ]; then
        $py "$here/make_cases.py" settle "$run"
        (cd "$run/settle" && timed log.settle liggghts -in in.settle)
    fi
    if [ $demOnly = 0 ]; then
        $py "$here/make_cases.py" dpm "$run" "$T"
        (cd "$run/dpm" && blockMesh > log.blockMesh 2>&1 && timed log.DPMFoam DPMFoam)
    fi
    $py "$here/make_cases.py" dem "$run" "$T"
    (cd "$run/dem" && blockMesh > log.blockMesh 2>&1 && timed log.denseDemFoam denseDemFoam)
    if [ $dtCheck = 1 ]; then
        $py "$here/make_cases.py" dem "$run" "$T" --flow-step 2e-5 --name dem_dt2e-5
        (cd "$run/dem_dt2e-5" && blockMesh > log.blockMesh 2>&1 && timed log.denseDemFoam denseDemFoam)
    fi
    if [ "$T2" != 0 ]; then
        $py "$here/make_cases.py" dem "$run" "$T2" --name dem_long
        # the plug blown against the top can push a particle through the x walls' 50 um margin (README):
        # a stop there is reported, and the run is analysed up to it
        (cd "$run/dem_long" && blockMesh > log.blockMesh 2>&1 && timed log.denseDemFoam denseDemFoam) ||
            echo "run_dpm_comparison.sh: dem_long stopped early (run/dem_long/log.denseDemFoam); analysed up to there"
        $py "$here/make_cases.py" dem "$run" "$T2" --name dem_lattice --start lattice
        (cd "$run/dem_lattice" && blockMesh > log.blockMesh 2>&1 && timed log.denseDemFoam denseDemFoam) ||
            echo "run_dpm_comparison.sh: dem_lattice stopped early (run/dem_lattice/log.denseDemFoam)"
    fi
    uptime | tee "$run/uptime_end.txt"
    echo "denseDemFoam binary: $(ls -l --time-style=full-iso "$(command -v denseDemFoam)")" | tee -a "$run/binary.txt"
fi
$py "$here/analyse.py" "$run" "$res"
