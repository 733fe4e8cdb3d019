#!/usr/bin/env bash
# Issue 5 "Peer comparison": Debian's twoPhaseEulerFoam tutorial laminar/fluidisedBed (kinetic theory,
# denseBed closures from libdenseFoamModels) against denseTfmFoam on the same case
# (docs/benchmarks.md, "denseTfmFoam against twoPhaseEulerFoam (issue 5 peer comparison)").
#
#   bench/tfm/run_peer_comparison.sh compare [endTime=2] [from=0.5] [factor=1]
#       both solvers, fixed dt = factor x 2e-4 s (the tutorial's), one after the other; fields every
#       0.01 s; time averages over [from, endTime]; writes bench/tfm/results/peer_comparison.{csv,png}
#       and peer_series_{tpef,tfm}.csv (factor 1), or the same names with _x<factor> appended
#   bench/tfm/run_peer_comparison.sh compare-nouter1 [endTime=2] [from=0.5]
#       twoPhaseEulerFoam again with PIMPLE nOuterCorrectors 1 (tutorial: 3), against the denseTfmFoam
#       run of "compare" (run that first); writes peer_comparison_nOuter1.{csv,png} if it runs through
#       (measured: it does not; SIGFPE at t = 0.0092 s, reported and exit 1)
#   bench/tfm/run_peer_comparison.sh long [endTime=2] [factors="2 10"]
#       denseTfmFoam alone at factor x 2e-4 s for endTime, then the bounded-or-not table of every
#       "compare" run and these: bench/tfm/results/dt_long.csv
#   bench/tfm/run_peer_comparison.sh sweep [endTime=0.4] [factors="1 2 5"]
#       both solvers at factor x 2e-4 s, fixed dt, fields every 0.02 s; bounded or not;
#       writes bench/tfm/results/dt_sweep.csv with every sweep case present in bench/tfm/run/ (so
#       "sweep 0.4 '20 50'" after "sweep 0.4 '1 2 5 10'" extends the table)
#
# Cases and logs go to bench/tfm/run/ (git-ignored). One solver process at a time. Each sweep run is
# stopped after SWEEP_TIMEOUT s (default 900) of wall time, which counts as "not finished".
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
source "$root/tools/setup/environment.sh"
export PYTHONDONTWRITEBYTECODE=1
py=/usr/bin/python3                       # matplotlib is Debian's
lib=$DENSEBED_BUILD/lib/libdenseFoamModels.so
[ -x "$DENSEBED_BUILD/bin/denseTfmFoam" ] || { echo "no $DENSEBED_BUILD/bin/denseTfmFoam (build first)"; exit 1; }
[ -f "$lib" ] || { echo "no $lib (build first)"; exit 1; }
run=$here/run results=$here/results
mkdir -p "$run" "$results"
DT0=2e-4

# run_one <solver tpef|tfm> <case> <timeout s>: runs the solver in <case>, writes <case>/rc and <case>/wall
run_one() {
  local solver=$1 case=$2 limit=$3 exe
  case $solver in tpef) exe=/usr/bin/twoPhaseEulerFoam ;; tfm) exe=$DENSEBED_BUILD/bin/denseTfmFoam ;; esac
  local log=$case/log.$(basename "$exe")
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  (cd "$case" && timeout "$limit" "$exe" > "$log" 2>&1) || rc=$?
  t1=$(date +%s.%N)
  echo "$rc" > "$case/rc"
  "$py" -c "print(f'{$t1 - $t0:.2f}')" > "$case/wall"
  echo "  $(basename "$exe") in $(basename "$case"): exit $rc, wall $(cat "$case/wall") s, $(grep ExecutionTime "$log" | tail -1)"
}

make_case() {  # make_case <solver> <case> <dt> <endTime> <write> [more make_peer_cases.py options]
  "$py" "$here/make_peer_cases.py" "$1" "$2" --lib "$lib" --dt "$3" --endTime "$4" --write "$5" "${@:6}" > /dev/null
}

mode=${1:-compare}
case $mode in
  compare)
    endTime=${2:-2} from=${3:-0.5} factor=${4:-1}
    dt=$("$py" -c "print(f'{$factor*$DT0:g}')")
    sfx="" tag=""
    [ "$factor" = 1 ] || { sfx="-x$factor"; tag="_x$factor"; }
    echo "peer comparison: dt $dt s fixed, endTime $endTime s, averages over [$from, $endTime] s ($(nproc) cores, $(date -u +%FT%TZ))"
    for solver in tfm tpef; do
      make_case $solver "$run/compare-$solver$sfx" "$dt" "$endTime" 0.01
      run_one $solver "$run/compare-$solver$sfx" 36000
    done
    "$py" "$here/analyse_peer.py" compare "$run/compare-tpef$sfx" "$run/compare-tfm$sfx" "$results" \
      --from "$from" --to "$endTime" --tag "$tag"
    ;;
  compare-nouter1)
    endTime=${2:-2} from=${3:-0.5}
    [ -f "$run/compare-tfm/rc" ] || { echo "run '$0 compare' first"; exit 1; }
    echo "twoPhaseEulerFoam with nOuterCorrectors 1: dt $DT0 s, endTime $endTime s ($(date -u +%FT%TZ))"
    make_case tpef "$run/compare-tpef-nOuter1" $DT0 "$endTime" 0.01 --nOuter 1
    run_one tpef "$run/compare-tpef-nOuter1" 36000
    [ "$(cat "$run/compare-tpef-nOuter1/rc")" = 0 ] || {
      echo "twoPhaseEulerFoam with nOuterCorrectors 1 failed: $(grep '^Time = ' "$run/compare-tpef-nOuter1/log.twoPhaseEulerFoam" | tail -1);"
      grep 'Min(alpha' "$run/compare-tpef-nOuter1/log.twoPhaseEulerFoam" | tail -1; exit 1; }
    "$py" "$here/analyse_peer.py" compare "$run/compare-tpef-nOuter1" "$run/compare-tfm" "$results" \
      --from "$from" --to "$endTime" --tag _nOuter1
    ;;
  long)
    # The sweep's bounded-or-not over the comparison's length: both solvers' runs of "compare" (any
    # factor) plus denseTfmFoam alone at the given factors, fields every 0.01 s.
    endTime=${2:-2} factors=${3:-"2 10"}
    echo "long runs: denseTfmFoam at factors $factors of $DT0 s, endTime $endTime s ($(date -u +%FT%TZ))"
    for f in $factors; do
      dt=$("$py" -c "print(f'{$f*$DT0:g}')")
      make_case tfm "$run/long-tfm-x$f" "$dt" "$endTime" 0.01
      run_one tfm "$run/long-tfm-x$f" 36000
    done
    runs=()
    for c in "$run"/compare-tpef "$run"/compare-tfm "$run"/compare-tpef-x* "$run"/compare-tfm-x* "$run"/long-tfm-x*; do
      [ -f "$c/rc" ] || continue
      b=$(basename "$c"); solver=${b#*-}; solver=${solver%%-*}; f=1
      case $b in *-x*) f=${b##*-x} ;; esac
      runs+=("$solver:$f:$("$py" -c "print(f'{$f*$DT0:g}')")=$c")
    done
    "$py" "$here/analyse_peer.py" sweep "$results" "${runs[@]}" --out dt_long.csv
    ;;
  sweep)
    endTime=${2:-0.4} factors=${3:-"1 2 5"}
    echo "dt sweep: factors $factors of $DT0 s, endTime $endTime s ($(date -u +%FT%TZ))"
    runs=()
    for f in $factors; do
      dt=$("$py" -c "print(f'{$f*$DT0:g}')")
      for solver in tpef tfm; do
        c=$run/sweep-$solver-x$f
        make_case $solver "$c" "$dt" "$endTime" 0.02
        run_one $solver "$c" "${SWEEP_TIMEOUT:-900}"
        runs+=("$solver:$f:$dt=$c")
      done
    done
    # Every sweep case in run/ (earlier factors too), so that the sweep can be extended run by run.
    runs=()
    for c in "$run"/sweep-*-x*; do
      [ -f "$c/rc" ] || continue
      b=$(basename "$c"); solver=${b#sweep-}; solver=${solver%-x*}; f=${b##*-x}
      runs+=("$solver:$f:$("$py" -c "print(f'{$f*$DT0:g}')")=$c")
    done
    "$py" "$here/analyse_peer.py" sweep "$results" "${runs[@]}"
    ;;
  *) echo "usage: $0 compare [endTime] [from] [factor] | long [endTime] [\"factors\"] | compare-nouter1 [endTime] [from] | sweep [endTime] [\"factors\"]"; exit 2 ;;
esac
