#!/usr/bin/env python3
"""np = 1 against np = 2 for denseDemFoam (issue #4 Deliver 1, tests #4.5 / #10.2; docs/parallel.md).

Usage: run_mpi_dem.py <bin dir> [end time, s]

The case demBubbling/ (2185 glass spheres of 2.5 mm, read from a data file with fixed ids, in a
0.05 x 0.10 x 0.015 m pseudo-2D bed of 10 x 20 x 1 cells of 5 mm, bed top 0.06 m, 1.4 m/s upflow, flow step
1e-4 s, 20 DEM steps per flow step) runs serial and as decomposePar + mpirun -np 2 denseDemFoam -parallel +
reconstructPar, the gas (OpenFOAM) and the particles (LIGGGHTS `processors`) cut differently:

  divided kernel, one diameter, ErgunWenYu drag:
    gas-x/dem-y   gas cut vertically at x = 0.025 m (simple), particles horizontally at y = 0.05 m (through
                  the bed): near the crossing a particle's DEM rank and its gas rank differ
    gas-y/dem-x   gas cut horizontally at y = 0.03 m (manual, through the bed), particles at x = 0.025 m
    gas-x/dem-x   both cut at x = 0.025 m (matching cuts)
    restart       gas-x/dem-y again, stopped at half time and restarted from processor*/<t/2> and the
                  case's <t/2>/liggghts.restart (one file per case, not per processor)
  diffused kernel (sigma = d), 2.0 mm spheres below y = 0.03 m and 2.5 mm above, BeetstraPolydisperse drag
  (the local Sauter mean goes back to the particles too):
    gas-y/dem-x
  idealGas-binary: the diffused-binary case with equationOfState idealGas at 101325 Pa (each particle's
  drag gets its cells' gas density, sent back with the Sauter mean):
    gas-y/dem-x
  conservative: divided, momentumExchange conservative, the solver's default (the drag force frozen over
  the sub-cycle from the mapped K and v; docs/cfd-dem.md); every other variant names semiImplicit in the
  case, the mode its tolerances were measured with:
    gas-x/dem-y
  limiter: divided, minVoidFraction 0.6, so that the overfull-cell limiter acts in the bed:
    gas-x/dem-y   in parallel it redistributes inside each processor's cells (not across a processor face),
                  so the fields differ from serial near the cut (reported, not checked); checked: the solids
                  of the written alpha, sum (1 - alpha) V, equal the particles' volume to 1e-12 in both runs;
                  with purgeWrite 1 the half-time directory is gone, also <case>/<t/2> of the parallel run
                  (its DEM files)
  graded mesh: the same case on a graded mesh stops at start-up with the message that -parallel needs a
  uniform Cartesian mesh (a serial run takes any mesh)

Checks, each np = 2 run against its serial run, at half time and at the end (ctest: 0.02 s, 200 flow
steps, 4000 DEM steps; the particles migrate between the DEM ranks only in the second half): the gas
fields alpha, U, p, Ksl, Us (max |difference| <= field tolerance x max |serial field|), every particle's
position (max |difference| <= position tolerance) and velocity (reported), the particle count and sum d^3
(identical), and in every flow-step line of every log: the particle count unchanged and
|mapped/particle volume - 1| <= 1e-12. Also: both gas subdomains hold solids, particles migrated between
the DEM ranks (the per-rank counts in the log change), some particles went to both gas ranks, and no
liggghts.restart lies in processor*/.

Tolerances: the DEM is chaotic, so a round-off difference grows. Since the tangential contact history is
kept through neighbour-list builds (22 December, evening) it grows about 1000x from 0.01 to 0.02 s here
(3e-12 to 6e-9 m; 1.7e-9 to 1.2e-5 of Us; conservative 5e-12 to 3e-6 m), so the tight check is made at
half time (TOLERANCES), where a wrong exchange still shows at once (ids numbered by create_atoms, which
differ between decompositions, gave 6 cm after 20 flow steps), and the end, after the migrations, gets a
gross check (AT_END: 1e-4 m and 1e-2). divided and conservative at half time: 1e-9 m and 1e-6 of the field
(measured at 0.01 s: at most 6.4e-12 m and 1.7e-9). diffused: 1e-6 m and 1e-4: its Gaussian is cut off at
3 sigma, so a cell whose centre sits at the cut-off gets 1.1% weight or none, and the serial run's cell
centres (OpenFOAM's, from the points) and the parallel run's (the lattice's) differ in the last bit: a
flip at one cut-off gave 2.8e-7 m and 1.9e-5 of Us at 0.02 s in another decomposition (docs/parallel.md).
Prints the measured differences and PASS or FAIL."""
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import mpicase  # noqa: E402
from run_mpi import environment, sh  # noqa: E402  (the MPI environment and the logged run of the TFM/MFM test)

FIELDS = ("alpha", "U", "p", "Ksl", "Us")
TOLERANCES = {"divided": (1e-9, 1e-6), "diffused-binary": (1e-6, 1e-4), "idealGas-binary": (1e-6, 1e-4),
              "conservative": (1e-9, 1e-6)}  # (position [m], field [-]) at half time
AT_END = {k: (max(p, 1e-4), max(f, 1e-2)) for k, (p, f) in TOLERANCES.items()}  # at the end: a gross check
CELL_VOLUME = 0.005 * 0.005 * 0.015
HEADER = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"


def edit(path, old, new):
    s = open(path).read()
    if old not in s:
        raise RuntimeError("%s: '%s' not found (the case template changed?)" % (path, old))
    open(path, "w").write(s.replace(old, new))


def set_end(case, end, start_latest=False):
    cd = os.path.join(case, "system", "controlDict")
    s = re.sub(r"(?m)^endTime\s+\S+;", "endTime         %g;" % end, open(cd).read())
    s = re.sub(r"(?m)^writeInterval\s+\S+;", "writeInterval   %d;" % round(end / 2 / 1e-4), s)
    if start_latest:
        s = re.sub(r"(?m)^startFrom\s+\S+;", "startFrom       latestTime;", s)
    open(cd, "w").write(s)


def make_variant(case, variant):
    script = os.path.join(case, "constant", "liggghts", "in.liggghts")
    props = os.path.join(case, "constant", "couplingProperties")
    if variant in ("diffused-binary", "idealGas-binary"):
        edit(props, "voidFractionKernel  divided;", "voidFractionKernel  diffused;\nkernelBandwidth     1;")
        edit(props, "dragModel           ErgunWenYu;", "dragModel           BeetstraPolydisperse;")
        edit(script, "set group all diameter 0.0025 density 2526\n",
             "set group all diameter 0.0025 density 2526\n"
             "region lower block INF INF INF 0.03 INF INF units box\n"
             "set region lower diameter 0.002 density 2526\n")
        if variant == "idealGas-binary":
            edit(props, "gasDensity          1.2;", "equationOfState     idealGas;")
            pfile = os.path.join(case, "0", "p")
            with open(pfile) as f:
                text = f.read()
            with open(pfile, "w") as f:
                f.write(text.replace("uniform 0;", "uniform 101325;"))
    elif variant == "conservative":
        edit(props, "momentumExchange    semiImplicit;", "momentumExchange    conservative;")
    elif variant == "limiter":
        edit(props, "minVoidFraction     0.3;", "minVoidFraction     0.6;")
        edit(os.path.join(case, "system", "controlDict"), "purgeWrite      0;", "purgeWrite      1;")


def write_particles(case):
    """constant/liggghts/particles.data: the 19 x 23 x 5 simple-cubic lattice (spacing 2.6 mm) of the
    denseDemFoam restart case, ids in lattice order, the same for every decomposition."""
    rows = []
    for k in range(5):
        for j in range(23):
            for i in range(19):
                rows.append("%d 1 0.0025 2526 %.17g %.17g %.17g"
                            % (len(rows) + 1, (i + 0.5) * 0.0026, (j + 0.5) * 0.0026, (k + 0.5) * 0.0026))
    open(os.path.join(case, "constant", "liggghts", "particles.data"), "w").write(
        "LIGGGHTS data file (run_mpi_dem.py)\n\n%d atoms\n1 atom types\n\n0 0.05 xlo xhi\n0 0.1 ylo yhi\n"
        "0 0.015 zlo zhi\n\nAtoms\n\n%s\n" % (len(rows), "\n".join(rows)))


def decompose(case, gas, dem):
    """gas: 'x' (simple, cut at x = 0.025 m) or 'y' (manual, cut at y = 0.03 m); dem: LIGGGHTS processors."""
    d = os.path.join(case, "system", "decomposeParDict")
    if gas == "x":
        body = "method simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n"
    else:
        # blockMesh numbers the 10 x 20 cells i + 10 j; rows j >= 6 (y > 0.03 m) go to processor 1.
        procs = [1 if c // 10 >= 6 else 0 for c in range(200)]
        open(os.path.join(case, "constant", "cellDecomposition"), "w").write(
            HEADER % ("labelList", "cellDecomposition") + "%d\n(\n%s\n)\n" % (len(procs), "\n".join(map(str, procs))))
        body = "method manual;\nmanualCoeffs { dataFile \"cellDecomposition\"; }\n"
    open(d, "w").write(HEADER % ("dictionary", "decomposeParDict") + "numberOfSubdomains 2;\n" + body)
    script = os.path.join(case, "constant", "liggghts", "in.liggghts")
    p = "processors 2 1 1" if dem == "x" else "processors 1 2 1"
    edit(script, "\nread_data", "\n" + p + "\nread_data")
    edit(script, "\nread_restart", "\n" + p + "\nread_restart")


def particles(path):
    out = {}
    for line in open(path):
        w = line.split()
        if len(w) == 9 and w[0].isdigit():
            out[int(w[0])] = [float(x) for x in w[2:]]
    return out


limited = []  # limiter cells of every flow-step line read by log_lines, for the limiter variant


def log_lines(log):
    """(particle counts, volume errors, per-rank (min, max) counts, copies sent) of the flow-step lines."""
    counts, errors, shares, copies = [], [], [], []
    for line in open(log):
        m = re.match(r"DEM: \d+ steps, (\d+) particles;.*, limiter (\d+) cells, mapped/particle volume - 1 = (\S+);",
                     line)
        if m:
            counts.append(int(m.group(1)))
            errors.append(float(m.group(3)))
            limited.append(int(m.group(2)))
        m = re.match(r"\s+parallel: particles per DEM rank (\d+) \.\. (\d+), copies sent to gas ranks (\d+)", line)
        if m:
            shares.append((int(m.group(1)), int(m.group(2))))
            copies.append(int(m.group(3)))
    return counts, errors, shares, copies


def main():
    bindir = os.path.abspath(sys.argv[1])
    end = float(sys.argv[2]) if len(sys.argv) > 2 else 0.02
    exe = os.path.join(bindir, "denseDemFoam")
    env = environment(bindir)
    tend = "%g" % end
    half = "%g" % (end / 2)
    work = tempfile.mkdtemp(prefix="mpidem-")
    ok = True
    print("denseDemFoam np = 1 against np = 2: %d flow steps to t = %s s; tolerances (positions [m], fields "
          "[x max |field|]): %s; mapped volume 1e-12" % (round(end / 1e-4), tend, TOLERANCES))
    try:
        template = os.path.join(work, "template")
        shutil.copytree(os.path.join(HERE, "demBubbling"), template)
        set_end(template, end)
        write_particles(template)
        if not sh(["blockMesh"], template, env, "log.blockMesh"):
            return False
        runs = [("divided", "serial", None), ("divided", "gas-x/dem-y", ("x", "y")),
                ("divided", "gas-y/dem-x", ("y", "x")), ("divided", "gas-x/dem-x", ("x", "x")),
                ("divided", "restart", ("x", "y")),
                ("diffused-binary", "serial", None), ("diffused-binary", "gas-y/dem-x", ("y", "x")),
                ("idealGas-binary", "serial", None), ("idealGas-binary", "gas-y/dem-x", ("y", "x")),
                ("conservative", "serial", None), ("conservative", "gas-x/dem-y", ("x", "y")),
                ("limiter", "serial", None), ("limiter", "gas-x/dem-y", ("x", "y"))]
        cases = {}
        for variant, name, cut in runs:
            case = os.path.join(work, variant + "-" + name.replace("/", "-"))
            shutil.copytree(template, case)
            make_variant(case, variant)
            t0 = time.time()
            if cut is None:
                good = sh([exe], case, env, "log.denseDemFoam")
            else:
                decompose(case, *cut)
                good = sh(["decomposePar"], case, env, "log.decomposePar")
                par = ["mpirun", "-np", "2", exe, "-parallel"]
                if good and name == "restart":
                    set_end(case, end / 2)
                    good = sh(par, case, env, "log.denseDemFoam.first")
                    set_end(case, end, start_latest=True)
                    good = good and sh(par, case, env, "log.denseDemFoam")
                    if good and "DEM resumed from" not in open(os.path.join(case, "log.denseDemFoam")).read():
                        print("FAIL: %s: the second run did not resume the DEM" % name)
                        ok = False
                    here = os.path.isfile(os.path.join(case, half, "liggghts.restart"))
                    stray = [p for p in ("processor0", "processor1")
                             if os.path.exists(os.path.join(case, p, half, "liggghts.restart"))]
                    print("%s: %s/liggghts.restart in the case: %s; in processor*/: %s"
                          % (name, half, "yes" if here else "NO", " ".join(stray) if stray else "none"))
                    ok &= here and not stray
                else:
                    good = good and sh(par, case, env, "log.denseDemFoam")
                good = good and sh(["reconstructPar"], case, env, "log.reconstructPar")
            if not good:
                return False
            if "\nEnd" not in open(os.path.join(case, "log.denseDemFoam")).read():
                print("FAIL: no End in %s/log.denseDemFoam" % case)
                return False
            cases[(variant, name)] = case
            print("%s, %s ran in %.1f s" % (variant, name, time.time() - t0))

        for (variant, name), case in cases.items():
            counts, errors, shares, copies = log_lines(os.path.join(case, "log.denseDemFoam"))
            if name == "restart":
                c1, e1, s1, k1 = log_lines(os.path.join(case, "log.denseDemFoam.first"))
                counts, errors, shares, copies = c1 + counts, e1 + errors, s1 + shares, k1 + copies
            if variant == "limiter":
                continue  # checked below
            worst = max(errors) if errors else float("inf")
            good = len(counts) >= round(end / 1e-4) and len(set(counts)) == 1 and worst <= 1e-12
            line = "%s, %s: %d flow steps, %s particles, largest |mapped/particle volume - 1| %.2e" % (
                variant, name, len(counts), "/".join(map(str, sorted(set(counts)))), worst)
            if name != "serial":
                migrated = len(set(shares)) > 1
                straddle = max(copies) - counts[0] if copies else 0
                line += "; per-rank DEM counts %d..%d over the run (%s); up to %d particles sent to both gas ranks" % (
                    min(s[0] for s in shares), max(s[1] for s in shares),
                    "particles migrated" if migrated else "NO MIGRATION", straddle)
                good = good and migrated and straddle > 0 and len(shares) == len(counts)
            print(line)
            ok &= good

        for name in ("serial", "gas-x/dem-y"):
            case = cases[("limiter", name)]
            del limited[:]
            log_lines(os.path.join(case, "log.denseDemFoam"))
            alpha = []
            if name == "serial":
                alpha, _ = mpicase.read_internal(os.path.join(case, tend, "alpha"))
            else:
                for p in ("processor0", "processor1"):
                    alpha += mpicase.read_internal(os.path.join(case, p, tend, "alpha"))[0]
            solids = sum(1.0 - a for a in alpha) * CELL_VOLUME
            volume = sum(4.0 / 3.0 * math.pi * a[6] ** 3 for a in particles(os.path.join(case, tend, "particles.dump")).values())
            err = abs(solids / volume - 1)
            print("limiter, %s: limiter acted in %d of %d flow steps (up to %d cells); sum (1 - alpha) V / particle "
                  "volume - 1 = %.2e at t = %s" % (name, sum(1 for c in limited if c > 0), len(limited),
                                                   max(limited) if limited else 0, err, tend))
            purged = not os.path.exists(os.path.join(case, half))
            print("    purgeWrite 1: %s/ %s" % (half, "removed" if purged else "STILL THERE: " + " ".join(
                sorted(os.listdir(os.path.join(case, half))))))
            ok &= err <= 1e-12 and max(limited) > 0 and purged
        d = mpicase.compare(os.path.join(cases[("limiter", "serial")], tend),
                            os.path.join(cases[("limiter", "gas-x/dem-y")], tend), FIELDS)
        print("    limiter, gas-x/dem-y: gas fields, max |np=1 - np=2| / max |np=1| (informative: local "
              "redistribution): " + ", ".join("%s %.2e" % (f, d[f][0] / d[f][1]) for f in FIELDS))

        # A graded mesh: -parallel refuses it at start-up, naming the requirement.
        graded = os.path.join(work, "graded")
        shutil.copytree(template, graded)
        edit(os.path.join(graded, "system", "blockMeshDict"), "simpleGrading (1 1 1)", "simpleGrading (1 2 1)")
        decompose(graded, "x", "y")
        stopped = sh(["blockMesh"], graded, env, "log.blockMesh") and sh(["decomposePar", "-force"], graded, env,
                                                                         "log.decomposePar")
        if stopped:
            with open(os.path.join(graded, "log.denseDemFoam"), "w") as out:
                r = subprocess.run(["mpirun", "-np", "2", exe, "-parallel"], cwd=graded, env=env, stdout=out,
                                   stderr=subprocess.STDOUT, timeout=300)
            text = open(os.path.join(graded, "log.denseDemFoam")).read()
            stopped = r.returncode != 0 and "needs a uniform Cartesian gas mesh" in text
        print("graded mesh, np = 2: %s" % ("stops with the uniform-mesh message" if stopped else "DID NOT STOP as expected"))
        ok &= stopped

        # at half time with the tolerances of TOLERANCES, at the end with those of AT_END (module docstring)
        for when, t, tolerances in (("half time", half, TOLERANCES), ("end", tend, AT_END)):
            for variant in ("divided", "diffused-binary", "idealGas-binary", "conservative"):
                ptol, ftol = tolerances[variant]
                serial = cases[(variant, "serial")]
                ref = particles(os.path.join(serial, t, "particles.dump"))
                for (v, name), case in cases.items():
                    if v != variant or name == "serial":
                        continue
                    # Both gas subdomains hold solids.
                    lows = []
                    for p in ("processor0", "processor1"):
                        a, _ = mpicase.read_internal(os.path.join(case, p, t, "alpha"))
                        lows.append(min(a))
                    par = particles(os.path.join(case, t, "particles.dump"))
                    same_ids = sorted(par) == sorted(ref)
                    dx = dv = 0.0
                    if same_ids:
                        for k, a in ref.items():
                            b = par[k]
                            dx = max(dx, max(abs(a[i] - b[i]) for i in range(3)))
                            dv = max(dv, max(abs(a[i] - b[i]) for i in range(3, 6)))
                    mass = sum(a[6] ** 3 for a in ref.values()), sum(a[6] ** 3 for a in par.values())
                    print("%s, %s, t = %s s (%s): %d / %d particles (same ids: %s), sum d^3 equal: %s; max |dx| %.3e m "
                          "(limit %g), max |dv| %.3e m/s; smallest void fraction of gas subdomain 0 / 1: %.3f / %.3f"
                          % (variant, name, t, when, len(ref), len(par), "yes" if same_ids else "NO",
                             "yes" if mass[0] == mass[1] else "NO", dx, ptol, dv, lows[0], lows[1]))
                    ok &= same_ids and mass[0] == mass[1] and dx <= ptol and max(lows) < 0.9
                    d = mpicase.compare(os.path.join(serial, t), os.path.join(case, t), FIELDS)
                    parts = []
                    for f in FIELDS:
                        diff, big = d[f]
                        rel = diff / big if big > 0 else (0.0 if diff == 0 else float("inf"))
                        parts.append("%s %.2e" % (f, rel))
                        ok &= rel <= ftol
                    print("    gas fields, max |np=1 - np=2| / max |np=1| (limit %g): %s" % (ftol, ", ".join(parts)))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return ok


if __name__ == "__main__":
    result = main()
    print("PASS" if result else "FAIL")
    sys.exit(0 if result else 1)
