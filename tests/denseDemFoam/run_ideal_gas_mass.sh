#!/usr/bin/env bash
# Gas mass conservation with the thesis' ideal gas (equationOfState idealGas, models.md §2.1, Eq. 2.1) in
# a bubbling bed (restartBubbling at 101325 Pa, 0.02 s = 200 flow steps, the particles moving and the void
# fraction changing every step): in every flow step the change of the gas mass sum(alpha rho V) must equal
# the net inflow dt (sum over inlet and outlet of alphaRhoPhi) to 1e-9 of the mass flowing through in that
# step, and rho/(psi p) - 1 must be round-off in every cell at the end.
# Usage: run_ideal_gas_mass.sh <build/bin>
set -euo pipefail
bin=${1:?usage: run_ideal_gas_mass.sh <bin dir>}
. "$(dirname "$0")/caseEnvironment.sh"
case="$work/idealGasMass"
cp -r "$here/restartBubbling" "$case"
sed -i "s/^gasDensity .*/equationOfState     idealGas;/" "$case/constant/couplingProperties"
sed -i "s/uniform 0;/uniform 101325;/g" "$case/0/p"
sed -i 's/^writeFormat     binary;/writeFormat     ascii;/; s/^writeInterval   100;/writeInterval   200;/; s/^writePrecision  10;/writePrecision  16;/' "$case/system/controlDict"
cat >> "$case/system/controlDict" <<'EOF'
functions
{
    gasMass
    {
        type volFieldValue; libs (fieldFunctionObjects); regionType all; writeFields false;
        fields (rho); operation weightedVolIntegrate; weightField alpha;
        writeControl timeStep; writeInterval 1; log false;
    }
    inflow
    {
        type surfaceFieldValue; libs (fieldFunctionObjects); regionType patch; name inlet; writeFields false;
        fields (alphaRhoPhi); operation sum; writeControl timeStep; writeInterval 1; log false;
    }
    outflow
    {
        $inflow; name outlet;
    }
}
EOF
(cd "$case" && blockMesh > log.blockMesh 2>&1 && "$bin/denseDemFoam" > log.denseDemFoam 2>&1) || {
  echo "FAIL: denseDemFoam failed"; tail -20 "$case/log.denseDemFoam"; exit 1; }
python3 - "$case" <<'EOF' || { echo FAIL; exit 1; }
import glob, re, sys
case = sys.argv[1]
def series(name):
    f = glob.glob(f"{case}/postProcessing/{name}/0/*.dat")[0]
    return {round(float(l.split()[0]), 9): float(l.split()[1]) for l in open(f) if l.strip() and l[0] != "#"}
mass, fin, fout = series("gasMass"), series("inflow"), series("outflow")
times = sorted(t for t in mass if t in fin and t in fout)
dt = 1e-4
worst, through = 0.0, 0.0
for t0, t1 in zip(times, times[1:]):
    net = -(fin[t1] + fout[t1]) * dt                 # alphaRhoPhi is outward positive on a patch
    flowing = abs(fin[t1]) * dt
    worst = max(worst, abs(mass[t1] - mass[t0] - net) / flowing)
    through += flowing
change = mass[times[-1]] / mass[times[0]] - 1
print(f"{len(times) - 1} flow steps: gas mass {mass[times[0]]:.9e} -> {mass[times[-1]]:.9e} kg ({change:+.2e}), "
      f"{through:.3e} kg through the inlet; worst |dM - dt (in - out)| / (dt in) = {worst:.2e} (limit 1e-9)")
def internal(field):
    s = open(f"{case}/0.02/{field}").read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", s)
    return [float(x) for x in m.group(2).split()]
psi = 28.9647e-3 / (8.314462618 * 293.15)
eos = max(abs(r / (psi * p) - 1) for r, p in zip(internal("rho"), internal("p")))
print(f"max |rho/(psi p) - 1| over the cells at 0.02 s: {eos:.1e} (limit 1e-12)")
sys.exit(0 if worst < 1e-9 and eos < 1e-12 and len(times) > 150 else 1)
EOF
echo PASS
