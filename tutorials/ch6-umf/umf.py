#!/usr/bin/python3
"""ch6-umf: minimum fluidization velocity from a velocity ramp in small pseudo-2D CFD-DEM beds.

One generator for all nine beds of the tutorial (1.5, 2.5, 3.5 mm glass and the Case I-VI mixtures of
thesis Table 6.2) and the analysis of their runs. Standard library only (the plots are in
tools/plot/plot_umf.py). Subcommands:

  umf.py list    [--variant V]                       the beds, particle counts and estimated cost
  umf.py generate CASE DIR [--variant V]             write an OpenFOAM/LIGGGHTS case directory
  umf.py analyse  DIR OUTDIR                         U_mf of one finished run -> OUTDIR/<case>.json, .csv
  umf.py summary  OUTDIR                             OUTDIR/summary.csv from the per-case results
  umf.py project  OUTDIR                             projected CPU time of the full variant and of the
                                                     thesis-size bed, from the rates measured in OUTDIR
  umf.py table    OUTDIR                             the results as a markdown table (README)
  umf.py check                                       arithmetic checks (Ergun, Sauter mean, t_c, the fit,
                                                     the placement) against independent numbers

Variants: quick (<= 10 min in all on one core: shallow, narrow bed, soft contacts, fast ramp), full
(thesis contact stiffness and a slower ramp in the 5 x 1.5 cm bed of tests/denseDemFoam/umfRamp), smoke
(a few flow steps of a tiny bed, for CI: checks the pipeline only; its numbers mean nothing).
"""
import argparse
import json
import math
import os
import random
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
GRAVITY = 9.81
GAS_DENSITY = 1.2        # kg/m^3 (thesis L7751)
GAS_VISCOSITY = 1.8e-5   # Pa s (not in the thesis; reproduces its Ergun values, cases.md §8.1)
E_N, E_T = 0.97, 0.33    # thesis defaults (L6897, L8515)
FRICTION = 0.1
PHI_SETTLED = 0.60       # solids fraction used to size the beds (thesis Case D, Table 2.5)
PHI_INITIAL = 0.30       # random loose placement before settling
SETTLE_TAU = 0.04        # s, relaxation time of the viscous damping during the settling
FLOW_DT = 1e-4           # s
SNAP_TIME = 0.05         # s between particle snapshots of the coupled run (species heights)

# Species of thesis Table 6.1 (diameter [m], density [kg/m^3], colour).
G15 = (1.5e-3, 2525.0, "1.5 mm green")
R15 = (1.5e-3, 2620.0, "1.5 mm red")
B25 = (2.5e-3, 2530.0, "2.5 mm blue")
R25 = (2.5e-3, 2575.0, "2.5 mm red")
G35 = (3.5e-3, 2510.0, "3.5 mm green")

# name -> (title, [(species, mass fraction)], thesis measured U_mf [m/s], thesis predicted U_mf or None)
# (cases.md §7.2: Table 6.2 and the single-species values of L10427).
CASES = {
    "1.5mm": ("1.5 mm glass", [(G15, 1.0)], 0.77, None),
    "2.5mm": ("2.5 mm glass", [(B25, 1.0)], 1.21, None),
    "3.5mm": ("3.5 mm glass", [(G35, 1.0)], 1.63, None),
    "case1": ("Case I: 50% 1.5 mm + 50% 2.5 mm", [(G15, 0.5), (B25, 0.5)], 0.91, 0.92),
    "case2": ("Case II: 25% 1.5 mm + 75% 2.5 mm", [(G15, 0.25), (B25, 0.75)], 1.03, 1.04),
    "case3": ("Case III: 75% 1.5 mm + 25% 2.5 mm", [(G15, 0.75), (B25, 0.25)], 0.87, 0.86),
    "case4": ("Case IV: 50% 2.5 mm + 50% 3.5 mm", [(R25, 0.5), (G35, 0.5)], 1.41, 1.30),
    "case5": ("Case V: 25% 2.5 mm + 75% 3.5 mm", [(R25, 0.25), (G35, 0.75)], 1.51, 1.39),
    "case6": ("Case VI: 1/3 each 1.5, 2.5, 3.5 mm", [(R15, 1 / 3), (B25, 1 / 3), (G35, 1 / 3)], 1.02, 1.17),
}
# The order in which Allrun runs the beds: the cheap ones (no 1.5 mm particles) first.
ORDER = ["2.5mm", "3.5mm", "case4", "case5", "1.5mm", "case1", "case2", "case3", "case6"]

# Bed and run parameters per variant. k_n: None = the thesis value (9000 N/m with 1.5 mm particles,
# Tables 2.5/5.2; 5000 N/m for 2.5/3.5 mm, Table 5.4). rampRate [m/s^2]; uEndFactor x Ergun U_mf at the
# Sauter mean; hold and settle times [s]; cell = CFD cell edge [m]; tcFraction: DEM step <= t_c/tcFraction;
# height = settled bed height [m], heightSmall for the beds with 1.5 mm particles (cost, see README).
VARIANTS = {
    "full": dict(width=0.05, depth=0.015, height=0.04, heightSmall=0.03, column=0.15, cell=0.005, kn=None,
                 tcFraction=20, rampRate=2.0, uEndFactor=1.25, hold=0.45, settle=0.2, holdSkip=0.1),
    "quick": dict(width=0.04, depth=0.015, height=0.02, heightSmall=0.02, column=0.10, cell=0.005, kn=2000.0,
                  tcFraction=20, rampRate=5.0, uEndFactor=1.25, hold=0.25, settle=0.15, holdSkip=0.05),
    "smoke": dict(width=0.02, depth=0.015, height=0.01, heightSmall=0.01, column=0.04, cell=0.005, kn=2000.0,
                  tcFraction=20, rampRate=60.0, uEndFactor=1.25, hold=0.005, settle=0.005, holdSkip=0.0),
}
PROBE_INTERVAL = 20  # flow steps between pressure samples (2 ms)


def volume(d):
    return math.pi * d ** 3 / 6.0


def ergun_coefficients(d, eps):
    """Ergun: dP/H = A U + B U^2 with A = 150 mu (1-eps)^2/(eps^3 d^2), B = 1.75 rho_g (1-eps)/(eps^3 d)."""
    return (150.0 * GAS_VISCOSITY * (1 - eps) ** 2 / (eps ** 3 * d ** 2),
            1.75 * GAS_DENSITY * (1 - eps) / (eps ** 3 * d))


def ergun_umf(d, rho, eps=0.4):
    A, B = ergun_coefficients(d, eps)
    w = (1 - eps) * (rho - GAS_DENSITY) * GRAVITY
    return (-A + math.sqrt(A * A + 4 * B * w)) / (2 * B)


def sauter(mix):
    """Sauter mean diameter from mass fractions: 1 / sum(v_i / d_i) with volume fractions v_i."""
    v = volume_fractions(mix)
    return 1.0 / sum(vi / sp[0] for (sp, _), vi in zip(mix, v))


def volume_fractions(mix):
    s = sum(x / sp[1] for sp, x in mix)
    return [(x / sp[1]) / s for sp, x in mix]


def mean_density(mix):
    v = volume_fractions(mix)
    return sum(vi * sp[1] for (sp, _), vi in zip(mix, v))


def contact_time(d, rho, kn):
    """Normal contact duration of a pair of equal spheres, thesis T1-12 with m_ab = m/2."""
    m_ab = volume(d) * rho / 2.0
    return math.sqrt(m_ab * (math.pi ** 2 + math.log(E_N) ** 2) / kn)


def case_parameters(name, variant):
    title, mix, measured, predicted = CASES[name]
    p = dict(VARIANTS[variant])
    has15 = any(sp[0] < 2e-3 for sp, _ in mix)
    kn = p["kn"] if p["kn"] is not None else (9000.0 if has15 else 5000.0)
    dmin = min(sp[0] for sp, _ in mix)
    rho_min = min(sp[1] for sp, _ in mix if sp[0] == dmin)
    tc = contact_time(dmin, rho_min, kn)
    substeps = math.ceil(FLOW_DT / (tc / p["tcFraction"]))
    dem_dt = FLOW_DT / substeps
    height = p["heightSmall"] if has15 else p["height"]
    bed_volume = p["width"] * p["depth"] * height
    species = []
    for (sp, x), v in zip(mix, volume_fractions(mix)):
        n = max(1, round(v * PHI_SETTLED * bed_volume / volume(sp[0])))
        species.append(dict(diameter=sp[0], density=sp[1], label=sp[2], massFraction=x, count=n))
    dS = sauter(mix)
    rho_m = mean_density(mix)
    u_sauter = ergun_umf(dS, rho_m)
    u_end = round(p["uEndFactor"] * u_sauter, 3)
    t_ramp = round(u_end / p["rampRate"], 4)
    t_end = round(t_ramp + p["hold"], 4)
    return dict(case=name, title=title, variant=variant, species=species, kn=kn, demDt=dem_dt,
                substeps=substeps, contactTime=tc, tcFraction=tc / dem_dt, flowDt=FLOW_DT,
                width=p["width"], depth=p["depth"], height=height, column=p["column"], cell=p["cell"],
                uEnd=u_end, tRamp=t_ramp, tEnd=t_end, settle=p["settle"], holdSkip=p["holdSkip"],
                sauterDiameter=dS, meanDensity=rho_m, ergunUmfSauter=u_sauter,
                thesisMeasured=measured, thesisPredicted=predicted, probeInterval=PROBE_INTERVAL,
                drag="ErgunWenYu")


def cost(par):
    """Particle-steps of a run: particles x DEM steps (settling + coupled)."""
    n = sum(s["count"] for s in par["species"])
    return n * (par["settle"] + par["tEnd"]) / par["demDt"]


def place_particles(par, seed=12345):
    """Random sequential addition without overlap in the bottom of the box, at solids fraction PHI_INITIAL;
    where that fails (large spheres in the thin box), again from scratch in a box 1/0.85 times taller."""
    W, D = par["width"], par["depth"]
    solid = sum(s["count"] * volume(s["diameter"]) for s in par["species"])
    top = solid / (PHI_INITIAL * W * D)
    for _ in range(8):
        if top > 0.95 * par["column"]:
            break
        placed = place_in_box(par, seed, top)
        if placed is not None:
            return placed, top
        top /= 0.85
    raise SystemExit("umf.py: could not place the particles of %s without overlap below %.3f m "
                     "(column too short for the bed?)" % (par["case"], 0.95 * par["column"]))


def place_in_box(par, seed, top):
    rng = random.Random(seed)
    W, D = par["width"], par["depth"]
    parts = []
    for t, s in enumerate(par["species"], start=1):
        parts += [(t, s["diameter"], s["density"])] * s["count"]
    parts.sort(key=lambda q: -q[1])                   # the large ones first
    dmax = parts[0][1]
    gap = 1.02                                       # centres at least 1.02 (r_a + r_b) apart
    cell = dmax * gap
    grid = {}
    placed = []
    for t, d, rho in parts:
        r = d / 2
        for attempt in range(50000):   # a fixed box: extending it for the late (small) ones would layer the bed
            x = rng.uniform(r * gap, W - r * gap)
            y = rng.uniform(r * gap, top - r * gap)
            z = rng.uniform(r * gap, D - r * gap)
            i, j, k = int(x / cell), int(y / cell), int(z / cell)
            ok = True
            for a in (i - 1, i, i + 1):
                for b in (j - 1, j, j + 1):
                    for c in (k - 1, k, k + 1):
                        for (x2, y2, z2, r2) in grid.get((a, b, c), ()):
                            lim = gap * (r + r2)
                            if (x - x2) ** 2 + (y - y2) ** 2 + (z - z2) ** 2 < lim * lim:
                                ok = False
                                break
                        if not ok:
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if ok:
                grid.setdefault((i, j, k), []).append((x, y, z, r))
                placed.append((t, d, rho, x, y, z))
                break
        else:
            return None
    rng.shuffle(placed)                               # ids not ordered by size
    return placed


def matrix(n, value):
    return " ".join([repr(value)] * (n * n))


def fmt(x):
    return "%.10g" % x


def generate(name, outdir, variant):
    par = case_parameters(name, variant)
    template = os.environ.get("UMF_TEMPLATE", os.path.join(HERE, "template"))
    W, D, HC, cell = par["width"], par["depth"], par["column"], par["cell"]
    nx, ny = round(W / cell), round(HC / cell)
    probes = []
    for row in (0.5, 1.5):
        for i in range(nx):
            probes.append("(%s %s %s)" % (fmt((i + 0.5) * cell), fmt(row * cell), fmt(D / 2)))
    if os.path.exists(outdir):
        raise SystemExit("umf.py: %s exists (./Allclean first)" % outdir)
    placed, top = place_particles(par)
    # settling: at least the variant's time, and long enough for the top particles to fall to the bed at
    # the damped terminal velocity g tau, plus 3 tau (not for the smoke runs: they check the pipeline only)
    if variant != "smoke":
        par["settle"] = round(max(par["settle"], (top - par["height"]) / (GRAVITY * SETTLE_TAU) + 3 * SETTLE_TAU), 4)
    ntypes = len(par["species"])
    # fix viscous: gamma_i = m_i / tau per type (type 1's value, then 'scale type ratio' for the others)
    g = [volume(s["diameter"]) * s["density"] / SETTLE_TAU for s in par["species"]]
    gamma = " ".join(["%.6g" % g[0]] + ["scale %d %.6g" % (t + 1, g[t] / g[0]) for t in range(1, ntypes)])
    n_settle = round(par["settle"] / par["demDt"])
    total = sum(s["count"] for s in par["species"])
    coupled_steps = round(par["tEnd"] / FLOW_DT)
    tokens = {
        "TITLE": "%s, %s variant of tutorials/ch6-umf" % (par["title"], variant),
        "NTOTAL": str(total),
        "SPECIES": ", ".join("%d x %s %g kg/m^3" % (s["count"], s["label"], s["density"])
                             for s in par["species"]),
        "W": fmt(W), "D": fmt(D), "HCOL": fmt(HC), "CELL": fmt(cell), "NX": str(nx), "NY": str(ny),
        "PHIINIT": "%.2f" % (sum(volume(q[1]) for q in placed) / (top * W * D)), "TAU": fmt(SETTLE_TAU),
        "GAMMA": gamma, "TSETTLE": fmt(par["settle"]), "MU": fmt(FRICTION),
        "KN": fmt(par["kn"]), "DEMDT": "%.12g" % par["demDt"], "TCFRACTION": "%.1f" % par["tcFraction"],
        "SKIN": fmt(0.2 * min(s["diameter"] for s in par["species"])),
        "NTYPES": str(ntypes), "KNMATRIX": matrix(ntypes, par["kn"]), "ENMATRIX": matrix(ntypes, E_N),
        "ETMATRIX": matrix(ntypes, E_T), "MU0MATRIX": matrix(ntypes, 0.0), "MUMATRIX": matrix(ntypes, FRICTION),
        "THERMO": str(max(1, n_settle // 5)), "NSETTLE": str(n_settle),
        "FLOORINDEX": str(3 * ntypes + 2), "LIDINDEX": str(3 * ntypes + 3),
        "PROBEINTERVAL": str(PROBE_INTERVAL), "LOADINTERVAL": str(PROBE_INTERVAL * par["substeps"]),
        "UEND": fmt(par["uEnd"]), "TRAMP": fmt(par["tRamp"]), "TEND": fmt(par["tEnd"]),
        "SNAPEVERY": str(round(SNAP_TIME / par["demDt"])), "SNAPTIME": fmt(SNAP_TIME),
        "FLOWDT": fmt(FLOW_DT), "WRITEINTERVAL": str(coupled_steps), "PROBES": " ".join(probes),
        "DRAG": par["drag"],
        "DRAGNOTE": ("ErgunWenYu with each particle's own diameter (the thesis' basic Ergun, Ch5): "
                     "denseDemFoam gives the drag fix no local Sauter mean yet, so the polydisperse laws "
                     "would run with y_i = 1 (see the tutorial README)") if ntypes > 1 else
                    "thesis default drag, Ergun (phi > 0.2) / Wen-Yu",
    }
    for root, _, files in os.walk(template):
        rel = os.path.relpath(root, template)
        os.makedirs(os.path.join(outdir, rel), exist_ok=True)
        for f in files:
            with open(os.path.join(root, f)) as fh:
                text = fh.read()
            text = re.sub(r"@([A-Z0-9]+)@", lambda m: tokens[m.group(1)], text)
            with open(os.path.join(outdir, rel, f), "w") as fh:
                fh.write(text)
    with open(os.path.join(outdir, "constant", "liggghts", "particles.data"), "w") as fh:
        fh.write("# %s: %d particles placed at random below y = %.4f m (tutorials/ch6-umf/umf.py)\n\n"
                 % (par["title"], len(placed), top))
        fh.write("%d atoms\n%d atom types\n\n" % (len(placed), ntypes))
        fh.write("0 %s xlo xhi\n0 %s ylo yhi\n0 %s zlo zhi\n\nAtoms\n\n" % (fmt(W), fmt(HC), fmt(D)))
        for a, (t, d, rho, x, y, z) in enumerate(placed, start=1):
            fh.write("%d %d %.6g %.6g %.9g %.9g %.9g\n" % (a, t, d, rho, x, y, z))
    par["fillHeight"] = top
    par["particles"] = total
    par["particleSteps"] = cost(par)
    with open(os.path.join(outdir, "caseParameters.json"), "w") as fh:
        json.dump(par, fh, indent=1)
    return par


# ----------------------------------------------------------------------------------------------- analysis

def read_columns(path, minimum):
    rows = []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#"):
                continue
            parts = line.split()
            if len(parts) < minimum:
                continue
            try:
                rows.append([float(v) for v in parts])
            except ValueError:
                continue
    return rows


def latest(path_pattern_dir, filename):
    """postProcessing/<fo>/<time>/<file>: the files of every start time, in time order, concatenated."""
    if not os.path.isdir(path_pattern_dir):
        raise SystemExit("umf.py: %s missing (did the run start?)" % path_pattern_dir)
    times = sorted(os.listdir(path_pattern_dir), key=float)
    return [os.path.join(path_pattern_dir, t, filename) for t in times
            if os.path.exists(os.path.join(path_pattern_dir, t, filename))]


def inlet_velocity(par, t):
    return par["uEnd"] * min(t / par["tRamp"], 1.0)


def settled_voidage(case_dir, par):
    """Gas fraction of the settled bed between 20% and 80% of its height (exact sphere-slab volumes)."""
    path = os.path.join(case_dir, "settled.dump")
    if not os.path.exists(path):
        return float("nan"), float("nan")
    spheres = []
    with open(path) as fh:
        lines = fh.readlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    for l in lines[start:]:
        q = l.split()
        if len(q) >= 6:
            spheres.append((float(q[3]), float(q[5])))   # y, radius
    solid = sum(4 / 3 * math.pi * r ** 3 for _, r in spheres)
    height = solid / (PHI_SETTLED * par["width"] * par["depth"])
    # bed surface: the height below which the solids would fill the box at the band's own fraction;
    # iterate the band once from the nominal height.
    def band(lo, hi):
        v = 0.0
        for y, r in spheres:
            a, b = max(lo, y - r), min(hi, y + r)
            if b > a:   # volume of the sphere slice between a and b
                v += math.pi * ((r * r * (b - a)) - ((b - y) ** 3 - (a - y) ** 3) / 3.0)
        return v / ((hi - lo) * par["width"] * par["depth"])
    for _ in range(3):
        phi = band(0.2 * height, 0.8 * height)
        height = solid / (phi * par["width"] * par["depth"])
    return 1.0 - phi, height


def species_heights(path):
    """Mean height [m] and count of each atom type in a LIGGGHTS dump (columns id type x y z radius)."""
    sums = {}
    with open(path) as fh:
        lines = fh.readlines()
    step = int(lines[1].split()[0])
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    for l in lines[start:]:
        q = l.split()
        if len(q) >= 6:
            t = int(q[1])
            c = sums.setdefault(t, [0, 0.0])
            c[0] += 1
            c[1] += float(q[3])
    return step, {t: c[1] / c[0] for t, c in sums.items()}


def height_indices(case_dir, par):
    """Height index of each species, thesis Eq. 6.15: eta_i(t) = h_i(t) / sum_j x_j h_j(0) - 1, with h the
    species' mean particle height, x the mass fractions and 0 the settled bed; over the snapshots."""
    settled = os.path.join(case_dir, "settled.dump")
    if len(par["species"]) < 2 or not os.path.exists(settled):
        return []
    _, h0 = species_heights(settled)
    x = [s["massFraction"] for s in par["species"]]
    ref = sum(xi * h0.get(t + 1, 0.0) for t, xi in enumerate(x))
    snaps = []
    for f in os.listdir(case_dir):
        m = re.match(r"snap\.(\d+)\.dump$", f)
        if m:
            snaps.append((int(m.group(1)), os.path.join(case_dir, f)))
    n_settle = round(par["settle"] / par["demDt"])
    rows = [[0.0] + [h0[t + 1] / ref - 1 for t in range(len(x))]]
    for step, f in sorted(snaps):
        if step <= n_settle:   # the settled bed itself is the first row
            continue
        _, h = species_heights(f)
        rows.append([(step - n_settle) * par["demDt"]] + [h.get(t + 1, float("nan")) / ref - 1 for t in range(len(x))])
    return rows


def fit_packed_branch(u, dp):
    """Least squares dp = a U + b U^2 (no constant: no pressure drop without flow)."""
    s11 = sum(x ** 2 for x in u)
    s12 = sum(x ** 3 for x in u)
    s22 = sum(x ** 4 for x in u)
    r1 = sum(x * y for x, y in zip(u, dp))
    r2 = sum(x ** 2 * y for x, y in zip(u, dp))
    det = s11 * s22 - s12 ** 2
    return (r1 * s22 - r2 * s12) / det, (s11 * r2 - s12 * r1) / det


def branch_meets(a, b, level):
    """The velocity where a U + b U^2 reaches `level` (the positive root)."""
    if abs(b) < 1e-12 * max(abs(a), 1.0):
        return level / a
    disc = a * a + 4 * b * level
    return (-a + math.sqrt(disc)) / (2 * b) if disc >= 0 else float("nan")


def check():
    """Checks of the generator's and the analysis' arithmetic against independent numbers; exit 1 on failure."""
    failures = []

    def expect(what, got, want, tol):
        ok = abs(got - want) <= tol * abs(want)
        print("%-62s %10.5g  expected %10.5g (%s%%)  %s" % (what, got, want, "%.2g" % (100 * tol),
                                                             "ok" if ok else "FAIL"))
        if not ok:
            failures.append(what)
    # Ergun U_mf at eps 0.40 of cases.md §8.1 (rho_p 2526): 0.838 / 1.228 / 1.519 m/s
    for d, want in ((1.5e-3, 0.838), (2.5e-3, 1.228), (3.5e-3, 1.519)):
        expect("Ergun U_mf, %.1f mm, 2526 kg/m^3" % (1e3 * d), ergun_umf(d, 2526.0), want, 1e-3)
    # Sauter mean of Case I (equal densities would give 1/(0.5/1.5 + 0.5/2.5) = 1.875 mm)
    expect("Sauter mean diameter, Case I [mm]", 1e3 * sauter(CASES["case1"][1]), 1.875, 2e-3)
    # contact time of cases.md §8.3: 1.5 mm at 9000 N/m 4.95e-5 s, 2.5 mm at 5000 N/m 1.43e-4 s
    expect("contact time 1.5 mm, k_n 9000 [s]", contact_time(1.5e-3, 2526.0, 9000.0), 4.95e-5, 5e-3)
    expect("contact time 2.5 mm, k_n 5000 [s]", contact_time(2.5e-3, 2526.0, 5000.0), 1.43e-4, 5e-3)
    # the fit: an exact Ergun branch up to U_mf and a flat plateau gives back U_mf and the coefficients
    A, B = ergun_coefficients(2.5e-3, 0.42)
    H, W = 0.04, 590.0
    umf = branch_meets(A * H, B * H, W)
    u = [0.005 * k for k in range(1, 400) if A * H * 0.005 * k + B * H * (0.005 * k) ** 2 < 0.7 * W]
    a, b = fit_packed_branch(u, [A * H * x + B * H * x * x for x in u])
    expect("fit: viscous coefficient a [Pa s/m]", a, A * H, 1e-9)
    expect("fit: inertial coefficient b [Pa s^2/m^2]", b, B * H, 1e-9)
    expect("fit: U_mf of an Ergun bed at eps 0.42 [m/s]", branch_meets(a, b, W), umf, 1e-9)
    # placement: no overlaps, every particle inside the box, the counts of the variant
    par = case_parameters("case6", "smoke")
    placed, top = place_particles(par)
    worst = min(math.dist(p[3:], q[3:]) / (0.5 * (p[1] + q[1])) for i, p in enumerate(placed) for q in placed[i + 1:])
    expect("placement: smallest centre distance / (r_a + r_b)", worst if worst < 1.02 else 1.02, 1.02, 1e-9)
    inside = all(p[1] / 2 <= p[3] <= par["width"] - p[1] / 2 and p[1] / 2 <= p[4] <= top and
                 p[1] / 2 <= p[5] <= par["depth"] - p[1] / 2 for p in placed)
    expect("placement: particles inside the box (1 = all)", 1.0 if inside else 0.0, 1.0, 0)
    expect("placement: particle count", len(placed), sum(s["count"] for s in par["species"]), 0)
    if failures:
        raise SystemExit("umf.py check: %d FAILED: %s" % (len(failures), "; ".join(failures)))
    print("umf.py check: all passed")


def analyse(case_dir, outdir):
    with open(os.path.join(case_dir, "caseParameters.json")) as fh:
        par = json.load(fh)
    name = par["case"]
    mass = None
    with open(os.path.join(case_dir, "log.liggghts")) as fh:
        for line in fh:
            if line.startswith("BED "):
                mass = float(line.split()[4])
    if mass is None:
        raise SystemExit("umf.py: no 'BED' line in %s/log.liggghts" % case_dir)
    A = par["width"] * par["depth"]
    rho_p = par["meanDensity"]
    weight = mass * GRAVITY * (1 - GAS_DENSITY / rho_p) / A    # bed weight per area, buoyancy removed [Pa]
    head = GAS_DENSITY * GRAVITY * par["column"]              # gas head between inlet and outlet [Pa]
    nx = round(par["width"] / par["cell"])

    series = []
    for path in latest(os.path.join(case_dir, "postProcessing", "bottomRows"), "p"):
        for row in read_columns(path, 1 + 2 * nx):
            t = row[0]
            p1 = sum(row[1:1 + nx]) / nx
            p2 = sum(row[1 + nx:1 + 2 * nx]) / nx
            series.append([t, inlet_velocity(par, t), 1.5 * p1 - 0.5 * p2 - head])
    faces = {}
    for path in latest(os.path.join(case_dir, "postProcessing", "inletPressure"), "surfaceFieldValue.dat"):
        for row in read_columns(path, 2):
            faces[round(row[0], 9)] = row[1] - head
    for s in series:
        s.append(faces.get(round(s[0], 9), float("nan")))
    if len(series) < 4:
        raise SystemExit("umf.py: %s: only %d pressure samples" % (case_dir, len(series)))

    hold0 = par["tRamp"] + par["holdSkip"]
    hold = [s for s in series if s[0] >= hold0 - 1e-12] or series[-1:]
    plateau = sum(s[2] for s in hold) / len(hold)
    face_hold = [s[3] for s in hold if not math.isnan(s[3])]
    face = sum(face_hold) / len(face_hold) if face_hold else float("nan")
    # least squares dp = a U + b U^2 over the packed branch (U > 4% of the end velocity, dp < 0.7 W)
    packed = [s for s in series if s[0] <= par["tRamp"] and s[1] > 0.04 * par["uEnd"] and s[2] < 0.7 * weight]
    if len(packed) < 3:   # the smoke run: no packed branch below 0.7 W, use all of the ramp
        packed = [s for s in series if s[0] <= par["tRamp"] and s[1] > 0]
    a, b = fit_packed_branch([s[1] for s in packed], [s[2] for s in packed])
    umf = branch_meets(a, b, plateau)
    umf_weight = branch_meets(a, b, weight)   # with the full bed weight instead of the measured plateau

    # wall loads over the hold (DEM time = gas time + settling time)
    walls = float("nan")
    loads = read_columns(os.path.join(case_dir, "wallLoad.dat"), 3) if os.path.exists(
        os.path.join(case_dir, "wallLoad.dat")) else []
    loads = [l for l in loads if l[0] >= par["settle"] + hold0 - 1e-9]
    if loads:
        walls = sum(l[1] + l[2] for l in loads) / len(loads) / A
    balance = (face + walls - weight) / weight
    eps, bed_height = settled_voidage(case_dir, par)
    wall_time = float("nan")
    tfile = os.path.join(case_dir, "wallTime")
    if os.path.exists(tfile):
        with open(tfile) as fh:
            wall_time = float(fh.read().split()[0])
    # CPU time of the solver (OpenFOAM's ExecutionTime; the machine may be shared, wallTime is the clock)
    cpu_time = float("nan")
    log = os.path.join(case_dir, "log.denseDemFoam")
    if os.path.exists(log):
        with open(log) as fh:
            for line in fh:
                if line.startswith("ExecutionTime"):
                    cpu_time = float(line.split()[2])
    # the Ergun/Cheung/geometric-mean prediction of the toolkit's CLI for this composition
    pred = cli_prediction(par)

    res = dict(case=name, title=par["title"], variant=par["variant"], umf=umf, umfWeight=umf_weight,
               plateau=plateau, weight=weight, plateauOverWeight=plateau / weight - 1, faceDrop=face,
               wallLoad=walls, momentumBalance=balance, a=a, b=b, packedPoints=len(packed),
               holdPoints=len(hold), voidage=eps, bedHeight=bed_height, mass=mass,
               particles=par["particles"], particleSteps=par["particleSteps"], wallTime=wall_time,
               rate=par["particleSteps"] / wall_time if wall_time > 0 else float("nan"), cpuTime=cpu_time,
               cpuRate=par["particleSteps"] / cpu_time if cpu_time > 0 else float("nan"),
               umfPredicted=pred, umfErgunSauter=par["ergunUmfSauter"], sauterDiameter=par["sauterDiameter"],
               thesisMeasured=par["thesisMeasured"], thesisPredicted=par["thesisPredicted"],
               kn=par["kn"], demDt=par["demDt"], uEnd=par["uEnd"], tRamp=par["tRamp"], tEnd=par["tEnd"],
               width=par["width"], height=par["height"], depth=par["depth"],
               species=par["species"])
    os.makedirs(outdir, exist_ok=True)
    seg = height_indices(case_dir, par)
    labels = ["%gmm" % (1e3 * s["diameter"]) for s in par["species"]]
    if seg:
        res["heightIndexEnd"] = {lab: seg[-1][k + 1] for k, lab in enumerate(labels)}
        res["heightIndexTime"] = seg[-1][0]
        with open(os.path.join(outdir, "seg_%s.csv" % name), "w") as fh:
            fh.write("t_s," + ",".join("eta_" + lab for lab in labels) + "\n")
            for row in seg:
                fh.write(",".join("%.6g" % v for v in row) + "\n")
    with open(os.path.join(outdir, "dp_%s.csv" % name), "w") as fh:
        fh.write("t_s,U_m_per_s,dp_distributor_Pa,dp_inlet_face_Pa\n")
        for s in series:
            fh.write("%.6g,%.6g,%.6g,%.6g\n" % tuple(s))
    with open(os.path.join(outdir, "%s.json" % name), "w") as fh:
        json.dump(res, fh, indent=1)
    print("%-6s U_mf %.3f m/s (thesis measured %.2f, CLI prediction %.3f); plateau %+.1f%% of the weight, "
          "momentum balance %+.2f%%, eps_settled %.3f, %d particles, %.0f s"
          % (name, umf, par["thesisMeasured"], pred, 100 * res["plateauOverWeight"], 100 * balance, eps,
             par["particles"], wall_time))
    return res


def cli_prediction(par):
    """U_mf from `denseBed umf` (Ergun, eps_mf 0.4; Cheung for two species, geometric mean for three)."""
    exe = os.path.join(os.environ.get("DENSEBED_BUILD", os.path.join(HERE, "..", "..", "build")), "bin", "denseBed")
    sp = par["species"]
    cmd = [exe, "umf", "--csv", "--diameter", ",".join(repr(s["diameter"]) for s in sp),
           "--density", ",".join(repr(s["density"]) for s in sp)]
    if len(sp) > 1:
        cmd += ["--fraction", ",".join(repr(s["massFraction"]) for s in sp)]
    try:
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip().splitlines()
    except (OSError, subprocess.CalledProcessError) as e:
        print("umf.py: `%s` failed (%s%s); no CLI prediction"
              % (" ".join(cmd), e, getattr(e, "stderr", "") or ""), file=sys.stderr)
        return float("nan")
    header = out[0].split(",")
    row = out[-1].split(",")
    col = next((i for i, h in enumerate(header) if h.lower().startswith("umf")), len(header) - 1)
    try:   # counted from the end: the rule column may hold a comma
        return float(row[col - len(header)])
    except ValueError:
        return float("nan")


SUMMARY_ROWS = [
    # (quantity pattern, key in the per-case json, unit)
    ("umf_%s", "umf", "m/s"),
    ("umf_weight_%s", "umfWeight", "m/s"),
    ("umf_predicted_%s", "umfPredicted", "m/s"),
    ("plateau_over_weight_%s", "plateauOverWeight", "1"),
    ("momentum_balance_%s", "momentumBalance", "1"),
    ("eps_settled_%s", "voidage", "1"),
    ("particles_%s", "particles", "1"),
    ("wall_time_%s", "wallTime", "s"),
    ("cpu_time_%s", "cpuTime", "s"),
    ("particle_steps_per_cpu_s_%s", "cpuRate", "1/s"),
]


def summary(outdir):
    results = {}
    for name in ORDER:
        path = os.path.join(outdir, "%s.json" % name)
        if os.path.exists(path):
            with open(path) as fh:
                results[name] = json.load(fh)
    if not results:
        raise SystemExit("umf.py: no per-case results in %s" % outdir)
    with open(os.path.join(outdir, "summary.csv"), "w") as fh:
        fh.write("quantity,value,unit\n")
        for pattern, key, unit in SUMMARY_ROWS:
            for name, r in results.items():
                v = r.get(key, float("nan"))
                fh.write("%s,%s,%s\n" % (pattern % name, ("%.6g" % v) if isinstance(v, float) else v, unit))
        for name, r in results.items():   # Eq. 6.15 height index of each species at the end of the hold
            for lab, v in sorted(r.get("heightIndexEnd", {}).items()):
                fh.write("height_index_%s_%s,%.6g,1\n" % (lab, name, v))
        total = [r["wallTime"] for r in results.values()]
        fh.write("wall_time_total,%.6g,s\n" % sum(total))
        fh.write("cpu_time_total,%.6g,s\n" % sum(r.get("cpuTime", float("nan")) for r in results.values()))
        steps = sum(r["particleSteps"] for r in results.values())
        fh.write("particle_steps_total,%.6g,1\n" % steps)
    missing = [n for n in ORDER if n not in results]
    print("wrote %s (%d of %d beds%s)" % (os.path.join(outdir, "summary.csv"), len(results), len(ORDER),
                                           "; missing " + " ".join(missing) if missing else ""))


def project(outdir):
    """Projected CPU time of the full variant and of the thesis-size bed (30 x 1.5 cm, 30 cm settled, as
    the Ch6 experiments) for each bed, at the particle-steps per CPU second measured in OUTDIR."""
    print("projection from the CPU rates measured in %s (one core)" % outdir)
    print("%-6s %12s %11s %12s %10s %12s %10s" % ("case", "rate [1/s]", "N full", "full [p-st]", "full [h]",
                                                   "N thesis", "thesis [h]"))
    tot_full = tot_thesis = 0.0
    rows = []
    for name in ORDER:
        path = os.path.join(outdir, "%s.json" % name)
        if not os.path.exists(path):
            continue
        with open(path) as fh:
            r = json.load(fh)
        rate = r.get("cpuRate", float("nan"))
        full = case_parameters(name, "full")
        thesis = dict(full)
        scale = (0.30 * 0.015 * 0.30) / (full["width"] * full["depth"] * full["height"])
        n_full = sum(s["count"] for s in full["species"])
        n_thesis = n_full * scale
        c_full = cost(full)
        c_thesis = c_full * scale
        tot_full += c_full / rate
        tot_thesis += c_thesis / rate
        rows.append((name, rate, n_full, c_full, c_full / rate / 3600, n_thesis, c_thesis / rate / 3600))
        print("%-6s %12.3g %11d %12.3g %10.2f %12.0f %10.1f" % rows[-1])
    print("total: full variant %.2f h, thesis-size beds %.0f h of one core" % (tot_full / 3600, tot_thesis / 3600))
    with open(os.path.join(outdir, "projection.csv"), "w") as fh:
        fh.write("case,cpu_rate_particle_steps_per_s,particles_full,particle_steps_full,cpu_hours_full,"
                 "particles_thesis_bed,cpu_hours_thesis_bed\n")
        for row in rows:
            fh.write("%s,%.4g,%d,%.4g,%.4g,%.0f,%.4g\n" % row)


def markdown(outdir):
    """The results of OUTDIR as a markdown table (the README's)."""
    print("| bed | U_mf [m/s] | thesis measured | rel. error | `umf_weight` | Ergun/Cheung (`denseBed umf`) "
          "| plateau/weight − 1 | momentum balance | ε settled | N | wall [s] | CPU [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    labels = {"1.5mm": "1.5 mm", "2.5mm": "2.5 mm", "3.5mm": "3.5 mm", "case1": "Case I", "case2": "Case II",
              "case3": "Case III", "case4": "Case IV", "case5": "Case V", "case6": "Case VI"}
    for name in sorted(ORDER, key=lambda n: list(labels).index(n)):
        path = os.path.join(outdir, "%s.json" % name)
        if not os.path.exists(path):
            print("| %s | not run | %.2f | | | | | | | | | |" % (labels[name], CASES[name][2]))
            continue
        with open(path) as fh:
            r = json.load(fh)
        print("| %s | %.3f | %.2f | %+.1f%% | %.3f | %.3f | %+.1f%% | %+.1f%% | %.3f | %d | %.0f | %.0f |" % (
            labels[name], r["umf"], r["thesisMeasured"], 100 * (r["umf"] / r["thesisMeasured"] - 1), r["umfWeight"],
            r["umfPredicted"], 100 * r["plateauOverWeight"], 100 * r["momentumBalance"], r["voidage"],
            r["particles"], r["wallTime"], r.get("cpuTime", float("nan"))))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("list")
    a.add_argument("--variant", default="quick", choices=sorted(VARIANTS))
    a.add_argument("--rate", type=float, default=7e6, help="particle-steps per second for the estimate")
    a = sub.add_parser("generate")
    a.add_argument("case", choices=ORDER)
    a.add_argument("dir")
    a.add_argument("--variant", default="quick", choices=sorted(VARIANTS))
    a = sub.add_parser("analyse")
    a.add_argument("dir")
    a.add_argument("outdir")
    a = sub.add_parser("summary")
    a.add_argument("outdir")
    a = sub.add_parser("project")
    a.add_argument("outdir")
    a = sub.add_parser("table")
    a.add_argument("outdir")
    sub.add_parser("check")
    args = ap.parse_args()
    if args.cmd == "list":
        total = 0.0
        print("%-6s %7s %6s %9s %8s %6s %6s %10s %8s" % ("case", "N", "k_n", "DEM dt", "U_end", "t_ramp",
                                                         "t_end", "p-steps", "est. s"))
        for name in ORDER:
            p = case_parameters(name, args.variant)
            n = sum(s["count"] for s in p["species"])
            c = cost(p)
            total += c
            print("%-6s %7d %6.0f %9.3g %8.3f %6.3f %6.3f %10.3g %8.0f" % (name, n, p["kn"], p["demDt"], p["uEnd"],
                                                                         p["tRamp"], p["tEnd"], c, c / args.rate))
        print("total %.3g particle-steps, %.0f s at %.3g particle-steps/s" % (total, total / args.rate, args.rate))
    elif args.cmd == "generate":
        p = generate(args.case, args.dir, args.variant)
        print("%s: %s, %d particles, k_n %g N/m, DEM step %.4g s (t_c/%.1f), ramp to %.3f m/s in %.3f s, "
              "end %.3f s" % (args.dir, p["title"], p["particles"], p["kn"], p["demDt"], p["tcFraction"],
                              p["uEnd"], p["tRamp"], p["tEnd"]))
    elif args.cmd == "analyse":
        analyse(args.dir, args.outdir)
    elif args.cmd == "summary":
        summary(args.outdir)
    elif args.cmd == "project":
        project(args.outdir)
    elif args.cmd == "table":
        markdown(args.outdir)
    elif args.cmd == "check":
        check()


if __name__ == "__main__":
    main()
