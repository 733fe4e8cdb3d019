#!/usr/bin/env bash
# Tangential contact history of pair gran/springdashpot through neighbour-list builds and run set-ups.
# Particle 2 is pressed against the frozen particle 1 (1e-3 N normal) and pushed tangentially (2e-4 N, below
# mu F_n = 5e-4 N), rotation off: the tangential spring holds it at a fixed displacement. Three runs of
# 0.02 s: one uninterrupted run; the same with the neighbour list rebuilt every step (neigh_modify check
# no); 100 runs of 200 steps, each with its full set-up. The first two must agree to 1e-12 relative, the
# third within 1e-3 (a set-up evaluates the dashpot at the full-step velocity, the run at the half step).
# Before the pair style set LIGGGHTS' contact flags, every build dropped the history: the particle crept
# 326 um instead of 129 um with a build every step (docs/liggghts/README.md).
# Usage: run_history.sh <denseLiggghts>
set -euo pipefail
exe=${1:?usage: run_history.sh <denseLiggghts>}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cat > "$work/base.in" <<'IN'
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
neighbor 0.0005 bin
fix m1 all property/global kn peratomtypepair 1 5000
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m5 all property/global coefficientRestitutionTangential peratomtypepair 1 0.33
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran/springdashpot
pair_coeff * *
timestep 1e-6
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 0.00249 0 0 units box
set group all diameter 0.0025 density 2500
group bottom id 1
group top id 2
fix hold bottom freeze
fix press top addforce -1e-3 0 2e-4
fix integr top nve
variable zt equal z[2]
IN
{ echo "neigh_modify delay 0"; cat "$work/base.in"; echo 'run 20000'; echo 'print "RESULT ${zt}"'; } > "$work/single.in"
{ echo "neigh_modify delay 0 every 1 check no"; cat "$work/base.in"; echo 'run 20000'; echo 'print "RESULT ${zt}"'; } > "$work/rebuild.in"
{ echo "neigh_modify delay 0"; cat "$work/base.in"
  printf 'label l\nvariable i loop 100\nrun 200 post no\nnext i\njump SELF l\nprint "RESULT ${zt}"\n'; } > "$work/chunks.in"
# the neigh_modify line must follow create_box: move it after the box
for v in single rebuild chunks; do
  sed -i '1{h;d}; /^create_box/{G}' "$work/$v.in"
  (cd "$work" && "$exe" -in $v.in -log log.$v -echo none -screen none) || { tail -5 "$work/log.$v"; echo FAIL; exit 1; }
done
z1=$(awk '/^RESULT/{print $2}' "$work/log.single"); z2=$(awk '/^RESULT/{print $2}' "$work/log.rebuild"); z3=$(awk '/^RESULT/{print $2}' "$work/log.chunks")
awk -v a="$z1" -v b="$z2" -v c="$z3" 'BEGIN {
  r2 = (b - a) / a; r3 = (c - a) / a
  printf "tangential displacement held: uninterrupted %.9e m, rebuilt every step %.9e m (%+.2e), 100 set-ups %.9e m (%+.2e)\n", a, b, r2, c, r3
  if (r2 > 1e-12 || r2 < -1e-12 || r3 > 1e-3 || r3 < -1e-3) { print "FAIL"; exit 1 }
  print "PASS" }'
