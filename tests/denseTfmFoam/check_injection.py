"""Checks of the short injection run (run_injection.sh): the orificeInletVelocity flux, one bubble of
solids fraction below 0.2 from the solver's own output (found by denseBed analyse bubbles), solids
mass and bounds. Prints PASS or FAIL lines."""
import csv
import io
import math
import re
import subprocess
import sys

from foamfield import read_internal

case, bindir = sys.argv[1], sys.argv[2]
W, D, NX, NY = 0.105, 0.015, 15, 60
U_BG, U_JET, WIDTH = 1.07, 10.0, 0.014
fails = []


def inlet_flux(t):
    """Sum of U.y * A over the inlet faces written at time t."""
    text = open(f"{case}/{t}/U.gas").read()
    block = text[text.index("inlet"):]
    m = re.search(r"value\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", block)
    if m is None:
        u = re.search(r"value\s+uniform\s+\(([^)]*)\)", block).group(1).split()
        return float(u[1]) * W * D
    vals = re.findall(r"\(([^()]*)\)", block[m.end():])[: int(m.group(1))]
    return sum(float(v.split()[1]) for v in vals) * (W / NX) * D


q_bg = U_BG * W * D
q_open = q_bg + (U_JET - U_BG) * WIDTH * D
for t, q in (("0.01", q_bg), ("0.05", q_open), ("0.13", q_bg)):
    got = inlet_flux(t)
    err = abs(got - q) / q
    print(f"inlet flux at t = {t} s: {got:.12g} m3/s, expected {q:.12g} (relative error {err:.2e})")
    if err > 1e-10:  # the fields are written with 12 digits
        fails.append(f"inlet flux at {t}")


def bubbles(t):
    out = subprocess.run([f"{bindir}/denseBed", "analyse", "bubbles", f"{case}/{t}/alpha.solids", "--solids-fraction",
                          "--mesh", f"{case}/constant/polyMesh", "--contour", "0.8", "--csv"],
                         capture_output=True, text=True, check=True).stdout
    rows = list(csv.DictReader(io.StringIO("\n".join(l for l in out.splitlines() if not l.startswith("#")))))
    # The freeboard above the bed is a region of eps > 0.8 too: keep what lies inside the bed.
    return [r for r in rows if float(r["y_c[m]"]) < 0.15]


before, during = bubbles("0.01"), bubbles("0.12")
print(f"bubbles in the bed at t = 0.01 s: {len(before)}; at t = 0.12 s: {len(during)} "
      + ", ".join(f"(D_eq {float(r['D_eq[m]']):.4f} m, centre y {float(r['y_c[m]']):.4f} m)" for r in during))
if before:
    fails.append("a bubble before the injection")
if len(during) != 1 or float(during[0]["D_eq[m]"]) < 0.03:
    fails.append("not exactly one bubble of D_eq > 3 cm at the end of the injection")

a0 = read_internal(f"{case}/0/alpha.solids", NX * NY)
a1 = read_internal(f"{case}/0.15/alpha.solids", NX * NY)
drift = abs(sum(a1) - sum(a0)) / sum(a0)
print(f"solids volume drift 0 -> 0.15 s: {drift:.2e}; alpha.solids in [{min(a1):.4g}, {max(a1):.4g}]")
if drift > 1e-10:
    fails.append("solids volume not conserved")
if not all(math.isfinite(a) and 0.0 <= a <= 0.6 for a in a1):
    fails.append("alpha.solids outside [0, maxPacking] or not finite")
print("FAIL: " + "; ".join(fails) if fails else "PASS")
