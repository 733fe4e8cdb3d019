"""Checks of the one-column bed cases of denseTfmFoam (run_column.sh).

Usage: check_column.py <case> <time> <U0> <mode>
  mode rest:   U0 = 0; the bed must be at rest (|U.solids| in the bed, |U.gas| everywhere), the gas
               pressure hydrostatic (rho_g g) and the solids normal stress Ps hydrostatic in the
               bed's buoyant weight: Ps(bottom) = sum alpha (rho_s - rho_g) g dy.
  mode ergun:  0 < U0 < U_mf; the gas pressure drop over the bed equals Ergun (1952) summed over the
               cells (written alpha) within 2%, and gas pressure drop + solids stress on the
               distributor equals the bed weight per area within 2%.
  mode fluid:  U0 > U_mf; the gas pressure drop (time average over the written times) equals the bed
               weight per area within 2%.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foamfield import read_internal  # noqa: E402

case, time, U0, mode = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
N, H, W = 60, 0.30, 0.01          # blockMeshDict
dy = H / N
rho_s, rho_g, mu, d, g = 2526.0, 1.2, 1.8e-5, 1.5e-3, 9.81  # tfmProperties, constant/g


def fields(t):
    f = lambda n: read_internal(os.path.join(case, t, n), N)
    return f('alpha.solids'), f('U.solids'), f('U.gas'), f('p'), f('Ps.solids')


a, us, ug, p, ps = fields(time)
solids = sum(a) * dy              # solids volume per area [m]
weight = solids * (rho_s - rho_g) * g   # buoyant bed weight per area [Pa]
# Pressure at the distributor face: the bottom cell centre plus half a cell of the local gradient.
p_bottom = p[0] + 0.5 * (p[0] - p[1])
# Solids stress on the distributor: the solver weights the face forces with the cell above the face
# (pEqn.H), so the whole bottom cell rests on the distributor.
ps_bottom = ps[0] + a[0] * (rho_s - rho_g) * g * dy
top = max(i for i in range(N) if a[i] > 0.3)   # last bed cell
ok = True


def report(name, measured, expected, tol):
    global ok
    err = (measured - expected) / expected
    flag = abs(err) <= tol
    ok = ok and flag
    print(f"{name}: measured {measured:.6g}, expected {expected:.6g}, error {100 * err:+.4f}% "
          f"(tolerance {100 * tol:g}%) {'ok' if flag else 'BAD'}")


if mode == 'rest':
    umax_bed = max(abs(us[i][1]) for i in range(top))
    umax_gas = max(abs(ug[i][1]) for i in range(N))
    print(f"bed cells 0..{top - 1}: max |U.solids| = {umax_bed:.3e} m/s, max |U.gas| = {umax_gas:.3e} m/s")
    if umax_bed > 2e-3 or umax_gas > 2e-3:
        ok = False
        print("BAD: the bed is not at rest")
    # Gas: hydrostatic rho_g g between the bottom cell and the freeboard.
    report("gas dp/dy over the column [Pa/m]", (p[0] - p[N - 1]) / ((N - 1) * dy), rho_g * g, 0.01)
    report("solids stress on the distributor [Pa]", ps_bottom, weight, 0.02)
elif mode == 'ergun':
    # Ergun (1952) in the solver's beta form (models.md §2.8.1), superficial slip eps_g (u_g - u_s).
    dp_ergun = 0.0
    for i in range(top + 1):
        phi = a[i]
        eps = 1 - phi
        slip = abs(ug[i][1] - us[i][1])
        beta = 150 * phi ** 2 * mu / (eps * d ** 2) + 1.75 * phi * rho_g * slip / d
        dp_ergun += beta * slip / eps * dy    # gas momentum: -eps dp/dy = beta slip (+ gas weight)
    dp_ergun += rho_g * g * (top + 1) * dy
    # to the bed surface face (top + 1/2), less the half freeboard cell of gas above it
    dp_gas = p_bottom - p[top + 1] - rho_g * g * 0.5 * dy
    print(f"bed cells 0..{top}, solids stress on the distributor {ps_bottom:.6g} Pa")
    report("gas pressure drop over the bed vs Ergun [Pa]", dp_gas, dp_ergun, 0.02)
    report("gas pressure drop + solids stress vs bed weight [Pa]",
           dp_gas - rho_g * g * (top + 1) * dy + ps_bottom, weight, 0.02)
elif mode == 'fluid':
    times = sorted((d_ for d_ in os.listdir(case) if d_.replace('.', '', 1).isdigit() and float(d_) >= float(time)),
                   key=float)
    drops = []
    for t in times:
        a, us, ug, p, ps = fields(t)
        drops.append(p[0] + 0.5 * (p[0] - p[1]) - p[N - 1] - rho_g * g * (N - 1.5) * dy)
    report(f"gas pressure drop, mean of {len(drops)} times from t = {time} s, vs bed weight [Pa]",
           sum(drops) / len(drops), weight, 0.02)
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
