#!/usr/bin/env bash
# Output integrity (issue #10 "Reliability", part 4): denseDemFoam is killed with SIGKILL while it writes
# its output, and every time directory it leaves must still be usable.
#
# The case is tests/denseDemFoam/restartBubbling (2185 particles, binary fields) writing every flow step.
# Each trial kills the run at another moment:
#   tmp       the moment a DEM file is being written (a ".tmp.*" file exists: DemBridge writes
#             liggghts.restart and particles.dump to ".tmp.<name>" and renames them when complete);
#             tmp:<name> waits for that file (tmp:liggghts.restart, tmp:particles.dump)
#   dir       the moment a new time directory appears (OpenFOAM writing its fields)
#   delay:ms  a fixed delay after a time directory appears
# After each kill:
#   - every time directory but the latest: alpha and p read by `denseBed analyse bubbles`, every field
#     file (alpha p U phi Us Ksl) complete up to OpenFOAM's closing line, particles.dump by `denseBed analyse heights` (2185 particles), liggghts.restart by
#     LIGGGHTS read_restart (denseLiggghts, 2185 atoms);
#   - the latest: liggghts.restart and particles.dump either absent or complete (as above); its
#     OpenFOAM fields are only reported (OpenFOAM v1912 writes them in place);
#   - denseDemFoam resumes from the last complete directory and runs two more steps.
# A self-check first: truncated copies of a restart and a dump must be found unreadable by the same checks
# (so the checks can fail). PASS needs every check of every trial, and at least one trial that was killed
# while a DEM file was being written.
# Usage: run_kill_during_write.sh <build/bin> [trials, default
#        "tmp:liggghts.restart tmp:liggghts.restart tmp:particles.dump dir delay:5 delay:20"]
set -uo pipefail
bin=$(cd "${1:?usage: run_kill_during_write.sh <bin dir> [trials]}" && pwd)
trials=${2:-"tmp:liggghts.restart tmp:liggghts.restart tmp:particles.dump dir delay:5 delay:20"}
. "$(dirname "$0")/../denseDemFoam/caseEnvironment.sh"   # $here = tests/denseDemFoam, $work, env
export PATH="$bin:$PATH"
shopt -s nullglob
N=2185
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

# read_restart <file>: LIGGGHTS read_restart in a denseLiggghts run (one file per run: 'clear' would also
# drop denseBed's registered styles); prints "restart <file> atoms <n>", exit status non-zero if unreadable.
read_restart() {
  local script="$work/read_restart.in"
  printf '%s\n' "atom_modify map array" "newton off" "communicate single vel yes" 'read_restart ${f}' \
    "variable n equal atoms" 'print "restart ${f} atoms ${n}"' > "$script"
  timeout 60 denseLiggghts -in "$script" -var f "$1" -log none -echo none 2>&1
}
# restart_ok <file>: read, with N atoms.
restart_ok() { read_restart "$1" | grep -q "^restart $1 atoms $N\$"; }
# dump_ok <file>: read by denseBed analyse heights, one snapshot of N particles.
dump_ok() { timeout 30 denseBed analyse heights "$1" --csv 2> /dev/null | awk -F, -v n=$N 'NR == 2 && $2 == n { ok = 1 } END { exit !ok }'; }
# fields_ok <case> <time>: alpha and p read whole by denseBed (binary lists: counts, data, closing
# brackets), and every field file ends with the closing line OpenFOAM writes last ("// *** //").
fields_ok() {
  timeout 30 denseBed analyse bubbles "$1/$2/alpha" --mesh "$1/constant/polyMesh" --axes x,y --p p > /dev/null 2>&1 || return 1
  local f
  for f in alpha p U phi Us Ksl; do
    [ -f "$1/$2/$f" ] && tail -c 200 "$1/$2/$f" | grep -aq '^// \*\*\**\* //' || return 1
  done
}

# ---- the case: write every flow step ----
base="$work/base"
cp -r "$here/restartBubbling" "$base"
sed -i 's/^writeInterval .*/writeInterval   1;/; s/^endTime .*/endTime         0.02;/' "$base/system/controlDict"
(cd "$base" && blockMesh > log.blockMesh 2>&1) || { echo "FAIL: blockMesh"; exit 1; }

# ---- self-check of the checks: complete files pass, truncated ones fail ----
ref="$work/reference"
cp -r "$base" "$ref"
sed -i 's/^endTime .*/endTime         0.0002;/' "$ref/system/controlDict"
(cd "$ref" && denseDemFoam > log 2>&1) || { echo "FAIL: the reference run"; tail -5 "$ref/log"; exit 1; }
r="$ref/0.0002"
restart_ok "$r/liggghts.restart" || fail "self-check: a complete liggghts.restart is not read"
dump_ok "$r/particles.dump" || fail "self-check: a complete particles.dump is not read"
fields_ok "$ref" 0.0002 || fail "self-check: complete fields are not read"
# (LIGGGHTS' read_restart does not notice a cut in the last ~100 bytes, the end of the last atom: it
# reads 2185 atoms, the last with garbage. That is why a partial file must never carry the final name.)
for cut in 100 300000 $(( $(stat -c %s "$r/liggghts.restart") - 1000 )); do
  head -c "$cut" "$r/liggghts.restart" > "$work/cut.restart"
  restart_ok "$work/cut.restart" && fail "self-check: liggghts.restart cut at $cut bytes passes the check"
done
for cut in 1000 $(( $(stat -c %s "$r/particles.dump") - 3 )); do
  head -c "$cut" "$r/particles.dump" > "$work/cut.dump"
  dump_ok "$work/cut.dump" && fail "self-check: particles.dump cut at $cut bytes passes the check"
done
mkdir -p "$ref/9"; cp "$r"/* "$ref/9/" 2> /dev/null
head -c 2000 "$r/U" > "$ref/9/U"
fields_ok "$ref" 9 && fail "self-check: a truncated U passes the check"
[ "$failures" -eq 0 ] && echo "self-check: complete restart, dump and fields read; truncated ones rejected"

# ---- the trials ----
hits=0
k=0
# run_trial <trial>: one kill and its checks (the loop body; `return` ends a trial).
run_trial() {
  local trial=$1
  k=$((k + 1))
  case="$work/trial$k"
  cp -r "$base" "$case"
  wantDirs=$((3 + k % 4))   # complete time directories before the kill is armed
  (cd "$case" && exec denseDemFoam > log 2>&1) &
  pid=$!
  # Armed once wantDirs time directories beyond 0 exist.
  while kill -0 "$pid" 2> /dev/null; do
    dirs=("$case"/0.0*); n=${#dirs[@]}
    [ "$n" -ge "$wantDirs" ] && break
    sleep 0.005
  done
  killedAt=""
  case "$trial" in
    tmp*)
      pattern=".tmp.*"; [ "$trial" != tmp ] && pattern=".tmp.${trial#tmp:}"
      while kill -0 "$pid" 2> /dev/null; do
        if compgen -G "$case/*/$pattern" > /dev/null; then kill -9 "$pid"; killedAt=$trial; break; fi
      done ;;
    dir)
      while kill -0 "$pid" 2> /dev/null; do
        dirs=("$case"/0.0*)
        if [ "${#dirs[@]}" -gt "$n" ]; then kill -9 "$pid"; killedAt=dir; break; fi
      done ;;
    delay:*)
      sleep "$(awk -v ms="${trial#delay:}" 'BEGIN { print ms / 1000 }')"
      kill -9 "$pid" 2> /dev/null && killedAt=delay ;;
  esac
  wait "$pid" 2> /dev/null; rc=$?
  if [ -z "$killedAt" ]; then fail "trial $k ($trial): the run ended (exit $rc) before the kill"; return; fi
  [ "$rc" -eq 137 ] || fail "trial $k ($trial): exit $rc, expected 137 (SIGKILL)"
  times=$(cd "$case" && ls -d 0.0* 2> /dev/null | sort -g)
  latest=$(echo "$times" | tail -1)
  earlier=$(echo "$times" | sed '$d')
  tmpLeft=$(cd "$case" && ls -a "$latest" | grep '^\.tmp\.' | tr '\n' ' ')
  [ -n "$tmpLeft" ] && hits=$((hits + 1))
  bad=0
  # Earlier directories: everything readable.
  for t in $earlier; do
    fields_ok "$case" "$t" || { fail "trial $k: $t: fields not readable"; bad=1; }
    dump_ok "$case/$t/particles.dump" || { fail "trial $k: $t/particles.dump not readable"; bad=1; }
    restart_ok "$case/$t/liggghts.restart" || { fail "trial $k: $t/liggghts.restart not readable"; bad=1; }
  done
  # The latest directory: DEM files absent or complete.
  state=""
  for f in liggghts.restart particles.dump; do
    if [ ! -e "$case/$latest/$f" ]; then state="$state $f absent;"
    elif { [ $f = liggghts.restart ] && restart_ok "$case/$latest/$f"; } || { [ $f = particles.dump ] && dump_ok "$case/$latest/$f"; }; then
      state="$state $f complete;"
    else
      fail "trial $k: $latest/$f exists but is not complete"; state="$state $f PARTIAL;"
    fi
  done
  foamState=$(fields_ok "$case" "$latest" && echo "readable" || echo "not all readable (OpenFOAM writes in place)")
  # Resume from the last complete directory.
  last=$(echo "$earlier" | tail -1)
  resume="$work/resume$k"
  mkdir -p "$resume"; cp -r "$case/constant" "$case/system" "$case/$last" "$resume/"
  sed -i "s/^startFrom .*/startFrom       latestTime;/; s/^endTime .*/endTime         $(awk -v t="$last" 'BEGIN { printf "%.4f", t + 0.0002 }');/" \
    "$resume/system/controlDict"
  if (cd "$resume" && timeout 120 denseDemFoam > log 2>&1) && grep -q "DEM resumed from" "$resume/log" && grep -q "^End" "$resume/log"; then
    resumed="resumed from $last"
  else
    fail "trial $k: denseDemFoam does not resume from $last"; tail -5 "$resume/log"; resumed="resume FAILED"
  fi
  echo "trial $k ($trial, killed at $killedAt after $(echo "$earlier" | wc -w) complete directories): earlier directories" \
       "$( [ $bad -eq 0 ] && echo readable || echo "NOT all readable" ); latest $latest:$state" \
       "temporary files left: ${tmpLeft:-none}; its fields: $foamState; $resumed"
  rm -rf "$case" "$resume"
}
for trial in $trials; do run_trial "$trial"; done
# Whether a kill lands while a DEM file is open is timing (a loaded machine can miss it): up to four
# more tmp trials until one has, so the rename is tested on every run.
extra=0
while [ "$hits" -lt 1 ] && [ "$extra" -lt 4 ]; do
  extra=$((extra + 1)); echo "no kill inside a DEM write yet: extra trial $extra"; run_trial tmp:liggghts.restart
done
echo "$hits trial(s) killed while a DEM file was being written"
[ "$hits" -ge 1 ] || fail "no trial was killed while a DEM file was being written in $k trials (timing)"
[ "$failures" -eq 0 ] && echo PASS || echo "FAIL: $failures problem(s)"
exit "$failures"
