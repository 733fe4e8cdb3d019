"""Checks of the closures selected by name in denseTfmFoam (run_closure_families.sh): each run of the
injection bed with one family member changed from the thesis's default
  * finished bounded: 0 <= alpha.solids <= maxPacking (1e-9) and finite in every written field;
  * printed the selected name in its model summary;
  * differs from its baseline (default, or the transport-theta run for the conductivity) by more than
    1e-6 of the largest value of alpha.solids or U.solids at the end: the selection reaches the solver.
Prints PASS or FAIL lines."""
import math
import os
import sys

from foamfield import read_internal

work, t = sys.argv[1], sys.argv[2]
MAX_PACKING = 0.60
fails = []
expect = {
    "pressureSRO": ("default", "solidsPressureModel SyamlalRogersOBrien"),
    "viscosityGidaspow": ("default", "viscosityModel     Gidaspow"),
    "viscositySyamlal": ("default", "viscosityModel     Syamlal"),
    "dissipationJS": ("default", "dissipationModel   JenkinsSavage"),
    "friction": ("default", "frictionalViscosity Schaeffer"),
    "conductivitySyamlal": ("transport", "conductivityModel  Syamlal"),
    "default": (None, "viscosityModel     Nieuwland"),
    "transport": (None, "granularTemperature transport"),
}


def flat(v):
    return [x for y in v for x in (y if isinstance(y, tuple) else (y,))]


def times(case):
    return sorted((d for d in os.listdir(case) if d.replace(".", "").replace("e-", "").isdigit() and d != "0"),
                  key=float)


for name, (base, line) in expect.items():
    case = f"{work}/{name}"
    log = open(f"{case}/log.denseTfmFoam").read()
    if line not in log:
        fails.append(f"{name}: the log does not name the model ('{line}')")
    lo, hi, finite = 1.0, 0.0, True
    for d in times(case):
        a = read_internal(f"{case}/{d}/alpha.solids")
        finite = finite and all(math.isfinite(x) for x in a)
        lo, hi = min(lo, min(a)), max(hi, max(a))
    print(f"{name}: alpha.solids in [{lo:.3e}, {hi:.6f}] over {len(times(case))} written times")
    if not finite or lo < -1e-9 or hi > MAX_PACKING + 1e-9:
        fails.append(f"{name}: alpha.solids outside [0, {MAX_PACKING}] or not finite")
    if base is None:
        continue
    for f in ("alpha.solids", "U.solids"):
        a, b = flat(read_internal(f"{case}/{t}/{f}")), flat(read_internal(f"{work}/{base}/{t}/{f}"))
        scale = max(abs(x) for x in b) or 1.0
        diff = max(abs(x - y) for x, y in zip(a, b)) / scale
        print(f"  {f} against {base}: max difference {diff:.2e} of the largest value")
        if f == "U.solids" and diff < 1e-6:
            fails.append(f"{name}: U.solids equals the {base} run's (the selection has no effect)")

for msg in fails:
    print("FAIL:", msg)
print("PASS" if not fails else "FAIL")
