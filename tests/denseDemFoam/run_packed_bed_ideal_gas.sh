#!/usr/bin/env bash
# Packed bed with the thesis' ideal gas (couplingProperties equationOfState idealGas, models.md §2.1): the
# packedBedErgun case at a low outlet pressure, so that rho_g = p M/(R T) changes by tens of percent across
# the bed. At steady state the mass flux G leaving through the outlet equals the one entering, and Ergun
# (1952) with the local density, dp/dy = -(a G + b G^2)/rho - rho g with rho = psi p, integrated from the
# upper tap gives the lower tap's pressure. Checked at the end (0.04 s):
#   - rho/p = M/(R T) at both taps (the equation of state in the solver), to 1e-8 (10 written digits);
#   - G_out = rho_out sum(phi_out)/A against G_in = rho_in U_in, within 1e-5 (gas mass conservation with a
#     varying density; steady state);
#   - p_lower - p_upper within 3% of the integrated Ergun (the tolerance of packedBedErgun);
#   - a constant density (that of the upper tap) would miss it by more than 6%, so the case does test
#     the compressibility;
#   - the mapped solid volume equals the particle volume to 1e-12 every flow step.
# Usage: run_packed_bed_ideal_gas.sh <build/bin> <U_in superficial [m/s]> <p_out absolute [Pa]>
set -euo pipefail
bin=${1:?usage: run_packed_bed_ideal_gas.sh <bin dir> <U_in> <p_out>}
U0=${2:?U_in}; pout=${3:?p_out}
. "$(dirname "$0")/caseEnvironment.sh"
case="$work/idealGas"
cp -r "$here/packedBedErgun" "$case"
sed -i "s/^gasDensity .*/equationOfState     idealGas;\ntemperature         293.15;/" "$case/constant/couplingProperties"
sed -i "s/uniform 0;/uniform $pout;/g" "$case/0/p"
sed -i "s/inlet  { type fixedValue; value uniform (0 0.5 0); }/inlet  { type fixedValue; value uniform (0 $U0 0); }/" "$case/0/U"
sed -i "s/fields          (p);/fields          (p rho);/" "$case/system/controlDict"
grep -q "equationOfState     idealGas" "$case/constant/couplingProperties" && grep -q "(0 $U0 0)" "$case/0/U" \
  || { echo "FAIL: could not set up the case from packedBedErgun"; exit 1; }
(cd "$case" && blockMesh > log.blockMesh 2>&1 && "$bin/denseDemFoam" > log.denseDemFoam 2>&1) || {
  echo "FAIL: denseDemFoam failed"; tail -20 "$case/log.denseDemFoam"; exit 1; }
status=0
awk '/mapped\/particle volume - 1 =/{ for (i = 1; i <= NF; i++) if ($i == "=") v = $(i + 1) + 0; if (v > m) m = v }
     END { printf "max |mapped / particle volume - 1| over the run: %.2e\n", m; if (m > 1e-12) exit 1 }' \
    "$case/log.denseDemFoam" || status=1
python3 - "$case" "$U0" <<'EOF' || status=1
import math, re, sys
case, Uin = sys.argv[1], float(sys.argv[2])
def last(field):
    rows = [l.split() for l in open(f"{case}/postProcessing/taps/0/{field}") if l.strip() and not l.startswith("#")]
    return [float(x) for x in rows[-1][1:]]
def patch(field, name):  # a patch's face values in the last written time
    s = open(f"{case}/0.04/{field}").read()
    b = s[s.index("boundaryField"):]
    block = b[b.index(name):]
    block = block[:block.index("}")]
    m = re.search(r"value\s+uniform\s+(\S+);", block)
    if m:
        return [float(m.group(1))]
    m = re.search(r"value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", block)
    return [float(x) for x in m.group(2).split()]
p, rho = last("p"), last("rho")
R, M, T, g = 8.314462618, 28.9647e-3, 293.15, 9.81          # CODATA R; dry air; the case's T
psi = M / (R * T)
mu, dp, phi = 1.8e-5, 2.5e-3, math.pi / 6                    # simple-cubic lattice: eps = 1 - pi/6
eps = 1 - phi
a = 150 * phi**2 * mu / (eps**3 * dp**2)                     # Ergun (1952), viscous [Pa s/m^2]
b = 1.75 * phi / (eps**3 * dp)                               # Ergun (1952), inertial [1/m]
y = [0.0075, 0.0425]                                          # the taps (controlDict)
area = 0.05 * 0.015
ok = True
for k in range(2):
    e = abs(rho[k] / p[k] / psi - 1)
    print(f"tap {k}: p = {p[k]:.2f} Pa, rho = {rho[k]:.6f} kg/m3, rho/(psi p) - 1 = {e:.1e}")
    ok &= e < 1e-8
pin, pout = patch("p", "inlet"), patch("p", "outlet")
Gin = psi * sum(pin) / len(pin) * Uin                         # alpha = 1 at the inlet: U_in is superficial
Gout = psi * pout[0] * sum(patch("phi", "outlet")) / area
dG = abs(Gout / Gin - 1)
print(f"mass flux: in {Gin:.7f}, out {Gout:.7f} kg/m2/s: differ by {dG:.1e} (limit 1e-5)")
ok &= dG < 1e-5
f = lambda q: -(a * Gin + b * Gin * Gin) / (psi * q) - psi * q * g   # dp/dy, rho = psi p
q, n = p[1], 2000
h = (y[0] - y[1]) / n
for _ in range(n):                                             # RK4 from the upper tap down
    k1 = f(q); k2 = f(q + h / 2 * k1); k3 = f(q + h / 2 * k2); k4 = f(q + h * k3)
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
measured, expected = p[0] - p[1], q - p[1]
err = measured / expected - 1
incompressible = -f(p[1]) * (y[1] - y[0])                      # the upper tap's density throughout
miss = incompressible / measured - 1
print(f"p_lower - p_upper = {measured:.2f} Pa; Ergun with rho = psi p: {expected:.2f} Pa, error {100 * err:+.3f}% "
      f"(limit 3%); constant rho of the upper tap: {incompressible:.2f} Pa ({100 * miss:+.1f}%, must miss by > 6%, twice the limit)")
print(f"density across the taps: {rho[1]:.5f} -> {rho[0]:.5f} kg/m3 ({100 * (rho[0] / rho[1] - 1):+.1f}%)")
ok &= abs(err) < 0.03 and abs(miss) > 0.06
sys.exit(0 if ok else 1)
EOF
[ "$status" -eq 0 ] && echo PASS || echo FAIL
exit "$status"
