"""Checks of johnsonJacksonTheta (run_jj_theta.sh) on four runs of the injection bed with transported
Theta that differ only in the Theta wall condition:
  * specularity 0 with elastic walls (e_w = 1) has neither production nor dissipation: every field equals
    the zeroGradient run's to 1e-10 of its largest value;
  * specularity 0, e_w = 0.5 only dissipates: Theta_w <= Theta_c on every wall face, strictly below on the
    faces with solids and fluctuations (alpha > 0.05, Theta_c > 1e-10), and the bed's mean Theta is lower
    than the zeroGradient run's;
  * specularity 1, e_w = 1 only produces: Theta_w >= Theta_c on every wall face, strictly above where the
    solids slide along the wall (|U_w| > 1e-3 m/s; U.solids walls johnsonJacksonSlip of specularity 1),
    and the bed's mean Theta is higher.
Prints PASS or FAIL lines."""
import sys

from foamfield import log_values, patch_values, read_internal, wall_cells

work, t = sys.argv[1], sys.argv[2]
fails = []


def flat(v):
    return [x for y in v for x in (y if isinstance(y, tuple) else (y,))]


zg = {f: flat(read_internal(f"{work}/zg/{t}/{f}")) for f in ("alpha.solids", "U.solids", "U.gas", "p", "Theta")}
for f, a in zg.items():
    b = flat(read_internal(f"{work}/elastic/{t}/{f}"))
    scale = max(abs(x) for x in a) or 1.0
    diff = max(abs(x - y) for x, y in zip(a, b)) / scale
    print(f"specularity 0, e_w 1 against zeroGradient, {f}: max difference {diff:.2e} of the largest value")
    if diff > 1e-10:
        fails.append(f"specularity 0, e_w 1 differs from zeroGradient in {f}")


def wall(name):
    case = f"{work}/{name}"
    cells = wall_cells(case)
    tw = patch_values(f"{case}/{t}/Theta", "walls")
    tc = read_internal(f"{case}/{t}/Theta")
    al = read_internal(f"{case}/{t}/alpha.solids")
    if "johnsonJacksonSlip" in open(f"{case}/0/U.solids").read():
        uw = patch_values(f"{case}/{t}/U.solids", "walls")
    else:  # `slip` walls at x = const: the wall velocity is the cell's tangential part
        uw = [(0.0, u[1], u[2]) for u in (read_internal(f"{case}/{t}/U.solids")[c] for c in cells)]
    return [(tw[k], tc[c], al[c], uw[k]) for k, c in enumerate(cells)]


faces = wall("dissipating")
active = [(w, c) for w, c, a, _ in faces if a > 0.05 and c > 1e-10]
above = [w - c for w, c, _, _ in faces if w > c * (1 + 1e-12)]
print(f"dissipating walls: {len(active)} active faces, Theta_w/Theta_c in "
      f"[{min(w / c for w, c in active):.4f}, {max(w / c for w, c in active):.4f}]; {len(above)} faces above the cell")
if not active or above or not all(w < c for w, c in active):
    fails.append("dissipating walls: Theta_w is not below the cell value")

mean = {n: log_values(f"{work}/{n}/log.denseTfmFoam", "mean")[-1] for n in ("zg", "dissipating", "producing")}
print("bed mean Theta at the end: " + ", ".join(f"{n} {v:.4e}" for n, v in mean.items()))
if not mean["dissipating"] < mean["zg"]:
    fails.append("the dissipating walls do not lower the bed's mean Theta")

faces = wall("producing")
sliding = [(w, c) for w, c, a, u in faces if (u[0] ** 2 + u[1] ** 2 + u[2] ** 2) ** 0.5 > 1e-3 and a > 0.05]
below = [w - c for w, c, _, _ in faces if w < c * (1 - 1e-12)]
print(f"producing walls: {len(sliding)} faces with sliding solids; {len(below)} faces below the cell")
if not sliding or below or not all(w > c for w, c in sliding):
    fails.append("producing walls: Theta_w is not above the cell value where the solids slide")
if not mean["producing"] > mean["zg"]:
    fails.append("the producing walls do not raise the bed's mean Theta")

for m in fails:
    print("FAIL:", m)
print("PASS" if not fails else "FAIL")
