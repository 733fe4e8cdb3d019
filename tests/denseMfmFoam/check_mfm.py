"""denseMfmFoam case tests (issue 6): run as a user would (blockMesh, setFields, the solver) in a temporary
directory and check the written fields.  Usage: check_mfm.py <bin dir> <test>, test one of
  conservation  binary 1.5/2.5 mm bed (50/50, alpha 0.55) released in a closed column, 1000 steps of 1e-4 s:
                every species volume constant to 1e-10 relative (logged each step and in bedSeries.dat),
                0 <= alpha_i, total <= eps_max = 0.60, and the bed moved (|U| > 0.05 m/s)
  identical     two identical 1.5 mm species at 25/75 (alpha 0.075/0.225) settling in a closed column, 500
                steps: alpha_b = 3 alpha_a and U_a = U_b to round-off (1e-12), and the total equals the N = 1
                run of the same bed (1e-10)
  tfm           N = 1 against denseTfmFoam on the same column (alpha 0.30 settling, transported Theta,
                theta0 = 1e-4 m2/s2, 500 steps): every field within 1e-12 of the field's largest value (both use the core's faceDdtCorr; measured 5.4e-14)
  restart       binary bed fluidised at 1.2 m/s, 2000 steps straight against 1000 + restart + 1000 (startFrom
                latestTime, 17-digit fields): every field within 1e-13 of its largest value
  maxPacking    composition-dependent eps_max (shifted Brouwers, monodisperseValue 0.60): 2.5 mm below,
                1.5 mm above, one step: eps_max = 0.60 (1e-12) in every one-species cell, above it in mixed cells
  traceSpecies  the ch2 quick bed (tutorials/ch2-mfm-binary/makeCase.py, 15 x 40, 1.2 m/s, the number-fraction
                share of P_f of the recorded event), 0.4 s: trace 1.5 mm particles in dilute freeboard wall cells
                above cells rich in them (issue 6).  With the partial stress as div(tau_i) and face-interpolated
                mu_i (before UEqns.H applied each cell's share of the mixture stress) the run stopped at
                0.2937 s at 106.6 m/s.  Checks: every species speed of every step below 3 m/s, and that
                the situation arose (at a written time, a wall cell with alpha_small < 1e-5 and alpha_s below
                residualAlphaKtgf = 1e-4, above or below a KTGF cell, alpha_s > 1e-4, with 10x its 1.5 mm)
  staticSegregation  a 50/50 1.5/2.5 mm bed at alpha 0.55 in a closed column with no gas flow, 1 s (10,000 steps):
                a packed bed at rest must not segregate.  With the frictional stress shared by mass fraction
                (the default) |s| < 0.01; the number-fraction share (frictionalStressShare numberFraction, the
                earlier choice) is run too and must give s > 0.5 (measured 0.977: the small particles were pushed
                up by (x_i - w_i) grad P_f), so that the check can fail
  diluteViscousShare  the ch2 bed on the thesis grid (45 x 120) with the thesis' KTGF threshold 1e-4, 0.02 s: with
                viscousStressShare massFraction it reaches 0.02 s with every species speed below 0.1 m/s; the
                kinetic-theory share (mu_i/mu_s) is run too and must exceed 1 m/s (a 1.5 mm trace in the dilute
                cells just above the bed surface driven down, the 2.5 mm above it up), so that the check can fail
Prints PASS or FAIL."""
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "denseTfmFoam"))
from foamfield import read_internal, log_values  # noqa: E402
from mfmcase import make_case, COLUMN  # noqa: E402

RHO = 2526.0
ENV = dict(os.environ, WM_PROJECT_DIR="/usr/share/openfoam")


def mass(d):
    return RHO * math.pi * d ** 3 / 6


def run(case, solver, bindir):
    for tool in ("blockMesh", "setFields"):
        subprocess.run([tool], cwd=case, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, check=True)
    with open(os.path.join(case, "log." + solver), "w") as log:
        r = subprocess.run([os.path.join(bindir, solver)], cwd=case, env=ENV, stdout=log, stderr=subprocess.STDOUT,
                           timeout=300)
    if r.returncode != 0:
        print(open(os.path.join(case, "log." + solver)).read()[-3000:])
        print("FAIL: %s exited with %d" % (solver, r.returncode))
        sys.exit(1)
    return os.path.join(case, "log." + solver)


def flat(v):
    return [c for e in v for c in (e if isinstance(e, (list, tuple)) else [e])]


def test_conservation(bindir, work):
    case = os.path.join(work, "binary")
    make_case(case, [("small", 1.5e-3, RHO, 0.275), ("large", 2.5e-3, RHO, 0.275)], bed=(0.05, 0.15),
              closed=True, end_time=0.1, adjust=False)
    log = run(case, "denseMfmFoam", bindir)
    v0 = 0.275 * 0.10 * 0.01 * 0.01
    ok = True
    for s in ("small", "large"):
        vs = log_values(log, "alpha.%s: min " % s) and [float(l.split()[6]) for l in open(log)
                                                          if l.startswith("alpha.%s: min " % s)]
        mins = [float(l.split()[2]) for l in open(log) if l.startswith("alpha.%s: min " % s)]
        dv = max(abs(v - v0) for v in vs) / v0
        print("%s: %d steps, volume %.6e m3, largest relative change %.3e; min alpha %.3g"
              % (s, len(vs), v0, dv, min(mins)))
        ok &= len(vs) >= 1000 and dv < 1e-10 and min(mins) >= -1e-14
    tot = [float(l.split()[4]) for l in open(log) if l.startswith("alpha.solids: min ")]
    umax = max(log_values(log, "max|U.species| "))
    print("total solids fraction at most %.6g (eps_max 0.60); largest |U| %.3g m/s" % (max(tot), umax))
    series = [l.split() for l in open(os.path.join(case, "postProcessing/denseMfmFoam/0/bedSeries.dat"))
              if not l.startswith("#")]
    last = series[-1]
    print("bedSeries at t = %s: <h> small %s m, large %s m, s = %s" % (last[0], last[1], last[2], last[4]))
    dvs = max(abs(float(r[k]) - v0) / v0 for r in series for k in (5, 6))
    print("bedSeries species volumes: largest relative change %.3e" % dvs)
    ok &= max(tot) <= 0.60 + 1e-12 and umax > 0.05 and dvs < 1e-10
    return ok


def settling_case(case, species, theta_mass):
    make_case(case, species, bed=(-1, 1), closed=True, end_time=0.05, adjust=False,
              theta0=theta_mass * 1e-4)
    cd = os.path.join(case, "system", "controlDict")
    s = open(cd).read().replace("writePrecision  12;", "writePrecision  17;")
    open(cd, "w").write(s)


def test_identical(bindir, work):
    m = mass(1.5e-3)
    two, one = os.path.join(work, "two"), os.path.join(work, "one")
    settling_case(two, [("a", 1.5e-3, RHO, 0.075), ("b", 1.5e-3, RHO, 0.225)], m)
    settling_case(one, [("glass", 1.5e-3, RHO, 0.30)], m)
    run(two, "denseMfmFoam", bindir)
    run(one, "denseMfmFoam", bindir)
    t = "0.05"
    a, b = read_internal(f"{two}/{t}/alpha.a"), read_internal(f"{two}/{t}/alpha.b")
    ua, ub = flat(read_internal(f"{two}/{t}/U.a")), flat(read_internal(f"{two}/{t}/U.b"))
    tot, single = read_internal(f"{two}/{t}/alpha.solids"), read_internal(f"{one}/{t}/alpha.glass")
    da = max(abs(y - 3 * x) for x, y in zip(a, b))
    du = max(abs(p - q) for p, q in zip(ua, ub))
    dn = max(abs(x - y) for x, y in zip(tot, single))
    print("500 steps: max alpha %.4f, max |U| %.4f m/s" % (max(tot), max(abs(v) for v in ua)))
    print("max |alpha_b - 3 alpha_a| %.3e (limit 1e-12); max |U_a - U_b| %.3e m/s (limit 1e-12)" % (da, du))
    print("max |alpha_a + alpha_b - alpha(N = 1)| %.3e (limit 1e-10)" % dn)
    return da < 1e-12 and du < 1e-12 and dn < 1e-10 and max(abs(v) for v in ua) > 0.05


def test_tfm(bindir, work):
    m = mass(1.5e-3)
    mfm, tfm = os.path.join(work, "mfm"), os.path.join(work, "tfm")
    settling_case(mfm, [("glass", 1.5e-3, RHO, 0.30)], m)
    shutil.copytree(COLUMN, tfm)
    edits = {
        "system/blockMeshDict": [("outlet    { type patch;", "outlet    { type wall;")],
        "system/setFieldsDict": [("box (-1 -1 -1) (1 0.10 1); fieldValues ( volScalarFieldValue alpha.solids 0.55 )",
                                  "box (-1 -1 -1) (1 1 1); fieldValues ( volScalarFieldValue alpha.solids 0.30 )")],
        "constant/tfmProperties": [("granularTemperature algebraic;", "granularTemperature transport;")],
        "0/Theta": [("internalField uniform 0;", "internalField uniform 1e-4;")],
    }
    for f, subs in edits.items():
        p = os.path.join(tfm, f)
        s = open(p).read()
        for x, y in subs:
            assert x in s, (f, x)
            s = s.replace(x, y)
        open(p, "w").write(s)
    for f, bc in (("0/p", "fixedFluxPressure; value uniform 0;"), ("0/U.gas", "slip;"), ("0/U.solids", "slip;"),
                  ("0/alpha.solids", "zeroGradient;")):
        p = os.path.join(tfm, f)
        lines = [("    outlet    { type %s }\n" % bc) if l.strip().startswith("outlet ") else l for l in open(p)]
        open(p, "w").write("".join(lines))
    cd = os.path.join(tfm, "system", "controlDict")
    s = "".join(("endTime 0.05;\n" if l.startswith("endTime") else "adjustTimeStep no;\n"
                 if l.startswith("adjustTimeStep") else "writeInterval 0.05;\n" if l.startswith("writeInterval")
                 else "writePrecision 17;\n" if l.startswith("writePrecision") else l) for l in open(cd))
    open(cd, "w").write(s)
    run(tfm, "denseTfmFoam", bindir)
    run(mfm, "denseMfmFoam", bindir)
    ok = True
    for ft, fm, scale in (("alpha.solids", "alpha.glass", 1), ("U.solids", "U.glass", 1), ("U.gas", "U.gas", 1),
                          ("p", "p", 1), ("Theta", "Theta", 1 / m)):
        x, y = flat(read_internal(f"{tfm}/0.05/{ft}")), flat(read_internal(f"{mfm}/0.05/{fm}"))
        big = max(abs(v) for v in x)
        d = max(abs(p - q * scale) for p, q in zip(x, y))
        print("%-13s denseTfmFoam max |value| %.6g, max |TFM - MFM(N=1)| %.3e, relative %.3e (limit 1e-12)"
              % (ft, big, d, d / big))
        ok &= d / big < 1e-12 and big > 0
    return ok


def test_max_packing(bindir, work):
    case = os.path.join(work, "packing")
    make_case(case, [("small", 1.5e-3, RHO, 0.0), ("large", 2.5e-3, RHO, 0.55)], bed=(0.0, 0.10), closed=True,
              end_time=1e-4, adjust=False,
              extra="")
    props = os.path.join(case, "constant", "mfmProperties")
    s = open(props).read().replace("maxPacking 0.60;",
                                   "maxPacking { model shiftedBrouwers; monodisperseValue 0.60; }")
    open(props, "w").write(s)
    # small particles in 0.10 .. 0.20 m on top of the large
    sf = os.path.join(case, "system", "setFieldsDict")
    s = open(sf).read().replace(
        "); } );",
        "); } boxToCell { box (-1 0.10 -1) (1 0.20 1); fieldValues ( volScalarFieldValue alpha.small 0.55 "
        "volScalarFieldValue alpha.large 0 ); } boxToCell { box (-1 0.095 -1) (1 0.105 1); fieldValues ( "
        "volScalarFieldValue alpha.small 0.275 volScalarFieldValue alpha.large 0.275 ); } );")
    open(sf, "w").write(s)
    cd = os.path.join(case, "system", "controlDict")
    s = open(cd).read().replace("writePrecision  12;", "writePrecision  17;")
    open(cd, "w").write(s)
    run(case, "denseMfmFoam", bindir)
    t = "0.0001"
    eps = read_internal(f"{case}/{t}/maxPacking")
    a_s, a_l = read_internal(f"{case}/{t}/alpha.small"), read_internal(f"{case}/{t}/alpha.large")
    mono = [e for e, x, y in zip(eps, a_s, a_l) if (x < 1e-12) != (y < 1e-12)]
    mixed = [e for e, x, y in zip(eps, a_s, a_l) if x > 1e-3 and y > 1e-3]
    dm = max(abs(e - 0.60) for e in mono)
    print("%d one-species cells: max |eps_max - 0.60| %.3e (limit 1e-12); %d mixed cells: eps_max %s"
          % (len(mono), dm, len(mixed), ", ".join("%.5f" % e for e in mixed)))
    return len(mono) > 20 and dm < 1e-12 and len(mixed) >= 1 and min(mixed) > 0.60 + 1e-3


def test_restart(bindir, work):
    straight, split = os.path.join(work, "straight"), os.path.join(work, "split")
    for case in (straight, split):
        make_case(case, [("small", 1.5e-3, RHO, 0.1375), ("large", 2.5e-3, RHO, 0.4125)], bed=(0.0, 0.10),
                  inlet=1.2, end_time=0.2, adjust=False, theta0=mass(1.5e-3) * 1e-4)
        cd = os.path.join(case, "system", "controlDict")
        s = open(cd).read().replace("writePrecision  12;", "writePrecision  17;").replace(
            "startFrom       startTime;", "startFrom       latestTime;")
        open(cd, "w").write(s)
    run(straight, "denseMfmFoam", bindir)
    cd = os.path.join(split, "system", "controlDict")
    s = open(cd).read()
    open(cd, "w").write(s.replace("endTime         0.2;", "endTime         0.1;").replace(
        "writeInterval   0.2;", "writeInterval   0.1;"))
    run(split, "denseMfmFoam", bindir)
    open(cd, "w").write(s.replace("writeInterval   0.2;", "writeInterval   0.1;"))
    with open(os.path.join(split, "log.restart"), "w") as log:
        r = subprocess.run([os.path.join(bindir, "denseMfmFoam")], cwd=split, env=ENV, stdout=log,
                           stderr=subprocess.STDOUT, timeout=300)
    if r.returncode != 0:
        print("FAIL: the restarted run exited with %d" % r.returncode)
        return False
    ok = True
    for f in ("alpha.small", "alpha.large", "U.small", "U.large", "U.gas", "p", "Theta"):
        x, y = flat(read_internal(f"{straight}/0.2/{f}")), flat(read_internal(f"{split}/0.2/{f}"))
        big = max(abs(v) for v in x)
        d = max(abs(p - q) for p, q in zip(x, y))
        print("%-12s max |straight - restarted| %.3e (max |value| %.4g, relative %.3e; limit 1e-13)"
              % (f, d, big, d / big))
        ok &= d <= 1e-13 * big and big > 0
    return ok


def test_trace_species(bindir, work):
    case = os.path.join(work, "ch2")
    make_ch2 = os.path.join(HERE, "..", "..", "tutorials", "ch2-mfm-binary", "makeCase.py")
    # The number-fraction share of P_f: the flow in which the event was recorded (with the mass-fraction
    # share the small particles rise more slowly and reach the freeboard wall cells later).
    subprocess.run([sys.executable, make_ch2, case, "--nx", "15", "--ny", "40", "--endTime", "0.4", "--write", "0.1",
                    "--frictionShare", "numberFraction",
                    # the friction onset, bed and step of the recorded event (the tutorial's earlier defaults)
                    "--alphaMinFriction", "0.50", "--alpha0", "0.55", "--maxDeltaT", "2e-4",
                    "--residualAlphaKtgf", "1e-4"],
                   check=True, stdout=subprocess.DEVNULL)
    cd = os.path.join(case, "system", "controlDict")
    s = open(cd).read().replace("writeFormat     binary;", "writeFormat     ascii;")
    open(cd, "w").write(s)
    log = run(case, "denseMfmFoam", bindir)
    speeds = log_values(log, "max|U.species| ")
    gas = log_values(log, "max|U.gas| ")
    nx = 15
    found = []
    for t in ("0.1", "0.2", "0.3", "0.4"):
        small = read_internal(f"{case}/{t}/alpha.small")
        total = read_internal(f"{case}/{t}/alpha.solids")
        for c in range(len(small)):
            if c % nx not in (0, nx - 1) or not (small[c] < 1e-5 and total[c] < 1e-4):
                continue
            for nb in (c - nx, c + nx):
                if 0 <= nb < len(small) and total[nb] > 1e-4 and small[nb] > 10 * small[c]:
                    found.append((t, c, small[c], total[c], nb, small[nb], total[nb]))
    print("%d steps: largest species speed %.4g m/s (limit 3), largest gas speed %.4g m/s"
          % (len(speeds), max(speeds), max(gas)))
    print("%d wall cells with a trace of 1.5 mm (alpha < 1e-5, no KTGF) next to a KTGF cell richer in it; e.g. %s"
          % (len(found), "t %s cell %d alpha_small %.3g alpha_s %.3g, neighbour %d alpha_small %.3g alpha_s %.3g"
             % found[0] if found else "none"))
    return len(speeds) >= 1000 and max(speeds) < 3.0 and len(found) > 0


def test_dilute_viscous_share(bindir, work):
    """The ch2 bed on the thesis grid with the thesis' KTGF threshold 1e-4: with the viscous stress shared by
    mass fraction the cells just above the bed surface stay calm; with the kinetic-theory share (mu_i/mu_s) a
    1.5 mm trace there is driven down and the 2.5 mm above it up, growing about 1.5x per 20 steps (the
    control: it must blow up, so the test can fail)."""
    make_ch2 = os.path.join(HERE, "..", "..", "tutorials", "ch2-mfm-binary", "makeCase.py")
    result = {}
    for share in ("massFraction", "kineticTheory"):
        case = os.path.join(work, share)
        subprocess.run([sys.executable, make_ch2, case, "--nx", "45", "--ny", "120", "--endTime", "0.02", "--write", "0.02",
                        "--residualAlphaKtgf", "1e-4", "--maxDeltaT", "5e-5", "--viscousShare", share],
                       check=True, stdout=subprocess.DEVNULL)
        for tool in ("blockMesh", "setFields"):
            subprocess.run([tool], cwd=case, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, check=True)
        logPath = os.path.join(case, "log.denseMfmFoam")
        with open(logPath, "w") as log:
            r = subprocess.run([os.path.join(bindir, "denseMfmFoam")], cwd=case, env=ENV, stdout=log,
                               stderr=subprocess.STDOUT, timeout=300)
        speeds = log_values(logPath, "max|U.species| ")
        text = open(logPath).read()
        times = re.findall(r"^Time = (\S+)", text, re.M)
        result[share] = (r.returncode, float(times[-1]) if times else 0.0, max(speeds) if speeds else float("nan"),
                         "velocityLimit" in text)
        print("%-13s exit %d at t = %.4g s after %d steps; largest species speed %.4g m/s%s"
              % (share, r.returncode, result[share][1], len(speeds), result[share][2],
                 " (stopped by the velocity limit)" if result[share][3] else ""))
    mf, kt = result["massFraction"], result["kineticTheory"]
    print("massFraction: must reach 0.02 s with species speeds below 0.1 m/s; kineticTheory: must exceed 1 m/s")
    return mf[0] == 0 and mf[1] >= 0.02 - 1e-9 and mf[2] < 0.1 and kt[2] > 1.0


def test_static_segregation(bindir, work):
    result = {}
    for share in ("massFraction", "numberFraction"):
        case = os.path.join(work, share)
        make_case(case, [("small", 1.5e-3, RHO, 0.275), ("large", 2.5e-3, RHO, 0.275)], bed=(0.0, 0.10),
                  closed=True, end_time=1.0, adjust=False, extra="frictionalStressShare %s;\n" % share)
        log = run(case, "denseMfmFoam", bindir)
        rows = [l.split() for l in open(os.path.join(case, "postProcessing/denseMfmFoam/0/bedSeries.dat"))
                if not l.startswith("#")]
        speeds = log_values(log, "max|U.species| ")
        result[share] = float(rows[-1][4])
        print("%-14s %d steps: at t = %s <h> small %s m, large %s m, s = %.4g; species speed at the end %.3g m/s"
              % (share, len(speeds), rows[-1][0], rows[-1][1], rows[-1][2], result[share], speeds[-1]))
    print("|s| (massFraction) %.3g (limit 0.01); s (numberFraction) %.3g (must exceed 0.5)"
          % (abs(result["massFraction"]), result["numberFraction"]))
    return abs(result["massFraction"]) < 0.01 and result["numberFraction"] > 0.5


def main():
    bindir, test = sys.argv[1], sys.argv[2]
    tests = {"conservation": test_conservation, "identical": test_identical, "tfm": test_tfm,
             "maxPacking": test_max_packing, "restart": test_restart, "traceSpecies": test_trace_species,
             "staticSegregation": test_static_segregation,
             "diluteViscousShare": test_dilute_viscous_share}
    work = tempfile.mkdtemp(prefix="mfm-")
    try:
        ok = tests[test](bindir, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("PASS" if ok else "FAIL")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
