#!/usr/bin/env python3
"""np = 1 against np = 2 for denseTfmFoam and denseMfmFoam (issue #10 "Reliability" item 2; docs/parallel.md).

Usage: run_mpi.py <bin dir> <denseTfmFoam|denseMfmFoam> [steps] [tolerance]

The case of mpicase.py (16 x 48 cells, a jet at 10 m/s into a 1.5 mm bed or a 1.5/2.5 mm mixture, background
0.5 m/s, time step 1e-4 s) is meshed and filled once, then run as a user would:
  serial     <solver>
  control    <solver> with the p tolerance 1e-12 instead of 1e-13 (informative: the size of the difference
             that the linear-solver tolerance alone makes; no pass/fail)
  np = 2     decomposePar, mpirun -np 2 <solver> -parallel, reconstructPar, for three decompositions:
             simple-x (vertical cut at x = 0.04 m, beside the jet, through the bubble), simple-y (horizontal cut
             at 0.12 m, through the bed, whose top is at 0.14 m) and manual-diagonal (a staircase from
             (0, 0.04) to (0.08, 0.12) m, across the jet and the bed).  Debian's OpenFOAM 1912 ships scotch, metis
             and kahip as stubs, so the decompositions are simple and manual.
Checks, at each of the 5 written times:
  every field (alpha and U of each solids phase, U.gas, p, Theta): max |np=1 - np=2| <= tolerance (default 1e-8)
  x the largest |value| of the field at that time;
and also: both subdomains hold part of the bed at t = 0; every run ends; in the np = 2 logs each solids
volume stays constant to 1e-12 relative (nothing leaves in this window, so a processor face that lost or
made solids would show); for denseMfmFoam, bedSeries.dat is written once, by the master, in the case's
postProcessing/ (not in processor*/) and agrees with the serial one to the same tolerance.
Prints the measured differences and PASS or FAIL."""
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import mpicase  # noqa: E402

METHODS = ("simple-x", "simple-y", "manual-diagonal")


def environment(bindir):
    env = dict(os.environ, WM_PROJECT_DIR="/usr/share/openfoam", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1",
               # Waiting ranks yield the core: on the shared 2-core machine busy polling made an
               # np = 2 run 2.5x slower (16 s against 6.4 s, load 5.5).
               OMPI_MCA_mpi_yield_when_idle="1")
    lib = os.path.join(bindir, "..", "lib")
    env["LD_LIBRARY_PATH"] = lib + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    return env


def sh(cmd, case, env, log):
    """Run cmd in case with its output in case/log; False (and the tail of the log) on failure."""
    with open(os.path.join(case, log), "w") as out:
        r = subprocess.run(cmd, cwd=case, env=env, stdout=out, stderr=subprocess.STDOUT, timeout=500)  # 28 s quiet; np = 2 with busy-polling MPI slows 10x on a loaded 2-core machine
    text = open(os.path.join(case, log)).read()
    if r.returncode != 0:
        print(text[-2500:])
        print("FAIL: %s in %s exited with %d" % (" ".join(cmd), case, r.returncode))
        return False
    return True


def volumes(log, solver):
    """Per solids phase, the volumes logged after each step's continuity."""
    out = {}
    for line in open(log):
        w = line.split()
        if solver == "denseTfmFoam" and line.startswith("alpha.solids: min "):
            out.setdefault("solids", []).append(float(w[w.index("volume") + 1]))
        elif solver == "denseMfmFoam" and line.startswith("alpha.") and not line.startswith("alpha.solids") \
                and " volume " in line:
            out.setdefault(w[0].rstrip(":"), []).append(float(w[w.index("volume") + 1]))
    return out


def series(case):
    rows = [l.split() for l in open(os.path.join(case, "postProcessing", "denseMfmFoam", "0", "bedSeries.dat"))]
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def main():
    bindir = os.path.abspath(sys.argv[1])
    solver = sys.argv[2]
    steps = int(sys.argv[3]) if len(sys.argv) > 3 else 500
    tol = float(sys.argv[4]) if len(sys.argv) > 4 else 1e-8
    exe = os.path.join(bindir, solver)
    env = environment(bindir)
    work = tempfile.mkdtemp(prefix="mpi-")
    ok = True
    try:
        base = os.path.join(work, "base")
        dt = 1e-4
        end = mpicase.make_case(base, solver, u_background=0.5, u_jet=10.0, delta_t=dt, steps=steps)
        cd = os.path.join(base, "system", "controlDict")
        s = open(cd).read().replace("writeInterval %d;" % steps, "writeInterval %d;" % (steps // 5))
        open(cd, "w").write(s)
        for tool in ("blockMesh", "setFields"):
            if not sh([tool], base, env, "log." + tool):
                return False
        names = mpicase.fields(solver)
        times = ["%.8g" % ((k + 1) * (steps // 5) * dt) for k in range(5)]
        print("%s: %d steps of %g s to t = %g s; fields %s; tolerance %g x max |field|"
              % (solver, steps, dt, end, " ".join(names), tol))

        runs = {}
        for name in ("serial", "control") + METHODS:
            case = os.path.join(work, name)
            shutil.copytree(base, case)
            t0 = time.time()
            if name == "control":
                fv = os.path.join(case, "system", "fvSolution")
                s = open(fv).read()
                assert "tolerance 1e-13;" in s
                open(fv, "w").write(s.replace("tolerance 1e-13;", "tolerance 1e-12;"))
            if name in ("serial", "control"):
                good = sh([exe], case, env, "log." + solver)
            else:
                mpicase.decompose_dict(case, name)
                good = sh(["decomposePar"], case, env, "log.decomposePar")
                if good:
                    # The processor boundary must cross the bed: both subdomains hold solids at t = 0.
                    held = []
                    for p in (0, 1):
                        a, _ = mpicase.read_internal(os.path.join(case, "processor%d" % p, "0", names[0]))
                        held.append(max(a))
                    print("%s: largest %s at t = 0 in subdomain 0: %.3g, in subdomain 1: %.3g"
                          % (name, names[0], held[0], held[1]))
                    if min(held) <= 0:
                        print("FAIL: %s: the bed lies in one subdomain only" % name)
                        ok = False
                good = good and sh(["mpirun", "-np", "2", exe, "-parallel"], case, env, "log." + solver) \
                    and sh(["reconstructPar"], case, env, "log.reconstructPar")
            if not good:
                return False
            if "\nEnd" not in open(os.path.join(case, "log." + solver)).read():
                print("FAIL: no End in %s/log.%s" % (case, solver))
                return False
            runs[name] = case
            print("%s ran in %.1f s" % (name, time.time() - t0))

        # Field by field, at every written time.
        for name in ("control",) + METHODS:
            worst = {f: (0.0, 0.0, "") for f in names}
            for t in times:
                d = mpicase.compare(os.path.join(runs["serial"], t), os.path.join(runs[name], t), names)
                for f, (diff, big) in d.items():
                    rel = diff / big if big > 0 else (0.0 if diff == 0 else float("inf"))
                    if rel >= worst[f][1]:
                        worst[f] = (diff, rel, t)
                    if name != "control" and not rel <= tol:
                        ok = False
                        print("  %s at t = %s: %s differs by %.3e (relative %.3e > %g)" % (name, t, f, diff, rel, tol))
            label = "serial, p tolerance 1e-12 (informative)" if name == "control" else "np = 2, " + name
            print("%s: largest max |np=1 - other| over the %d written times (relative to max |field|):"
                  % (label, len(times)))
            for f in names:
                diff, rel, t = worst[f]
                print("    %-13s %.3e  (relative %.3e, at t = %s)" % (f, diff, rel, t))

        # Conservation across the processor faces.
        for name in METHODS:
            for phase, v in volumes(os.path.join(runs[name], "log." + solver), solver).items():
                dv = max(abs(x - v[0]) for x in v) / v[0]
                print("np = 2, %s: %s volume over %d steps: largest relative change %.3e (limit 1e-12)"
                      % (name, phase, len(v), dv))
                ok &= len(v) >= steps and dv <= 1e-12

        if solver == "denseMfmFoam":
            head, ser = series(runs["serial"])
            for name in METHODS:
                case = runs[name]
                stray = [p for p in ("processor0", "processor1")
                         if os.path.exists(os.path.join(case, p, "postProcessing"))]
                h2, par = series(case)
                dmax = 0.0
                for r1, r2 in zip(ser, par):
                    for k in range(1, len(r1)):
                        dmax = max(dmax, abs(r1[k] - r2[k]) / max(abs(r1[k]), 1e-300))
                good = not stray and h2 == head and len(par) == len(ser) and dmax <= tol
                print("np = 2, %s: bedSeries.dat %d rows (serial %d), largest relative difference %.3e%s"
                      % (name, len(par), len(ser), dmax, "; also written in " + " ".join(stray) if stray else ""))
                ok &= good
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return ok


if __name__ == "__main__":
    result = main()
    print("PASS" if result else "FAIL")
    sys.exit(0 if result else 1)
