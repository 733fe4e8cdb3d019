"""Homogeneous cooling (run_haff.sh): the Theta the solver logs each step against Haff's law
theta(t) = theta0/(1 + t/tau)^2, tau = 3 alpha rho_s theta0/gamma0(theta0), gamma0 the collisional
dissipation of models.md §3.2 with Ma-Ahmadi g0 (§3.3): tau = d sqrt(pi)/(4 (1 - e^2) alpha g0 sqrt(theta0)).
Usage: check_haff.py <log> <dt> <alpha> <theta0> <e> <d> <alphaMax> <tol>"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foamfield import log_values  # noqa: E402

log, dt, alpha, theta0, e, d, amax, tol = sys.argv[1], *map(float, sys.argv[2:])
g0 = (1 + 2.5 * alpha + 4.5904 * alpha ** 2 + 4.515439 * alpha ** 3) / (1 - (alpha / amax) ** 3) ** 0.67802
tau = d * math.sqrt(math.pi) / (4 * (1 - e * e) * alpha * g0 * math.sqrt(theta0))
theta = log_values(log, "mean ")          # one line per time step
worst, worst_t = 0.0, 0.0
for n, th in enumerate(theta, start=1):
    t = n * dt
    haff = theta0 / (1 + t / tau) ** 2
    err = abs(th - haff) / haff
    if err > worst:
        worst, worst_t = err, t
t_end = len(theta) * dt
print(f"g0 = {g0:.6f}, tau = {tau:.6g} s, {len(theta)} steps to t = {t_end:.4g} s = {t_end / tau:.3g} tau, "
      f"theta(end)/theta0 = {theta[-1] / theta0:.5f} (Haff {1 / (1 + t_end / tau) ** 2:.5f})")
print(f"largest relative deviation from Haff's law {100 * worst:.4f}% at t = {worst_t:.4g} s (tolerance {100 * tol:g}%)")
ok = len(theta) > 100 and worst <= tol
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
