#!/usr/bin/env python3
"""Numerical-stability stress runs of denseDemFoam, denseTfmFoam and denseMfmFoam (issue #9 §3).

Each row of CASES builds a small case in a scratch directory (from the test cases of tests/denseDemFoam,
tests/denseTfmFoam/column and tests/denseMfmFoam/mfmcase.py, edited for the scenario), runs the solver
with a wall-time limit and judges the outcome:

  survived  exit 0, and in every written time directory and in the log: no nan/inf; every volume fraction
            (alpha.solids, alpha.<species> and their sum, the DEM void fraction alpha) in [0, 1] (round-off
            tolerance 1e-12); no speed above 100 m/s (the log's max|U...| and the written U fields and
            particle velocities; twice the fastest jet); the solids volume conserved (closed cases: first and last solids volume of the
            log to 1e-8 relative, DEM: particle count constant, sum of d^3 in the first and last
            particles.dump equal to 1e-12, mapped/particle volume - 1 below 1e-8); open cases: the solids
            volume never grows (it may only leave through the outlet);
  stopped   a non-zero exit (not a signal) whose output matches one of the row's accepted messages: a
            regex that names the cause AND the remedy;
  FAIL      anything else: a signal (segfault, SIGFPE), the wall-time limit (a hang), a nan/inf, a field
            out of bounds, lost or created solids, or a stop whose message names no remedy.

Before the cases, a self-test feeds the checks a nan, a fraction of 1.2, a species sum of 1.1, a speed
of 250 m/s, 1% lost solids and a lost particle, and stops (FAIL) unless each is caught.

Rows in KNOWN are defects of a solver that this runner may not fix (owned elsewhere): they count as
"known defect" while they FAIL, and make the runner fail (XPASS) once they pass.

Usage: run_stress.py <build/bin> [--only name,name] [--keep DIR] [--markdown out.md]
                     [--update-doc docs/stability.md]
       run_stress.py - --list        (the case names, one a line: tests/stress/CMakeLists.txt)
Prints one line per case, the markdown table, then PASS or FAIL.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "denseMfmFoam"))
from mfmcase import write_field  # noqa: E402  (one writer of OpenFOAM field files for the test cases)

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS = os.path.dirname(HERE)
sys.dont_write_bytecode = True   # no __pycache__ in tests/denseMfmFoam
sys.path.insert(0, os.path.join(TESTS, "denseMfmFoam"))
from mfmcase import make_case as make_mfm_case  # noqa: E402

COLUMN = os.path.join(TESTS, "denseTfmFoam", "column")
BUBBLING = os.path.join(TESTS, "denseDemFoam", "restartBubbling")
BEGIN, END = "<!-- stress table: begin -->", "<!-- stress table: end -->"
RHO = 2526.0
TOL = 1e-12          # round-off allowed outside [0, 1]
MASS_TOL = 1e-8      # relative change of the solids volume of a closed case
SPEED_LIMIT = 100.0  # [m/s]: twice the fastest jet of the table; a faster gas or solids velocity is a blow-up

NAN_RE = re.compile(r"(?<![A-Za-z_])[-+]?(nan|inf|infinity)(?![A-Za-z_])", re.IGNORECASE)


# ------------------------------------------------------------------------------------------------ meshes
def block_mesh(case, W, H, D, nx, ny, nz=1, orifice=None, closed=False, empty=True):
    """A W x H x D box of nx x ny x nz cells; patches inlet (bottom), orifice (a part of the bottom,
    x in orifice = (x0, x1), on cell faces), outlet (top; a wall if closed), walls, and frontBack (empty,
    for the 2-D continuum cases; DEM cases are 3-D and their front/back are walls)."""
    xs = [0.0, W] if orifice is None else [0.0, orifice[0], orifice[1], W]
    dx = W / nx
    ncx = [int(round((xs[i + 1] - xs[i]) / dx)) for i in range(len(xs) - 1)]
    assert sum(ncx) == nx and all(n > 0 for n in ncx), (xs, nx)
    k = len(xs)
    v = []
    for z in (0.0, D):
        for y in (0.0, H):
            for x in xs:
                v.append((x, y, z))

    def vid(i, j, l):   # x index, y index (0/1), z index (0/1)
        return l * 2 * k + j * k + i

    blocks, bottom, top, sides, fb = [], [], [], [], []
    for i in range(k - 1):
        h = (vid(i, 0, 0), vid(i + 1, 0, 0), vid(i + 1, 1, 0), vid(i, 1, 0),
             vid(i, 0, 1), vid(i + 1, 0, 1), vid(i + 1, 1, 1), vid(i, 1, 1))
        blocks.append("    hex (%s) (%d %d %d) simpleGrading (1 1 1)" % (" ".join(map(str, h)), ncx[i], ny, nz))
        bottom.append((vid(i, 0, 0), vid(i + 1, 0, 0), vid(i + 1, 0, 1), vid(i, 0, 1)))
        top.append((vid(i, 1, 0), vid(i, 1, 1), vid(i + 1, 1, 1), vid(i + 1, 1, 0)))
        fb.append((vid(i, 0, 0), vid(i, 1, 0), vid(i + 1, 1, 0), vid(i + 1, 0, 0)))
        fb.append((vid(i, 0, 1), vid(i + 1, 0, 1), vid(i + 1, 1, 1), vid(i, 1, 1)))
    sides.append((vid(0, 0, 0), vid(0, 0, 1), vid(0, 1, 1), vid(0, 1, 0)))
    sides.append((vid(k - 1, 0, 0), vid(k - 1, 1, 0), vid(k - 1, 1, 1), vid(k - 1, 0, 1)))

    def faces(fs):
        return " ".join("(%s)" % " ".join(map(str, f)) for f in fs)

    inlet = [bottom[i] for i in range(len(bottom)) if orifice is None or i != 1]
    pat = ["    inlet     { type patch; faces (%s); }" % faces(inlet)]
    if orifice is not None:
        pat.append("    orifice   { type patch; faces (%s); }" % faces([bottom[1]]))
    pat.append("    outlet    { type %s; faces (%s); }" % ("wall" if closed else "patch", faces(top)))
    if empty:
        pat.append("    walls     { type wall;  faces (%s); }" % faces(sides))
        pat.append("    frontBack { type empty; faces (%s); }" % faces(fb))
    else:
        pat.append("    walls     { type wall;  faces (%s); }" % faces(sides + fb))
    os.makedirs(os.path.join(case, "system"), exist_ok=True)
    with open(os.path.join(case, "system", "blockMeshDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n")
        f.write("// written by tests/stress/run_stress.py\nscale 1;\nvertices\n(\n%s\n);\n"
                % "\n".join("    (%.12g %.12g %.12g)" % p for p in v))
        f.write("blocks\n(\n%s\n);\nboundary\n(\n%s\n);\n" % ("\n".join(blocks), "\n".join(pat)))




def set_keys(path, **keys):
    """Replaces 'key value;' lines of an OpenFOAM dictionary (top level), adding missing keys."""
    lines = open(path).read().splitlines()
    done = set()
    for i, l in enumerate(lines):
        w = l.split()
        if w and w[0] in keys:
            lines[i] = "%-15s %s;" % (w[0], keys[w[0]])
            done.add(w[0])
    lines += ["%-15s %s;" % (k, v) for k, v in keys.items() if k not in done]
    open(path, "w").write("\n".join(lines) + "\n")


def set_fields_dict(case, names, regions):
    """regions: [((x0, y0), (x1, y1), {name: value})], boxes over the whole depth."""
    with open(os.path.join(case, "system", "setFieldsDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object setFieldsDict; }\n")
        f.write("defaultFieldValues ( %s );\n" % " ".join("volScalarFieldValue alpha.%s 0" % n for n in names))
        f.write("regions (\n")
        for (x0, y0), (x1, y1), vals in regions:
            f.write("  boxToCell { box (%.12g %.12g -1) (%.12g %.12g 1); fieldValues ( %s ); }\n"
                    % (x0, y0, x1, y1, " ".join("volScalarFieldValue alpha.%s %.12g" % (n, vals.get(n, 0.0))
                                               for n in names)))
        f.write(");\n")


# ------------------------------------------------------------------------------- continuum (TFM, MFM)
def continuum_case(case, solver, geom, bed, inlet=1.2, jet=None, closed=False, end_time=0.05,
                   delta_t=None, species=None, theta_model=None):
    """geom = (W, H, nx, ny[, orifice]); bed = [((x0, y0), (x1, y1), {phase: alpha})]; delta_t: a fixed step
    (adjustTimeStep no), else the tests' adaptive step (maxCo 0.2, maxDeltaT 2e-4 s)."""
    W, H, nx, ny = geom[:4]
    orifice = geom[4] if len(geom) > 4 else None
    if solver == "denseTfmFoam":
        shutil.copytree(COLUMN, case)
        names = ["solids"]
    else:
        species = species or [("small", 1.5e-3), ("large", 2.5e-3)]
        make_mfm_case(case, [(n, d, RHO, 0.0) for n, d in species], inlet=inlet, closed=closed)
        names = [n for n, _ in species]
    shutil.rmtree(os.path.join(case, "0"))
    os.makedirs(os.path.join(case, "0"))
    block_mesh(case, W, H, 0.01, nx, ny, orifice=orifice, closed=closed)
    pats = ["inlet"] + (["orifice"] if orifice else []) + ["outlet", "walls", "frontBack"]
    fb = "type empty;"

    def bcs(table):
        return [(p, table.get(p, table.get("default"))) for p in pats]

    for n in names:
        write_field(os.path.join(case, "0", "alpha." + n), "volScalarField", "alpha." + n, "[0 0 0 0 0 0 0]", "uniform 0",
              bcs({"inlet": "type fixedValue; value uniform 0;", "orifice": "type fixedValue; value uniform 0;",
                   "outlet": "type zeroGradient;" if closed else
                   "type inletOutlet; phi phi.%s; inletValue uniform 0; value uniform 0;" % n,
                   "walls": "type zeroGradient;", "frontBack": fb}))
        write_field(os.path.join(case, "0", "U." + n), "volVectorField", "U." + n, "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
              bcs({"default": "type slip;", "frontBack": fb, "outlet": "type slip;" if closed else
                   "type inletOutlet; phi phi.%s; inletValue uniform (0 0 0); value uniform (0 0 0);" % n}))
    write_field(os.path.join(case, "0", "U.gas"), "volVectorField", "U.gas", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
          bcs({"inlet": "type fixedValue; value uniform (0 %.12g 0);" % inlet,
               "orifice": "type fixedValue; value uniform (0 %.12g 0);" % (jet or inlet),
               "outlet": "type slip;" if closed else
               "type pressureInletOutletVelocity; phi phi.gas; value uniform (0 0 0);",
               "walls": "type slip;", "frontBack": fb}))
    write_field(os.path.join(case, "0", "p"), "volScalarField", "p", "[1 -1 -2 0 0 0 0]", "uniform 0",
          bcs({"default": "type fixedFluxPressure; value uniform 0;", "frontBack": fb,
               "outlet": "type fixedFluxPressure; value uniform 0;" if closed else "type fixedValue; value uniform 0;"}))
    write_field(os.path.join(case, "0", "Theta"), "volScalarField", "Theta",
          "[0 2 -2 0 0 0 0]" if solver == "denseTfmFoam" else "[1 2 -2 0 0 0 0]", "uniform 0",
          bcs({"default": "type zeroGradient;", "frontBack": fb}))
    set_fields_dict(case, names, [(a, b, {(n if p == "*" else p): v for p, v in vals.items()
                                          for n in (names if p == "*" else [p])}) for a, b, vals in bed])
    cd = os.path.join(case, "system", "controlDict")
    keys = dict(application=solver, endTime="%.12g" % end_time, writeControl="adjustableRunTime",
                writeInterval="%.12g" % (end_time / 2), writePrecision="17", deltaT="1e-4",
                adjustTimeStep="yes", maxCo="0.2", maxDeltaT="2e-4")
    if delta_t:
        keys.update(deltaT="%.12g" % delta_t, adjustTimeStep="no", writeControl="runTime")
    set_keys(cd, **keys)
    if theta_model and solver == "denseTfmFoam":
        set_keys(os.path.join(case, "constant", "tfmProperties"), granularTemperature=theta_model)
    return names


# ------------------------------------------------------------------------------------------------ DEM
def contact_time(bin_dir, kn, d):
    """t_n and the recommended DEM step t_n/20 of `denseBed contact` (the project's rule)."""
    r = subprocess.run([os.path.join(bin_dir, "denseBed"), "contact", "--kn", str(kn), "--diameter", str(d), "--csv"],
                       stdout=subprocess.PIPE, check=True, universal_newlines=True)
    head, row = r.stdout.strip().splitlines()[:2]
    vals = dict(zip(head.split(","), row.split(",")))
    return float(vals["t_n[s]"]), float(vals["dt_DEM[s]"])


def dem_case(case, box=(0.05, 0.15, 0.015), cells=(10, 30, 1), atoms="lattice", d=2.5e-3, kn=5000,
             dem_dt=5e-6, flow_dt=1e-4, end_time=0.02, inlet=1.4, jet=None, orifice=None, kernel="divided",
             write_steps=None):
    """A DEM case like tests/denseDemFoam/restartBubbling: a closed LIGGGHTS box (walls on every side),
    gas through the bottom (and an orifice), the outlet at the top; `atoms` are the LIGGGHTS lines that
    create the particles (None: none)."""
    W, H, D = box
    os.makedirs(os.path.join(case, "0"))
    os.makedirs(os.path.join(case, "constant", "liggghts"))
    shutil.copytree(os.path.join(BUBBLING, "system"), os.path.join(case, "system"))
    shutil.copy(os.path.join(BUBBLING, "constant", "g"), os.path.join(case, "constant", "g"))
    block_mesh(case, W, H, D, *cells, orifice=orifice, empty=False)
    pats = ["inlet"] + (["orifice"] if orifice else []) + ["outlet", "walls"]
    write_field(os.path.join(case, "0", "alpha"), "volScalarField", "alpha", "[0 0 0 0 0 0 0]", "uniform 1",
          [(p, {"inlet": "type fixedValue; value uniform 1;", "orifice": "type fixedValue; value uniform 1;"}
            .get(p, "type zeroGradient;")) for p in pats])
    write_field(os.path.join(case, "0", "U"), "volVectorField", "U", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
          [(p, {"inlet": "type fixedValue; value uniform (0 %.12g 0);" % inlet,
                "orifice": "type fixedValue; value uniform (0 %.12g 0);" % (jet or inlet),
                "outlet": "type pressureInletOutletVelocity; value uniform (0 0 0);"}.get(p, "type slip;"))
           for p in pats])
    write_field(os.path.join(case, "0", "p"), "volScalarField", "p", "[1 -1 -2 0 0 0 0]", "uniform 0",
          [(p, "type fixedValue; value uniform 0;" if p == "outlet" else "type fixedFluxPressure; value uniform 0;")
           for p in pats])
    with open(os.path.join(case, "constant", "couplingProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }\n"
                'liggghtsScript      "constant/liggghts/in.liggghts";\ndragModel           ErgunWenYu;\n'
                "voidFractionKernel  %s;\ngasDensity          1.2;\ngasViscosity        1.8e-5;\n"
                "minVoidFraction     0.3;\n" % kernel)
    lines = ["# written by tests/stress/run_stress.py (from tests/denseDemFoam/restartBubbling)",
             "atom_style granular", "atom_modify map array", "boundary f f f", "newton off",
             "communicate single vel yes", "units si",
             "region box block 0 %.12g 0 %.12g 0 %.12g units box" % box, "create_box 1 box"]
    if atoms == "lattice":
        atoms = ["lattice sc 0.0026 origin 0.5 0.5 0.5",
                 "region fill block 0 %.12g 0 %.12g 0 %.12g units box" % (W - 0.0006, min(0.06, H / 2), D - 0.002),
                 "create_atoms 1 region fill"]
    if atoms:   # (LIGGGHTS' set refuses a box without atoms: an empty bed has no set lines)
        lines += atoms + ["set group all diameter %.12g density %.12g" % (d, RHO),
                          "variable vx0 atom 0.1*sin(1e3*id)", "variable vz0 atom 0.1*cos(7e2*id)",
                          "set group all vx v_vx0 vz v_vz0"]
    lines += ["neighbor 0.0005 bin", "neigh_modify delay 0",
              "fix m1 all property/global kn peratomtypepair 1 %g" % kn,
              "fix m2 all property/global coefficientRestitution peratomtypepair 1 0.97",
              "fix m3 all property/global coefficientRestitutionTangential peratomtypepair 1 0.33",
              "fix m4 all property/global coefficientFriction peratomtypepair 1 0.1",
              "pair_style gran/springdashpot", "pair_coeff * *", "timestep %.12g" % dem_dt,
              "fix grav all gravity 9.81 vector 0 -1 0"]
    for ax, hi in zip("xyz", box):
        lines.append("fix %swalls all wall/pseudo2d axis %s lo 0 hi %.12g kn %g en 0.97 et 0.33 friction 0.1"
                     % (ax, ax, hi, kn))
    lines.append("fix integr all nve/sphere")
    open(os.path.join(case, "constant", "liggghts", "in.liggghts"), "w").write("\n".join(lines) + "\n")
    nsteps = int(round(end_time / flow_dt))
    set_keys(os.path.join(case, "system", "controlDict"), endTime="%.12g" % (nsteps * flow_dt),
             deltaT="%.12g" % flow_dt, writeControl="timeStep",
             writeInterval=str(write_steps or max(1, nsteps // 2)), writeFormat="ascii", writePrecision="17")


def atoms_single(points):
    return ["create_atoms 1 single %.12g %.12g %.12g units box" % p for p in points]


# ------------------------------------------------------------------------------------------- the table
class Case:
    def __init__(self, name, solver, scenario, what, build, timeout=60, stops=(), closed=False, known=None):
        self.name, self.solver, self.scenario, self.what = name, solver, scenario, what
        self.build, self.timeout, self.stops, self.closed, self.known = build, timeout, stops, closed, known


# Accepted stop messages: (label, regex naming the cause, regex naming the remedy).
MFM_VELOCITY = ("velocityLimit", r"above velocityLimit = .* the run is unstable", r"Remedy: a smaller maxCo or maxDeltaT")
PACKING_START = ("fresh start near packing", r"within [0-9.]+% of maxPacking = .* At a fresh start the solids pressure",
                 r"Remedy: start the bed at or below")
DEM_STEP = ("DEM step", r"DEM time step .* (above|exceeds|larger than)", r"(reduce|choose|set) the LIGGGHTS timestep")
DEM_OVERLAP = ("created overlapping", r"are created overlapping by .* would blow the bed apart",
               r"Remedy: create the particles without overlap")
DEM_OUTSIDE = ("left the mesh", r"is outside the gas mesh: created outside it, or it went through a wall",
               r"Remedy: create the particles inside the mesh")
DEM_LOST = ("left the DEM box", r"particles left the DEM box inside a flow step \(they went through a wall",
            r"Remedy: create the particles inside the mesh without overlap")
DEM_NO_ROOM = ("no room", r"do not fit in the mesh", r"Remedy: fewer or smaller particles")

TFM, MFM, DEM = "denseTfmFoam", "denseMfmFoam", "denseDemFoam"
COL = (0.01, 0.30, 1, 60)                  # the column of the tests: 1 x 60 cells of 5 mm
BED = [((-1, 0.0), (1, 0.10), {"*": 0.275})]   # per species (MFM, 2 species: 0.55); TFM: see bed()
JET = (0.06, 0.20, 12, 40, (0.025, 0.035))  # 2-D bed, 5 mm cells, 10 mm orifice in the middle


def bed(solver, total, y0=0.0, y1=0.10, x0=-1, x1=1):
    share = total if solver == TFM else total / 2
    return [((x0, y0), (x1, y1), {"*": share})]


def continuum_rows(solver):
    p = "tfm" if solver == TFM else "mfm"
    dp = "1.5 mm" if solver == TFM else "1.5 + 2.5 mm"
    t_small = 0.005 if solver == TFM else 0.02
    rows = [
        Case(p + "_jet50", solver, "jet 50 m/s",
             "2-D bed 6 x 20 cm (12 x 40 cells), alpha_s 0.55 to 8 cm, background 1.2 m/s, 10 mm orifice at 50 m/s, 0.05 s",
             lambda c, b: continuum_case(c, solver, JET, bed(solver, 0.55, y1=0.08), jet=50.0, end_time=0.05),
             stops=[MFM_VELOCITY]),
        Case(p + "_dt2x", solver, "time step 2x",
             "column, bed 0.55 fluidised at 1.2 m/s; fixed deltaT 4e-4 s = 2 x the recommended maxDeltaT 2e-4 s (maxCo 0.2), 0.2 s",
             lambda c, b: continuum_case(c, solver, COL, bed(solver, 0.55), delta_t=4e-4, end_time=0.2),
             stops=[MFM_VELOCITY]),
        Case(p + "_dt5x", solver, "time step 5x",
             "as dt2x with fixed deltaT 1e-3 s = 5 x the recommended, 0.2 s",
             lambda c, b: continuum_case(c, solver, COL, bed(solver, 0.55), delta_t=1e-3, end_time=0.2),
             stops=[MFM_VELOCITY]),
        Case(p + "_cells_small", solver, "cells < d_p",
             # (TFM: 5 ms, past its blow-up at 2.7 ms; after it, its steps of ~1e-6 s cost a minute per 20 ms)
             "2-D column 1 x 8 cm, 1 mm cells (10 x 80; d_p %s), bed 0.55 to 3 cm, 1.2 m/s, %g s" % (dp, t_small),
             lambda c, b: continuum_case(c, solver, (0.01, 0.08, 10, 80), bed(solver, 0.55, y1=0.03),
                                         end_time=t_small),
             stops=[MFM_VELOCITY]),
        Case(p + "_cells_large", solver, "cells > 10 d_p",
             "column 2 x 40 cm, 20 mm cells (1 x 20; > 10 d_p = 15 mm%s), bed 0.55 to 10 cm, 1.2 m/s, 0.2 s"
             % ("" if solver == TFM else " of the small species"),
             lambda c, b: continuum_case(c, solver, (0.02, 0.40, 1, 20), bed(solver, 0.55), end_time=0.2),
             stops=[MFM_VELOCITY]),
        Case(p + "_empty", solver, "empty bed",
             "column, alpha_s = 0 everywhere, gas at 1.2 m/s, 0.1 s",
             lambda c, b: continuum_case(c, solver, COL, [], end_time=0.1),
             stops=[MFM_VELOCITY]),
        Case(p + "_one_cell", solver, "all solids in one cell",
             "closed column, one cell (y 0.10-0.105 m) at alpha_s 0.55, the rest empty, no gas flow; it falls 10 cm, 0.2 s",
             lambda c, b: continuum_case(c, solver, COL, bed(solver, 0.55, 0.1001, 0.1049), inlet=0.0, closed=True,
                                         end_time=0.2),
             stops=[MFM_VELOCITY], closed=True),
        Case(p + "_packing", solver, "solids at the packing limit",
             "closed column, bed at alpha_s = maxPacking = 0.60 to 10 cm, no gas flow, 0.1 s",
             lambda c, b: continuum_case(c, solver, COL, bed(solver, 0.60), inlet=0.0, closed=True, end_time=0.1),
             # Refused at start-up (checkSolidsFractions.H): the first step would blow up at any deltaT,
             # so the velocityLimit stop (remedy: a smaller step) is not accepted here.
             stops=[PACKING_START], closed=True),
    ]
    if solver == MFM:
        rows.append(Case("mfm_species_zero", solver, "a species fraction of zero",
                         "binary 1.5/2.5 mm column: alpha.small = 0 everywhere, alpha.large 0.55 to 10 cm, 1.2 m/s, 0.2 s",
                         lambda c, b: continuum_case(c, solver, COL, [((-1, 0.0), (1, 0.10), {"large": 0.55})],
                                                     end_time=0.2),
                         stops=[MFM_VELOCITY]))
    return rows


def dem_dt_case(factor):
    def build(c, b):
        tn, rec = contact_time(b, 5000, 2.5e-3)   # restartBubbling: k_n 5000 N/m, d 2.5 mm
        dem = factor * rec
        dem_case(c, dem_dt=dem, flow_dt=14 * dem, end_time=0.03)
    return build


def dem_rows():
    d = 2.5e-3
    fcc = d * math.sqrt(2.0)    # fcc lattice constant of touching spheres
    one = [(0.015 + i * d, 0.027 + j * d, 0.009 + k * d) for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1)]
    return [
        Case("dem_jet50", DEM, "jet 50 m/s",
             "5 x 15 x 1.5 cm bed (10 x 30 cells), 2185 particles of 2.5 mm, background 1.0 m/s, 10 mm orifice at 50 m/s, 0.03 s",
             lambda c, b: dem_case(c, cells=(10, 30, 1), orifice=(0.02, 0.03), inlet=1.0, jet=50.0, end_time=0.03)),
        Case("dem_dt2x", DEM, "time step 2x",
             "restartBubbling (2185 particles, 1.4 m/s); DEM step 2 x t_c/20 (t_c/20 of `denseBed contact`), flow step 14 DEM steps (2e-4 s), 0.03 s",
             dem_dt_case(2.0), stops=[DEM_STEP]),
        Case("dem_dt5x", DEM, "time step 5x",
             "as dem_dt2x with the DEM step 5 x t_c/20 (flow step 5e-4 s)",
             dem_dt_case(5.0), stops=[DEM_STEP]),
        Case("dem_cells_small", DEM, "cells < d_p",
             "3 x 8 x 1 cm box, 2 mm cells in all three directions (15 x 40 x 5; d_p 2.5 mm), 495 particles, 1.4 m/s, 0.03 s",
             lambda c, b: dem_case(c, box=(0.03, 0.08, 0.01), cells=(15, 40, 5), end_time=0.03)),
        Case("dem_cells_large", DEM, "cells > 10 d_p",
             "6 x 12 x 3 cm box, 30 mm cells (2 x 4 x 1; 12 d_p), 2530 particles, 1.4 m/s, 0.03 s",
             lambda c, b: dem_case(c, box=(0.06, 0.12, 0.03), cells=(2, 4, 1), end_time=0.03,
                                   atoms=["lattice sc 0.0026 origin 0.5 0.5 0.5",
                                          "region fill block 0 0.0594 0 0.026 0 0.0286 units box",
                                          "create_atoms 1 region fill"])),
        Case("dem_overlap", DEM, "particles created overlapping",
             "restartBubbling box, particles on a 2.0 mm lattice (d 2.5 mm: 0.5 mm = 20% overlap with each neighbour, and with the walls), 0.03 s",
             lambda c, b: dem_case(c, end_time=0.03,
                                   atoms=["lattice sc 0.002 origin 0.5 0.5 0.5",
                                          "region fill block 0 0.05 0 0.04 0 0.015 units box",
                                          "create_atoms 1 region fill"]),
             stops=[DEM_OVERLAP]),
        Case("dem_overlap_allowed", DEM, "particles created overlapping",
             "as dem_overlap, with the overlap allowed ('variable maxInitialOverlap equal 0.25'): the limiter "
             "must place alpha_s = 1.02 of the bed cells, then the particles burst apart, 0.03 s",
             lambda c, b: dem_case(c, end_time=0.03,
                                   atoms=["variable maxInitialOverlap equal 0.25",
                                          "lattice sc 0.002 origin 0.5 0.5 0.5",
                                          "region fill block 0 0.05 0 0.04 0 0.015 units box",
                                          "create_atoms 1 region fill"]),
             stops=[DEM_OUTSIDE, DEM_LOST]),
        Case("dem_empty", DEM, "zero particles",
             "restartBubbling without create_atoms (0 particles), gas at 1.4 m/s, 0.02 s",
             lambda c, b: dem_case(c, atoms=None, end_time=0.02)),
        Case("dem_one_cell", DEM, "all particles in one cell",
             "3 x 6 x 1.8 cm box, 6 mm cells (5 x 10 x 3); 27 touching particles of 2.5 mm with their centres in one cell "
             "(centre kernel: 102% solids in it), 1.4 m/s, 0.03 s",
             lambda c, b: dem_case(c, box=(0.03, 0.06, 0.018), cells=(5, 10, 3), atoms=atoms_single(one),
                                   kernel="centre", end_time=0.03),
             stops=[DEM_NO_ROOM]),
        Case("dem_packing", DEM, "solids at the packing limit",
             "restartBubbling box, touching spheres on an fcc lattice (0.74, the densest packing; first planes one "
             "radius from the walls) to 2 cm, centre kernel: cells above 1 - minVoidFraction = 0.7, 1.4 m/s, 0.03 s",
             lambda c, b: dem_case(c, end_time=0.03, kernel="centre",
                                   atoms=["lattice fcc %.12g origin %.12g %.12g %.12g" % ((fcc,) + (d / 2 / fcc,) * 3),
                                          "region fill block 0 %g 0 0.02 0 %g units box" % (0.05 - d / 2 + 1e-9,
                                                                                            0.015 - d / 2 + 1e-9),
                                          "create_atoms 1 region fill"]),
             stops=[DEM_NO_ROOM]),
    ]


# Defects of solvers this runner may not change (denseTfmFoam, denseMfmFoam: owned elsewhere); described in
# docs/stability.md "Stress tests". Such a row is "known defect" while it fails, XPASS once it passes.
KNOWN = {
    # Fixed in session 3 (tfm_packing, mfm_packing: refused at a fresh start near maxPacking;
    # tfm_cells_small: velocityLimit stop; mfm_empty, mfm_species_zero: s and <h> of an absent
    # species written as nan instead of 0/0 or a throw).
}
CASES = dem_rows() + continuum_rows(TFM) + continuum_rows(MFM)
for _r in CASES:
    _r.known = KNOWN.get(_r.name)


# --------------------------------------------------------------------------------------- the checks
def time_dirs(case):
    out = []
    for n in os.listdir(case):
        try:
            t = float(n)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, n)):
            out.append((t, n))
    return [n for t, n in sorted(out)]


def internal_values(text):
    """The internalField of an ASCII field as a flat list of floats."""
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if m is None:
        u = re.search(r"internalField\s+uniform\s+([^;]+);", text)
        return [float(x) for x in u.group(1).strip("() ").split()] if u else []
    body = text[m.end():]
    n = int(m.group(2))
    if m.group(1) == "scalar":
        vals = body.split(")", 1)[0].split()
    else:
        vals = " ".join(re.findall(r"\(([^()]*)\)", body.split(")\n)", 1)[0] + ")")[:n]).split()
    return [float(x) for x in vals]


def check_fields(case, solver, names):
    """Problems found in the written time directories (not 0): nan/inf anywhere, fractions out of [0, 1]."""
    problems, info = [], {}
    dirs = [d for d in time_dirs(case) if float(d) > 0]
    if not dirs:
        return ["no time directory written"], info
    for d in dirs:
        path = os.path.join(case, d)
        for f in sorted(os.listdir(path)):
            fp = os.path.join(path, f)
            if not os.path.isfile(fp):
                continue
            text = open(fp, errors="replace").read()
            if "\x00" in text:
                # binary (liggghts.restart): its bytes can spell 'INF' by chance (one did, at byte 510,783);
                # the same state is checked as text in particles.dump of the same time directory
                continue
            if f == "particles.dump":
                body = text.split("ITEM: ATOMS", 1)[-1].split("\n", 1)[-1]
            else:
                body = text.split("FoamFile", 1)[-1].split("}", 1)[-1] if "FoamFile" in text else text
            m = NAN_RE.search(body)
            if m:
                problems.append("%s/%s holds '%s'" % (d, f, m.group(0)))
        for f in sorted(os.listdir(path)):
            if f.startswith("U") and os.path.isfile(os.path.join(path, f)):
                v = internal_values(open(os.path.join(path, f)).read())
                sp = max([math.sqrt(sum(x * x for x in v[i:i + 3])) for i in range(0, len(v) - 2, 3)] or [0.0])
                info["max|U|"] = max(sp, info.get("max|U|", 0.0))
                if not sp <= SPEED_LIMIT:
                    problems.append("%s/%s: speed up to %.3g m/s > %g m/s" % (d, f, sp, SPEED_LIMIT))
        dump = os.path.join(path, "particles.dump")
        if os.path.isfile(dump):
            rows = [l.split() for l in open(dump).read().split("ITEM: ATOMS", 1)[1].splitlines()[1:] if l.strip()]
            sp = max([math.sqrt(sum(float(x) ** 2 for x in r[5:8])) for r in rows] or [0.0])
            info["max|v_p|"] = max(sp, info.get("max|v_p|", 0.0))
            if not sp <= SPEED_LIMIT:
                problems.append("%s/particles.dump: particle speed up to %.3g m/s > %g m/s" % (d, sp, SPEED_LIMIT))
        fractions = {"denseDemFoam": ["alpha"], "denseTfmFoam": ["alpha.solids"]}.get(
            solver, ["alpha." + n for n in names] + ["alpha.solids"])
        total = None
        for f in fractions:
            fp = os.path.join(path, f)
            if not os.path.isfile(fp):
                problems.append("%s/%s not written" % (d, f))
                continue
            v = internal_values(open(fp).read())
            if not v:
                problems.append("%s/%s: no internalField" % (d, f))
                continue
            lo, hi = min(v), max(v)
            info[f] = (min(lo, info.get(f, (lo, hi))[0]), max(hi, info.get(f, (lo, hi))[1]))
            if lo < -TOL or hi > 1 + TOL or lo != lo or hi != hi:
                problems.append("%s/%s in [%.6g, %.6g], outside [0, 1]" % (d, f, lo, hi))
            if solver == MFM and f != "alpha.solids":
                if total is not None and len(v) != len(total):   # a uniform field against a list
                    v, total = ((v * len(total), total) if len(v) == 1 else (v, total * len(v)))
                total = v if total is None else [a + b for a, b in zip(total, v)]
        if total is not None:
            hi = max(total)
            info["species sum"] = max(hi, info.get("species sum", hi))
            if hi > 1 + TOL:
                problems.append("%s: species sum up to %.6g > 1" % (d, hi))
    return problems, info


def log_floats(out, key):
    vals = []
    for line in out.splitlines():
        i = line.find(key)
        if i >= 0:
            w = line[i + len(key):].replace(";", " ").replace(",", " ").split()
            if w:
                try:
                    vals.append(float(w[0]))
                except ValueError:
                    vals.append(float("nan"))
    return vals


def dump_particles(path):
    text = open(path).read()
    rows = [l.split() for l in text.split("ITEM: ATOMS", 1)[1].splitlines()[1:] if l.strip()]
    return len(rows), sum(float(r[8]) ** 3 for r in rows)


def check_mass(case, solver, out, closed):
    """Problems with the solids volume, and a short note of what was measured."""
    if solver == DEM:
        counts = [int(x) for x in re.findall(r"^DEM: \d+ steps, (\d+) particles", out, re.M)]
        errs = log_floats(out, "mapped/particle volume - 1 = ")
        dumps = [os.path.join(case, d, "particles.dump") for d in time_dirs(case)
                 if os.path.isfile(os.path.join(case, d, "particles.dump"))]
        probs = []
        if not counts:
            return ["no 'DEM: ... particles' line in the log"], ""
        if min(counts) != max(counts):
            probs.append("particle count changed: %d .. %d" % (min(counts), max(counts)))
        if errs and not max(errs) <= 1e-8:
            probs.append("mapped/particle volume - 1 up to %.3g" % max(errs))
        limited = [int(x) for x in re.findall(r"limiter (\d+) cells", out)]
        note = "%d particles in every step" % counts[0]
        if limited and max(limited):
            note += ", limiter on up to %d cells" % max(limited)
        if len(dumps) >= 2:
            (n0, s0), (n1, s1) = dump_particles(dumps[0]), dump_particles(dumps[-1])
            rel = abs(s1 - s0) / s0 if s0 > 0 else abs(s1)
            note += ", sum d^3 first/last dump %.1e" % rel
            if n0 != n1 or rel > 1e-12:
                probs.append("particles.dump: %d -> %d particles, sum r^3 relative change %.3g" % (n0, n1, rel))
        if errs:
            note += ", mapped volume %.1e" % max(errs)
        return probs, note
    vs = log_floats(out, "solids volume ")
    if not vs:
        return ["no 'solids volume' in the log"], ""
    v0 = vs[0]
    if v0 <= 0:
        if max(abs(v) for v in vs) > 0:
            return ["solids appeared in an empty bed: up to %.3g m3" % max(vs)], ""
        return [], "solids volume 0 in every step"
    dev = max(abs(v - v0) for v in vs) / v0
    if closed:
        note = "solids volume %.1e rel." % dev
        return ([] if dev <= MASS_TOL else ["solids volume changed by %.3g relative (closed case)" % dev]), note
    grow = (max(vs) - v0) / v0
    note = "solids volume change %+.2g relative (open outlet), largest growth %.0e" % ((vs[-1] - v0) / v0,
                                                                                       max(grow, 0.0))
    return ([] if grow <= MASS_TOL else ["solids volume grew by %.3g relative (open case)" % grow]), note


def number(x):
    try:
        return float(x.rstrip(";,"))
    except ValueError:
        return float("nan")


def check_log(out):
    """Problems in the log of a run that exited 0: nan/inf after the start of the time loop, a speed
    above SPEED_LIMIT in a 'max|U...| <value>' entry, no 'End'."""
    problems = []
    loop = out.split("Starting time loop", 1)[-1]
    m = NAN_RE.search(loop)
    if m:
        line = next(l for l in loop.splitlines() if NAN_RE.search(l))
        problems.append("log shows '%s': %s" % (m.group(0), line.strip()[:120]))
    speed_re = re.compile(r"max\|U[.\w]*\| (\S+)")
    lines = [l for l in out.splitlines() if speed_re.search(l)]
    for k, l in enumerate(lines):
        if any(not number(x) <= SPEED_LIMIT for x in speed_re.findall(l)):
            top = max(number(x) for l2 in lines for x in speed_re.findall(l2))
            problems.append("log: speed above %g m/s (largest %.3g m/s), first: '%s' at step %d"
                            % (SPEED_LIMIT, top, l.strip()[:100], k + 1))
            break
    if not re.search(r"^End\s*$", out, re.M):
        problems.append("exit 0 without 'End'")
    return problems


def self_test():
    """The checks must catch what they are for: a nan, a fraction out of [0, 1], a species sum above 1, a
    speed above the limit, solids lost in a closed case, a changed particle count. Raises SystemExit."""
    d = tempfile.mkdtemp(prefix="stress.selftest.")
    try:
        def write(t, name, values):
            os.makedirs(os.path.join(d, t), exist_ok=True)
            write_field(os.path.join(d, t, name), "volScalarField", name, "[0 0 0 0 0 0 0]",
                  "nonuniform List<scalar> %d(%s)" % (len(values), " ".join(values)), [])
        write("0.1", "alpha.solids", ["0.2", "0.4"])
        ok = check_fields(d, TFM, ["solids"])[0] == []
        write("0.2", "alpha.solids", ["0.2", "1.2"])
        out_of_range = check_fields(d, TFM, ["solids"])[0]
        write("0.2", "alpha.solids", ["0.2", "nan"])
        nan = check_fields(d, TFM, ["solids"])[0]
        shutil.rmtree(os.path.join(d, "0.2"))
        write("0.1", "alpha.a", ["0.6", "0.1"])
        write("0.1", "alpha.b", ["0.5", "0.1"])
        write("0.1", "alpha.solids", ["1.1", "0.2"])
        total = check_fields(d, MFM, ["a", "b"])[0]
        loop = "Starting time loop\nmax|U.solids| 1 max|U.gas| 2\n"
        speed = check_log(loop + "max|U.solids| 250 max|U.gas| 3\nEnd\n")
        log_nan = check_log(loop + "max|U.solids| -nan max|U.gas| 3\nEnd\n")
        log_ok = check_log(loop + "End\n")
        lost = check_mass(d, TFM, "solids volume 1e-06\nsolids volume 0.99e-06\n", True)[0]
        kept = check_mass(d, TFM, "solids volume 1e-06\nsolids volume 1e-06\n", True)[0]
        count = check_mass(d, DEM, "DEM: 20 steps, 10 particles\nDEM: 20 steps, 9 particles\n", True)[0]
    finally:
        shutil.rmtree(d, ignore_errors=True)
    checks = [("bounded fields pass", ok), ("alpha 1.2 caught", out_of_range), ("nan in a field caught", nan),
              ("species sum 1.1 caught", total), ("speed 250 m/s caught", speed), ("-nan in the log caught", log_nan),
              ("a clean log passes", log_ok == []), ("1% solids lost caught", lost), ("kept solids pass", kept == []),
              ("lost particle caught", count)]
    bad = [name for name, result in checks if not result]
    if bad:
        raise SystemExit("FAIL: self-test of the checks: %s" % ", ".join(bad))


def run_case(row, bin_dir, scratch):
    """(outcome, exit, message, seconds, notes)."""
    case = os.path.join(scratch, row.name)
    env = dict(os.environ)
    env["PWD"] = case
    names = row.build(case, bin_dir) or []
    for tool in ["blockMesh"] + (["setFields"] if row.solver != DEM else []):
        r = subprocess.run([tool], cwd=case, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        open(os.path.join(case, "log." + tool), "wb").write(r.stdout)
        if r.returncode != 0:
            return "FAIL", r.returncode, "%s failed: %s" % (tool, r.stdout.decode(errors="replace")[-300:]), 0.0, ""
    t0 = time.time()
    try:
        r = subprocess.run([os.path.join(bin_dir, row.solver)], cwd=case, env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, timeout=row.timeout)
        rc, out = r.returncode, r.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        open(os.path.join(case, "log." + row.solver), "wb").write(e.stdout or b"")
        return "FAIL", "timeout", "no exit within %d s (a hang)" % row.timeout, time.time() - t0, ""
    secs = time.time() - t0
    open(os.path.join(case, "log." + row.solver), "w").write(out)
    if rc < 0 or rc >= 128:
        sig = -rc if rc < 0 else rc - 128
        return "FAIL", "signal %d" % sig, "crashed (signal %d%s): %s" % (
            sig, {8: ", SIGFPE", 11: ", SIGSEGV", 6: ", SIGABRT"}.get(sig, ""), last_state(out)), secs, ""
    if rc != 0:
        err = stop_message(out)
        for label, cause, remedy in row.stops:
            if re.search(cause, out, re.S) and re.search(remedy, out, re.S):
                return "stopped", rc, err, secs, "accepted: " + label
        return "FAIL", rc, "stopped without an accepted cause + remedy: " + err, secs, ""
    problems = check_log(out)
    p, info = check_fields(case, row.solver, names)
    problems += p
    p, note = check_mass(case, row.solver, out, row.closed)
    problems += p
    ranges = ", ".join("%s [%.3g, %.3g]" % (k, v[0], v[1]) if isinstance(v, tuple) else
                       "%s %.3g m/s" % (k, v) if "|" in k else "%s <= %.3g" % (k, v)
                       for k, v in info.items())
    notes = "; ".join(filter(None, [ranges, note]))
    if problems:
        return "FAIL", rc, "; ".join(problems), secs, notes
    return "survived", rc, "bounded", secs, notes


def last_state(out):
    """The last time and the last lines with a fraction range and a speed before a crash."""
    keep = []
    lines = out.splitlines()
    for key in ("Time = ", "alpha.solids: min", "max|U", "DEM: ", "terminate called", "what():", "Reading field"):
        ls = [l.strip() for l in lines if l.strip().startswith(key) or (key == "max|U" and key in l)]
        if ls and (key != "Reading field" or not keep):
            keep.append(ls[-1][:160] + (" (the last line before the crash)" if key == "Reading field" else ""))
    return " / ".join(keep)


def stop_message(out):
    """The error lines of a stopped run, in one line."""
    lines = out.splitlines()
    for key in ("LIGGGHTS stopped the run", "--> FOAM FATAL", "ERROR"):
        for i, l in enumerate(lines):
            if key in l:
                text = " ".join(x.strip() for x in lines[i:i + 8] if x.strip() and not x.startswith("    From ")
                                and "in file" not in x)
                return text.replace("--> FOAM FATAL ERROR:", "").replace("--> FOAM FATAL IO ERROR:", "").strip()
    return " ".join(lines[-3:]).strip()


def cell(s, width=700):
    s = s if len(s) <= width else s[:width - 3] + "..."
    return s.replace("|", "\\|")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bin")
    ap.add_argument("--only", default="")
    ap.add_argument("--keep", help="keep the cases in this directory")
    ap.add_argument("--markdown")
    ap.add_argument("--update-doc")
    ap.add_argument("--list", action="store_true")
    a = ap.parse_args()
    if a.list:
        for r in CASES:
            print(r.name)
        return 0
    self_test()
    bin_dir = os.path.abspath(a.bin)
    only = [x for x in a.only.split(",") if x]
    unknown = [x for x in only if x not in [r.name for r in CASES]]
    if unknown:
        raise SystemExit("unknown case(s) %s; valid: %s" % (unknown, ", ".join(r.name for r in CASES)))
    os.environ["LD_LIBRARY_PATH"] = os.path.join(bin_dir, "..", "lib") + (
        ":" + os.environ["LD_LIBRARY_PATH"] if os.environ.get("LD_LIBRARY_PATH") else "")
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    if a.keep:
        os.makedirs(a.keep, exist_ok=True)
        scratch = tempfile.mkdtemp(prefix="stress.", dir=a.keep)
    else:
        scratch = tempfile.mkdtemp(prefix="stress.")
    lines = ["| # | case | solver | scenario | set-up | exit | wall [s] | outcome | message / measured |",
             "|---|---|---|---|---|---|---|---|---|"]
    counts, k, total = {}, 0, 0.0
    try:
        for r in CASES:
            if only and r.name not in only:
                continue
            k += 1
            if not os.access(os.path.join(bin_dir, r.solver), os.X_OK):
                outcome, rc, msg, secs, notes = "skipped", "-", "%s not built" % r.solver, 0.0, ""
            else:
                outcome, rc, msg, secs, notes = run_case(r, bin_dir, scratch)
                if outcome != "FAIL" and secs > r.timeout:
                    outcome, msg = "FAIL", "took %.0f s, over its wall-time bound %d s" % (secs, r.timeout)
            total += secs
            msg = msg.replace(scratch + "/", "")
            if r.known:
                if outcome == "FAIL":
                    outcome, msg = "known defect", msg + " [" + r.known + "]"
                elif outcome in ("survived", "stopped"):
                    outcome, msg = "XPASS", "now %s: %s (make it a normal row)" % (outcome, msg)
            counts[outcome] = counts.get(outcome, 0) + 1
            text = msg + ("; " + notes if notes else "")
            lines.append("| %d | %s | %s | %s | %s | %s | %.1f | %s | %s |"
                         % (k, r.name, r.solver, r.scenario, cell(r.what, 250), rc, secs, outcome, cell(text)))
            print("%-12s %s (exit %s, %.1f s): %s" % (outcome, r.name, rc, secs, text[:300]), flush=True)
    finally:
        if not a.keep:
            shutil.rmtree(scratch, ignore_errors=True)
        else:
            print("cases kept in", scratch)
    failed = counts.get("FAIL", 0) + counts.get("XPASS", 0)
    summary = ", ".join("%d %s" % (v, key) for key, v in sorted(counts.items()))
    table = "\n".join(lines) + "\n\n%d cases: %s; solver wall time %.0f s in all.\n" % (k, summary, total)
    print()
    print(table)
    if a.markdown:
        open(a.markdown, "w").write(table)
    if a.update_doc:
        text = open(a.update_doc).read()
        if BEGIN not in text or END not in text:
            raise SystemExit("%s: no '%s' ... '%s' markers" % (a.update_doc, BEGIN, END))
        head, rest = text.split(BEGIN, 1)
        open(a.update_doc, "w").write(head + BEGIN + "\n" + table + END + rest.split(END, 1)[1])
    print("PASS" if failed == 0 else "FAIL: %d case(s)" % failed)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
