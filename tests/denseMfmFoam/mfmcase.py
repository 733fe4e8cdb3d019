"""Write a denseMfmFoam case: the 1 x 60 cell column of tests/denseTfmFoam/column (0.01 x 0.30 m),
N species with a bed region of given species fractions, and constant/mfmProperties.
Usage (as a module): make_case(dir, species=[(name, d, rho, alpha_in_bed)], bed=(y0, y1), inlet=U0,
closed=False, restitution=0.97, friction=True, drag="ErgunWenYu", theta0=0.0, endTime, deltaT, adjust)."""
import os
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
COLUMN = os.path.join(HERE, "..", "denseTfmFoam", "column")


def write_field(path, cls, obj, dims, internal, patches):
    """An OpenFOAM field file: header, dimensions, internalField, one line per patch (name, entries)."""
    with open(path, "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % (cls, obj))
        f.write("dimensions %s;\ninternalField %s;\nboundaryField\n{\n" % (dims, internal))
        for name, bc in patches:
            f.write("    %-9s { %s }\n" % (name, bc))
        f.write("}\n")


def make_case(case, species, bed=(0.0, 0.10), inlet=0.0, closed=False, restitution=0.97, friction=True,
              drag="ErgunWenYu", theta0=0.0, end_time=0.5, delta_t=1e-4, adjust=True, extra=""):
    if os.path.exists(case):
        shutil.rmtree(case)
    os.makedirs(os.path.join(case, "0"))
    shutil.copytree(os.path.join(COLUMN, "system"), os.path.join(case, "system"))
    os.makedirs(os.path.join(case, "constant"))
    shutil.copy(os.path.join(COLUMN, "constant", "g"), os.path.join(case, "constant", "g"))
    outlet_wall = closed
    z = "uniform 0"
    vz = "uniform (0 0 0)"
    fb = ("frontBack", "type empty;")
    for name, d, rho, a in species:
        write_field(os.path.join(case, "0", "alpha." + name), "volScalarField", "alpha." + name,
               "[0 0 0 0 0 0 0]", z,
               [("inlet", "type fixedValue; value uniform 0;"),
                ("outlet", "type zeroGradient;" if outlet_wall else
                 "type inletOutlet; phi phi.%s; inletValue uniform 0; value uniform 0;" % name),
                ("walls", "type zeroGradient;"), fb])
        write_field(os.path.join(case, "0", "U." + name), "volVectorField", "U." + name, "[0 1 -1 0 0 0 0]", vz,
               [("inlet", "type slip;"),
                ("outlet", "type slip;" if outlet_wall else
                 "type inletOutlet; phi phi.%s; inletValue uniform (0 0 0); value uniform (0 0 0);" % name),
                ("walls", "type slip;"), fb])
    write_field(os.path.join(case, "0", "U.gas"), "volVectorField", "U.gas", "[0 1 -1 0 0 0 0]", vz,
           [("inlet", "type fixedValue; value uniform (0 %.12g 0);" % inlet),
            ("outlet", "type slip;" if outlet_wall else
             "type pressureInletOutletVelocity; phi phi.gas; value uniform (0 0 0);"),
            ("walls", "type slip;"), fb])
    write_field(os.path.join(case, "0", "p"), "volScalarField", "p", "[1 -1 -2 0 0 0 0]", z,
           [("inlet", "type fixedFluxPressure; value uniform 0;"),
            ("outlet", "type fixedFluxPressure; value uniform 0;" if outlet_wall else
             "type fixedValue; value uniform 0;"),
            ("walls", "type fixedFluxPressure; value uniform 0;"), fb])
    write_field(os.path.join(case, "0", "Theta"), "volScalarField", "Theta", "[1 2 -2 0 0 0 0]",
           "uniform %.12g" % theta0,
           [("inlet", "type zeroGradient;"), ("outlet", "type zeroGradient;"),
            ("walls", "type zeroGradient;"), fb])
    if closed:
        bm = os.path.join(case, "system", "blockMeshDict")
        s = open(bm).read().replace("outlet    { type patch;", "outlet    { type wall;")
        open(bm, "w").write(s)
    cd = os.path.join(case, "system", "controlDict")
    lines = []
    for line in open(cd):
        key = line.split()[0] if line.split() else ""
        if key == "application":
            line = "application     denseMfmFoam;\n"
        elif key == "endTime":
            line = "endTime         %.12g;\n" % end_time
        elif key == "deltaT":
            line = "deltaT          %.12g;\n" % delta_t
        elif key == "adjustTimeStep":
            line = "adjustTimeStep  %s;\n" % ("yes" if adjust else "no")
        elif key == "writeInterval":
            line = "writeInterval   %.12g;\n" % end_time
        lines.append(line)
    open(cd, "w").write("".join(lines))
    # fvSchemes/fvSolution for the species names.
    fs = os.path.join(case, "system", "fvSchemes")
    div = ["    div(phi.%s,alpha.%s)    Gauss vanLeer;" % (n, n) for n, *_ in species]
    div += ["    div(alphaPhi.%s,U.%s)   Gauss upwind;" % (n, n) for n, *_ in species]
    div += ["    div(stress.%s)          Gauss linear;" % n for n, *_ in species]
    div += ["    div(alphaPhi.gas,U.gas)         Gauss upwind;", "    div(nPhi,Theta)                 Gauss upwind;",
            "    div(stress.gas)                 Gauss linear;"]
    s = open(fs).read()
    a, b = s.index("divSchemes"), s.index("laplacianSchemes")
    s = s[:a] + "divSchemes\n{\n    default                         none;\n" + "\n".join(div) + "\n}\n" + s[b:]
    open(fs, "w").write(s)
    fv = os.path.join(case, "system", "fvSolution")
    s = open(fv).read().replace('"alpha.solids.*"', '"alpha.*"')
    open(fv, "w").write(s)
    # setFields: the bed region.
    with open(os.path.join(case, "system", "setFieldsDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object setFieldsDict; }\n")
        f.write("defaultFieldValues ( %s );\n" % " ".join("volScalarFieldValue alpha.%s 0" % n for n, *_ in species))
        f.write("regions ( boxToCell { box (-1 %.12g -1) (1 %.12g 1); fieldValues ( %s ); } );\n"
                % (bed[0], bed[1], " ".join("volScalarFieldValue alpha.%s %.12g" % (n, a) for n, _, _, a in species)))
    with open(os.path.join(case, "constant", "mfmProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object mfmProperties; }\n")
        f.write("species\n{\n")
        for n, d, rho, _ in species:
            f.write("    %s { diameter %.12g; density %.12g; }\n" % (n, d, rho))
        f.write("}\n")
        f.write("dragModel %s;\nradialDistribution MaAhmadi;\nmaxPacking 0.60;\nrestitution %.12g;\n"
                % (drag, restitution))
        f.write("gas { density 1.2; viscosity 1.8e-5; }\n")
        if friction:
            f.write("frictionalPressure JohnsonJackson;\n"
                    "JohnsonJacksonCoeffs { Fr 0.05; eta 2; p 5; alphaMinFriction 0.50; }\n")
        f.write(extra)
