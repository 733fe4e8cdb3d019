"""Checks of johnsonJacksonSlip (run_jj_walls.sh) on three runs of the injection bed that differ only in
the solids wall condition: `slip`, johnsonJacksonSlip with specularity 0, and with 1 (and 0.1).
  * specularity 0 is free slip: every field equals the slip run's to 1e-10 of its largest value;
  * the wall is impermeable: |U_w . n| < 1e-12 m/s;
  * partial slip: where the cell next to the wall holds solids (alpha > 0.05) and moves along it,
    0 < u_w / u_c < 1 for the tangential component, and the slip is smaller at specularity 1 than at 0.1.
Prints PASS or FAIL lines."""
import sys

from foamfield import patch_values, read_internal, wall_cells

work, t = sys.argv[1], sys.argv[2]
fails = []


def fields(case):
    return {f: read_internal(f"{case}/{t}/{f}") for f in ("alpha.solids", "U.solids", "U.gas", "p")}


slip, jj0 = fields(f"{work}/slip"), fields(f"{work}/jj0")
for f in slip:
    a, b = slip[f], jj0[f]
    flat = lambda v: [x for y in v for x in (y if isinstance(y, tuple) else (y,))]
    a, b = flat(a), flat(b)
    scale = max(abs(x) for x in a) or 1.0
    diff = max(abs(x - y) for x, y in zip(a, b)) / scale
    print(f"specularity 0 against slip, {f} at t = {t}: max difference {diff:.2e} of the largest value")
    if diff > 1e-10:
        fails.append(f"specularity 0 differs from slip in {f}")

ratios = {}
for name in ("jj01", "jj1"):
    case = f"{work}/{name}"
    cells = wall_cells(case)
    uw = patch_values(f"{case}/{t}/U.solids", "walls")
    uc = read_internal(f"{case}/{t}/U.solids")
    al = read_internal(f"{case}/{t}/alpha.solids")
    normal = max(abs(u[0]) for u in uw)  # the walls are x = const
    r = [uw[k][1] / uc[c][1] for k, c in enumerate(cells) if al[c] > 0.05 and abs(uc[c][1]) > 1e-4]
    ratios[name] = r
    print(f"{name}: {len(r)} wall faces with solids moving along the wall; u_w/u_c in [{min(r):.4f}, {max(r):.4f}], "
          f"mean {sum(r) / len(r):.4f}; max |U_w . n| {normal:.1e} m/s")
    if normal > 1e-12:
        fails.append(f"{name}: the wall is not impermeable")
    if not r or not all(0.0 < x < 1.0 for x in r):
        fails.append(f"{name}: u_w/u_c outside (0, 1)")
if ratios["jj1"] and ratios["jj01"] and not sum(ratios["jj1"]) / len(ratios["jj1"]) < sum(ratios["jj01"]) / len(ratios["jj01"]):
    fails.append("the slip does not decrease with the specularity")
print("FAIL: " + "; ".join(fails) if fails else "PASS")
