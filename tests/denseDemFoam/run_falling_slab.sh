#!/usr/bin/env bash
# Gas continuity with moving particles, d(eps)/dt + div(eps_f phi) = 0 (models.md Eq. 2.1), cell by cell:
# the restartBubbling box with its inlet closed and the particle lattice lifted to y = 0.06-0.12 m, falling
# under gravity. Run to 0.02 s, then resumed for one flow step; from the two written time directories
# (16 digits) each cell's d(eps)/dt = (eps(t) - eps(t - dt))/dt and div(eps_f phi) of the written face
# fluxes must cancel: sum |d(eps)/dt + div(eps_f phi)| <= 1e-6 sum |d(eps)/dt| (both over the cells), with
# sum |d(eps)/dt| dt > 1e-4 (the particles do move). Without d(eps)/dt in the gas equations (the defect
# before commit 00d8560) the fluxes ignore the particles and the ratio is about 1. Also: mapped solid
# volume = particle volume (1e-12).
# Usage: run_falling_slab.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_falling_slab.sh <bin dir>}
. "$(dirname "$0")/caseEnvironment.sh"
case="$work/fallingSlab"
cp -r "$here/restartBubbling" "$case"
sed -i 's/^region fill block 0 0.0494 0 0.06 0 0.013 units box/region fill block 0 0.0494 0.06 0.12 0 0.013 units box/' \
    "$case/constant/liggghts/in.liggghts"
sed -i 's/inlet  { type fixedValue; value uniform (0 1.4 0); }/inlet  { type fixedValue; value uniform (0 0 0); }/' "$case/0/U"
sed -i 's/^writeFormat     binary;/writeFormat     ascii;/; s/^writeInterval   100;/writeInterval   200;/; s/^writePrecision  10;/writePrecision  16;/' "$case/system/controlDict"
grep -q "0.06 0.12 0 0.013" "$case/constant/liggghts/in.liggghts" && grep -q "value uniform (0 0 0); }" "$case/0/U" \
  || { echo "FAIL: could not set up the case from restartBubbling"; exit 1; }
run() { (cd "$case" && "$bin/denseDemFoam" > "log.denseDemFoam.$1" 2>&1) || {
  echo "FAIL: denseDemFoam failed"; tail -20 "$case/log.denseDemFoam.$1"; exit 1; }; }
(cd "$case" && blockMesh > log.blockMesh 2>&1)
run first
sed -i 's/^endTime .*/endTime         0.0201;/; s/^writeInterval   200;/writeInterval   1;/; s/^startFrom       startTime;/startFrom       latestTime;/' "$case/system/controlDict"
run second
status=0
awk '/mapped\/particle volume - 1 =/{ for (i = 1; i <= NF; i++) if ($i == "=") v = $(i + 1) + 0; if (v > m) m = v }
     END { printf "max |mapped / particle volume - 1| over the run: %.2e\n", m; if (m > 1e-12) exit 1 }' \
    "$case"/log.denseDemFoam.* || status=1
python3 - "$case" <<'EOF' || status=1
import re, sys
case = sys.argv[1]
def internal(time, field):
    s = open(f"{case}/{time}/{field}").read()
    b = s[s.index("internalField"):]
    n = int(re.search(r"List<\w+>\s*(\d+)", b).group(1))
    return [float(x) for x in b[b.index("(") + 1:].split(")")[0].split()[:n]]
def patch(time, field, name):
    s = open(f"{case}/{time}/{field}").read()
    b = s[s.index("boundaryField"):]
    block = b[b.index(name):]
    block = block[:block.index("}")]
    m = re.search(r"value\s+uniform\s+(\S+);", block)
    if m:
        return None if "nonuniform" in block else [float(m.group(1))]
    m = re.search(r"value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", block)
    return [float(x) for x in m.group(2).split()]
nx, ny, dt, V = 10, 30, 1e-4, 0.005 * 0.005 * 0.015
a0, a1, phi = internal("0.02", "alpha"), internal("0.0201", "alpha"), internal("0.0201", "phi")
faces = []                                           # blockMesh's owner order: +x face, then +y face
for j in range(ny):
    for i in range(nx):
        c = i + nx * j
        if i < nx - 1: faces.append((c, c + 1))
        if j < ny - 1: faces.append((c, c + nx))
assert len(faces) == len(phi), (len(faces), len(phi))
div = [0.0] * (nx * ny)
for (o, n), f in zip(faces, phi):
    q = 0.5 * (a1[o] + a1[n]) * f                   # linear alpha_f on the uniform mesh
    div[o] += q / V
    div[n] -= q / V
outlet = patch("0.0201", "phi", "outlet")            # the only open patch (alpha = 1 there)
for i, f in enumerate(outlet if len(outlet) == nx else outlet * nx):
    div[i + nx * (ny - 1)] += f / V
ddt = [(x1 - x0) / dt for x0, x1 in zip(a0, a1)]
moving = sum(abs(x) for x in ddt)
residual = sum(abs(x + y) for x, y in zip(ddt, div))
print(f"one flow step at 0.02 s: sum |d(eps)/dt| dt = {moving * dt:.3e}; sum |d(eps)/dt + div(eps_f phi)| / "
      f"sum |d(eps)/dt| = {residual / moving:.2e} (limit 1e-6)")
sys.exit(0 if residual < 1e-6 * moving and moving * dt > 1e-4 else 1)
EOF
[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
