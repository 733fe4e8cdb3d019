"""Cases and field comparison for the np = 1 against np = 2 tests of denseTfmFoam and denseMfmFoam
(issue #10 "Reliability" item 2; docs/parallel.md).

The case is a pseudo-2D bed, 0.08 m wide and 0.24 m tall, 16 x 48 cells of 5 mm, 1.5 mm glass (TFM) or a
1.5/2.5 mm 50/50 glass mixture (MFM) filled to 0.14 m at a solids fraction of 0.55.  The gas enters through
the whole bottom at a background velocity and through a 1 cm jet off the centre (x = 0.025 to 0.035 m) (patch `jet`) at a higher one, so
that a void forms over the jet and the bed moves; the top is an outlet at p = 0.  Fixed time step, tight
linear-solver tolerances (p 1e-13, alpha 1e-15, Theta 1e-14, relTol 0) and 17-digit ASCII fields, so that what
differs between a serial and a decomposed run is round-off and solver tolerance, not the written precision.

make_case(dir, solver, ...) writes the case; compare(a, b, fields) returns per-field max |a - b| and
max |a| over the cells; read_internal reads an ASCII internal field."""
import os
import re

SOLIDS = {"denseTfmFoam": [("solids", 1.5e-3, 2526.0, 0.55)],
          "denseMfmFoam": [("small", 1.5e-3, 2526.0, 0.275), ("large", 2.5e-3, 2526.0, 0.275)]}

XS, NX = (0.0, 0.025, 0.035, 0.08), (5, 2, 9)
HEADER = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"


def fields(solver):
    """The fields compared: alpha and U of every solids phase, U.gas, p and Theta."""
    names = [s[0] for s in SOLIDS[solver]]
    return ["alpha." + n for n in names] + ["U." + n for n in names] + ["U.gas", "p", "Theta"]


def _write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def _field(case, cls, name, dims, internal, bcs):
    body = HEADER % (cls, name) + "dimensions %s;\ninternalField %s;\nboundaryField\n{\n" % (dims, internal)
    for patch in ("inlet", "jet", "outlet", "walls"):
        body += "    %-7s { %s }\n" % (patch, bcs[patch])
    body += "    frontBack { type empty; }\n}\n"
    _write(os.path.join(case, "0", name), body)


def make_case(case, solver, u_background=1.0, u_jet=5.0, delta_t=2e-4, steps=400, bed_top=0.14):
    species = SOLIDS[solver]
    # Mesh: three blocks across (0.025 | 0.01 jet | 0.045 m), 5 + 2 + 9 cells, 48 cells up.  The jet is off
    # the centre, so that the flow is not symmetric about the vertical cut x = 0.04 of simple-x.
    xs, nx = XS, NX
    H, ny, D = 0.24, 48, 0.005
    verts, blocks = [], []
    for z in (0.0, D):
        for y in (0.0, H):
            for x in xs:
                verts.append("(%g %g %g)" % (x, y, z))
    v = lambda i, top, back: i + 4 * top + 8 * back   # noqa: E731
    for b in range(3):
        blocks.append("hex (%d %d %d %d %d %d %d %d) (%d %d 1) simpleGrading (1 1 1)"
                      % (v(b, 0, 0), v(b + 1, 0, 0), v(b + 1, 1, 0), v(b, 1, 0),
                         v(b, 0, 1), v(b + 1, 0, 1), v(b + 1, 1, 1), v(b, 1, 1), nx[b], ny))
    bottom = lambda b: "(%d %d %d %d)" % (v(b, 0, 0), v(b + 1, 0, 0), v(b + 1, 0, 1), v(b, 0, 1))  # noqa: E731
    top = lambda b: "(%d %d %d %d)" % (v(b, 1, 0), v(b, 1, 1), v(b + 1, 1, 1), v(b + 1, 1, 0))  # noqa: E731
    fb = " ".join("(%d %d %d %d)" % (v(b, 0, 0), v(b, 1, 0), v(b + 1, 1, 0), v(b + 1, 0, 0)) for b in range(3)) \
        + " " + " ".join("(%d %d %d %d)" % (v(b, 0, 1), v(b + 1, 0, 1), v(b + 1, 1, 1), v(b, 1, 1)) for b in range(3))
    _write(os.path.join(case, "system", "blockMeshDict"), HEADER % ("dictionary", "blockMeshDict") +
           "convertToMeters 1;\nvertices (%s);\nblocks (%s);\nboundary\n(\n" % (" ".join(verts), " ".join(blocks)) +
           "    inlet { type patch; faces (%s %s); }\n" % (bottom(0), bottom(2)) +
           "    jet { type patch; faces (%s); }\n" % bottom(1) +
           "    outlet { type patch; faces (%s %s %s); }\n" % (top(0), top(1), top(2)) +
           "    walls { type wall; faces ((%d %d %d %d) (%d %d %d %d)); }\n"
           % (v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0), v(3, 0, 0), v(3, 1, 0), v(3, 1, 1), v(3, 0, 1)) +
           "    frontBack { type empty; faces (%s); }\n);\n" % fb)

    end = steps * delta_t
    _write(os.path.join(case, "system", "controlDict"), HEADER % ("dictionary", "controlDict") +
           "application %s;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime %.12g;\n"
           "deltaT %.12g;\nadjustTimeStep no;\nwriteControl timeStep;\nwriteInterval %d;\npurgeWrite 0;\n"
           "writeFormat ascii;\nwritePrecision 17;\ntimeFormat general;\ntimePrecision 8;\n"
           "runTimeModifiable false;\n" % (solver, end, delta_t, steps))
    div = []
    for n, *_ in species:
        div += ["div(phi.%s,alpha.%s) Gauss vanLeer;" % (n, n), "div(alphaPhi.%s,U.%s) Gauss upwind;" % (n, n),
                "div(stress.%s) Gauss linear;" % n]
    div += ["div(alphaPhi.gas,U.gas) Gauss upwind;", "div(stress.gas) Gauss linear;",
            "div(alphaPhi.solids,Theta) Gauss upwind;" if solver == "denseTfmFoam" else "div(nPhi,Theta) Gauss upwind;"]
    _write(os.path.join(case, "system", "fvSchemes"), HEADER % ("dictionary", "fvSchemes") +
           "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
           "divSchemes\n{\n    default none;\n" + "".join("    %s\n" % d for d in div) + "}\n"
           "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
           "snGradSchemes { default corrected; }\n")
    _write(os.path.join(case, "system", "fvSolution"), HEADER % ("dictionary", "fvSolution") +
           "solvers\n{\n"
           "    \"alpha.*\" { solver PCG; preconditioner DIC; tolerance 1e-15; relTol 0; nLimiterIter 3; }\n"
           "    \"p.*\" { solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0; }\n"
           "    \"Theta.*\" { solver PBiCGStab; preconditioner DILU; tolerance 1e-14; relTol 0; }\n}\n"
           "PIMPLE { nOuterCorrectors 1; nCorrectors 1; nNonOrthogonalCorrectors 0; }\n")
    _write(os.path.join(case, "system", "setFieldsDict"), HEADER % ("dictionary", "setFieldsDict") +
           "defaultFieldValues ( %s );\n" % " ".join("volScalarFieldValue alpha.%s 0" % n for n, *_ in species) +
           "regions ( boxToCell { box (-1 -1 -1) (1 %.12g 1); fieldValues ( %s ); } );\n"
           % (bed_top, " ".join("volScalarFieldValue alpha.%s %.12g" % (n, a) for n, _, _, a in species)))
    _write(os.path.join(case, "constant", "g"), HEADER % ("uniformDimensionedVectorField", "g") +
           "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n")

    gasProps = "gas { density 1.2; viscosity 1.8e-5; }\n"
    friction = "frictionalPressure JohnsonJackson;\nJohnsonJacksonCoeffs { Fr 0.05; eta 2; p 5; alphaMinFriction 0.50; }\n"
    if solver == "denseTfmFoam":
        _write(os.path.join(case, "constant", "tfmProperties"), HEADER % ("dictionary", "tfmProperties") +
               "dragModel ErgunWenYu;\nradialDistribution MaAhmadi;\nmaxPacking 0.60;\nrestitution 0.97;\n"
               "granularTemperature algebraic;\nparticles { diameter 1.5e-3; density 2526; }\n" + gasProps + friction)
        theta = ("[0 2 -2 0 0 0 0]", "uniform 0")
    else:
        _write(os.path.join(case, "constant", "mfmProperties"), HEADER % ("dictionary", "mfmProperties") +
               "species\n{\n" + "".join("    %s { diameter %.12g; density %.12g; }\n" % (n, d, r)
                                       for n, d, r, _ in species) + "}\n"
               "dragModel ErgunWenYu;\nradialDistribution MaAhmadi;\nmaxPacking 0.60;\nrestitution 0.97;\n"
               + gasProps + friction)
        m = 2526.0 * 3.141592653589793 * 1.5e-3 ** 3 / 6
        theta = ("[1 2 -2 0 0 0 0]", "uniform %.17g" % (m * 1e-4))

    for n, *_ in species:
        _field(case, "volScalarField", "alpha." + n, "[0 0 0 0 0 0 0]", "uniform 0",
               {"inlet": "type fixedValue; value uniform 0;", "jet": "type fixedValue; value uniform 0;",
                "outlet": "type inletOutlet; phi phi.%s; inletValue uniform 0; value uniform 0;" % n,
                "walls": "type zeroGradient;"})
        _field(case, "volVectorField", "U." + n, "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
               {"inlet": "type slip;", "jet": "type slip;",
                "outlet": "type inletOutlet; phi phi.%s; inletValue uniform (0 0 0); value uniform (0 0 0);" % n,
                "walls": "type slip;"})
    _field(case, "volVectorField", "U.gas", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
           {"inlet": "type fixedValue; value uniform (0 %.12g 0);" % u_background,
            "jet": "type fixedValue; value uniform (0 %.12g 0);" % u_jet,
            "outlet": "type pressureInletOutletVelocity; phi phi.gas; value uniform (0 0 0);",
            "walls": "type slip;"})
    _field(case, "volScalarField", "p", "[1 -1 -2 0 0 0 0]", "uniform 0",
           {"inlet": "type fixedFluxPressure; value uniform 0;", "jet": "type fixedFluxPressure; value uniform 0;",
            "outlet": "type fixedValue; value uniform 0;", "walls": "type fixedFluxPressure; value uniform 0;"})
    _field(case, "volScalarField", "Theta", theta[0], theta[1],
           {"inlet": "type zeroGradient;", "jet": "type zeroGradient;", "outlet": "type zeroGradient;",
            "walls": "type zeroGradient;"})
    return end


def cell_centres():
    """Cell centres (x, y) in blockMesh's order: block by block, x fastest within a block."""
    out = []
    for b in range(3):
        dx = (XS[b + 1] - XS[b]) / NX[b]
        for j in range(48):
            for i in range(NX[b]):
                out.append((XS[b] + (i + 0.5) * dx, (j + 0.5) * 0.005))
    return out


def decompose_dict(case, method, n=2):
    """system/decomposeParDict for 2 subdomains: simple-x (a vertical cut at x = 0.04 m, beside the jet and
    through the bubble), simple-y (a horizontal cut at 0.12 m, through the bed) or manual-diagonal (a staircase
    from (0, 0.04) to (0.08, 0.12) m: processor faces of both orientations, crossing the jet and the bed;
    constant/cellDecomposition)."""
    if method == "simple-x":
        body = "method simple;\nsimpleCoeffs { n (%d 1 1); delta 0.001; }\n" % n
    elif method == "simple-y":
        body = "method simple;\nsimpleCoeffs { n (1 %d 1); delta 0.001; }\n" % n
    elif method == "manual-diagonal":
        procs = [1 if y > 0.04 + x else 0 for x, y in cell_centres()]
        _write(os.path.join(case, "constant", "cellDecomposition"), HEADER % ("labelList", "cellDecomposition") +
               "%d\n(\n%s\n)\n" % (len(procs), "\n".join(str(q) for q in procs)))
        body = "method manual;\nmanualCoeffs { dataFile \"cellDecomposition\"; }\n"
    else:
        body = "method %s;\n" % method
    _write(os.path.join(case, "system", "decomposeParDict"), HEADER % ("dictionary", "decomposeParDict") +
           "numberOfSubdomains %d;\n" % n + body)


def read_internal(path):
    """Values of an ASCII internal field (scalar or vector; uniform or nonuniform), flattened."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if m is None:
        u = re.search(r"internalField\s+uniform\s+([^;]+);", text).group(1).strip()
        return [float(x) for x in u.strip("()").split()], True
    n = int(m.group(2))
    body = text[m.end():]
    if m.group(1) == "scalar":
        vals = [float(x) for x in body.split(")")[0].split()]
        assert len(vals) == n, (path, len(vals), n)
        return vals, False
    vecs = re.findall(r"\(([^()]*)\)", body)[:n]
    assert len(vecs) == n, (path, len(vecs), n)
    return [float(c) for v in vecs for c in v.split()], False


def compare(a, b, names):
    """{field: (max |a - b|, max |a|)} over the cells of the two time directories a and b."""
    out = {}
    for f in names:
        x, ux = read_internal(os.path.join(a, f))
        y, uy = read_internal(os.path.join(b, f))
        if ux and not uy:
            x = x * (len(y) // len(x))
        if uy and not ux:
            y = y * (len(x) // len(y))
        if len(x) != len(y):
            raise ValueError("%s: %d against %d values" % (f, len(x), len(y)))
        out[f] = (max(abs(p - q) for p, q in zip(x, y)), max(abs(p) for p in x))
    return out
