#!/usr/bin/python3
"""Cases for the DPMFoam (Goldschmidt) vs denseDemFoam benchmark (bench/dpm/README.md).

  make_cases.py settle RUN      LIGGGHTS-only settling of the tutorial's 24,750-parcel lattice (no gas)
  make_cases.py dpm RUN T [--name NAME] [--write-interval W] [--cloud-interval C]
                                DPMFoam case: the Debian tutorial, parcels started from the settled bed;
                                W: restart time directories every W s (last 3 kept), C: parcel output
  make_cases.py dem RUN T [--flow-step DT] [--name NAME] [--start settled|lattice]
                                denseDemFoam case: the same bed, domain, mesh, inlet and particles

RUN is the run folder (bench/dpm/run); T the simulated time of both comparison runs.
"""
import gzip, math, os, re, shutil, sys

TUT = "/usr/share/doc/openfoam-examples/examples/lagrangian/DPMFoam/Goldschmidt"
TUT_ALT = "/usr/share/openfoam/tutorials/lagrangian/DPMFoam/Goldschmidt"
# Geometry of the tutorial (blockMeshDict, scale 0.001): x = depth, y = width, z = height.
X0, X1, Y0, Y1, Z0, Z1 = -0.0075, 0.0075, -0.075, 0.075, 0.0, 0.45
# DPMFoam's wall-collision model acts on wall patches only; frontAndBack is a symmetry patch, where a
# parcel rebounds when its centre reaches the plane (localInteraction, e 0.97, mu 0.09). The DEM walls
# that give the same room to the particle centres stand one radius outside the mesh (less 50 um, so that
# a centre pressed onto the wall stays inside the mesh, as denseDemFoam requires).
XW = 0.0075 + 0.00125 - 0.00005
XW_LATTICE = 0.0075 + 0.00125 - 0.00025   # lattice start (no settled positions to keep): 0.25 mm margin
NX, NY, NZ = 2, 30, 90
D, RHO_P = 0.0025, 2526.0
RHO_G, NU_G = 1.2, 1e-5            # transportProperties: rho.air 1.2, nu 1e-5 -> mu 1.2e-5 Pa s
U_IN = 1.875                       # 0/U.air bottom: interstitialInletVelocity (superficial, alpha = 1 below)
# DPMFoam contact (kinematicCloudProperties): Hertz, E = 1e8, nu = 0.35, alpha = 0.02 (e = 0.972),
# mu = 0.10; walls E = 1e8, nu = 0.23, alpha = 0.01 (e = 0.986), mu = 0.09.
E_P, NU_P, E_W, NU_W = 1e8, 0.35, 1e8, 0.23
EN_PP, EN_PW = 0.972, 0.986        # from alpha by integrating the Tsuji-type law (README)
MU_PP, MU_PW = 0.10, 0.09
# denseDemFoam: linear spring with the Hertz contact time at 1 m/s (README: kn 1.0e4 N/m, t_c 1.0e-4 s)
KN = 1.0e4
KN_W = 1.5e4                       # particle-wall: Hertz wall contact time at 1 m/s (1.17e-4 s)
# front/back (x): DPMFoam reflects a parcel's centre at the symmetry plane at once; a stiffer spring keeps
# an impact's overlap inside the 50 um margin (1.5e4 let one reach 111 um at 0.42 s; 1e5: 43 um by
# delta ~ v sqrt(m/k)), contact time 4.5e-5 s = 9 DEM steps
KN_XW = 1e5
ET = 0.97                          # tangential: DPMFoam's etaT = etaN, as lightly damped as the normal
DT_DEM = 5e-6
DT_FLOW_DPM = 2e-5                 # tutorial deltaT
DT_FLOW_DEM = 1e-4



def p_inlet_function(every):
    """The function object writing the area-averaged pressure of the inlet patch every `every` steps."""
    return """    pInlet
    {
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        regionType      patch;
        name            bottom;
        operation       areaAverage;
        fields          (p);
        writeFields     false;
        log             false;
        writeControl    timeStep;
        writeInterval   %d;
    }
""" % every

def tutorial():
    for t in (TUT_ALT, TUT):
        if os.path.isdir(t):
            return t
    sys.exit("Goldschmidt tutorial not found (apt-get install openfoam-examples)")


def read_positions(path):
    op = gzip.open if path.endswith(".gz") else open
    with op(path, "rt") as f:
        txt = f.read()
    pts = re.findall(r"^\(\s*([-0-9.eE+]+)\s+([-0-9.eE+]+)\s+([-0-9.eE+]+)\s*\)\s*$", txt, re.M)
    return [tuple(map(float, p)) for p in pts]


def tutorial_positions():
    t = tutorial()
    p = os.path.join(t, "constant", "kinematicCloudPositions")
    return read_positions(p + ".gz" if os.path.exists(p + ".gz") else p)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def settled_positions(run):
    """id x y z from the settling dump (LIGGGHTS dump custom, sorted by id)."""
    path = os.path.join(run, "settle", "settled.dump")
    with open(path) as f:
        lines = f.read().splitlines()
    i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    cols = lines[i].split()[2:]
    out = []
    for l in lines[i + 1:]:
        v = l.split()
        if len(v) == len(cols):
            r = dict(zip(cols, v))
            out.append((int(r["id"]), float(r["x"]), float(r["y"]), float(r["z"])))
    out.sort()
    return [(x, y, z) for _, x, y, z in out]


# ----------------------------------------------------------------------------------------------------
def make_settle(run):
    """Settle the tutorial lattice under gravity (no gas) with LIGGGHTS' own Hertz law at the tutorial's
    E, nu, e, mu: the shared packed start of both solvers."""
    d = os.path.join(run, "settle")
    os.makedirs(d, exist_ok=True)
    pos = tutorial_positions()
    assert len(pos) == 24750, len(pos)
    lines = ["LIGGGHTS data file: Goldschmidt tutorial lattice (kinematicCloudPositions)", "",
             f"{len(pos)} atoms", "1 atom types", "",
             f"{-XW} {XW} xlo xhi", f"{Y0} {Y1} ylo yhi", f"{Z0} {Z1} zlo zhi", "", "Atoms", ""]
    for i, (x, y, z) in enumerate(pos, 1):
        lines.append(f"{i} 1 {D} {RHO_P} {x:.6f} {y:.6f} {z:.6f}")
    write(os.path.join(d, "lattice.data"), "\n".join(lines) + "\n")
    write(os.path.join(d, "in.settle"), f"""# settle the Goldschmidt tutorial lattice (24,750 x 2.5 mm glass) in vacuum, Hertz law of the tutorial
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data lattice.data
# the lattice's columns would stack exactly on top of each other (simple cubic, h_bed 0.247 m): small
# deterministic lateral velocities let them collapse into a random packing
variable vx0 atom 0.1*sin(1e3*id)
variable vy0 atom 0.1*cos(7e2*id)
set group all vx v_vx0 vy v_vy0
neighbor 0.0005 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype {E_P:g}
fix m2 all property/global poissonsRatio peratomtype {NU_P}
fix m3 all property/global coefficientRestitution peratomtypepair 1 {EN_PP}
fix m4 all property/global coefficientFriction peratomtypepair 1 {MU_PP}
pair_style gran model hertz tangential history
pair_coeff * *
timestep {DT_DEM:g}
fix grav all gravity 9.81 vector 0 0 -1
fix wx1 all wall/gran model hertz tangential history primitive type 1 xplane {-XW}
fix wx2 all wall/gran model hertz tangential history primitive type 1 xplane {XW}
fix wy1 all wall/gran model hertz tangential history primitive type 1 yplane {Y0}
fix wy2 all wall/gran model hertz tangential history primitive type 1 yplane {Y1}
fix wz1 all wall/gran model hertz tangential history primitive type 1 zplane {Z0}
fix integr all nve/sphere
compute ke all ke
variable zc equal xcm(all,z)
thermo_style custom step time atoms c_ke v_zc
thermo 5000
thermo_modify flush yes
run 70000
write_dump all custom settled.dump id x y z vx vy vz radius modify sort id
""")


# ----------------------------------------------------------------------------------------------------
def make_dpm(run, T, name="dpm", write_every=None, cloud_every=0.001):
    """The Debian tutorial as it is, except: parcels start from the settled bed, endTime T, output for
    the analysis (inlet-face pressure every 5 steps, parcel positions every cloud_every s through
    vtkCloud). write_every: time directories (restart points: the tutorial's startFrom latestTime resumes
    from the newest) every write_every s, the last 3 kept; default one at T."""
    d = os.path.join(run, name)
    if os.path.exists(d):
        shutil.rmtree(d)
    shutil.copytree(tutorial(), d)
    gz = os.path.join(d, "constant", "kinematicCloudPositions.gz")
    if os.path.exists(gz):
        os.remove(gz)
    pos = settled_positions(run)
    head = ("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class vectorField;\n"
            "    object kinematicCloudPositions;\n}\n\n")
    write(os.path.join(d, "constant", "kinematicCloudPositions"),
          head + f"{len(pos)}\n(\n" + "".join(f"({x:.7f} {y:.7f} {z:.7f})\n" for x, y, z in pos) + ")\n")
    cd = os.path.join(d, "system", "controlDict")
    txt = open(cd).read()
    txt = re.sub(r"\nendTime\s+[^;]+;", f"\nendTime         {T:g};", txt)
    txt = re.sub(r"\nwriteInterval\s+[^;]+;", f"\nwriteInterval   {(write_every or T):g};", txt)
    if write_every:
        txt = re.sub(r"\npurgeWrite\s+[^;]+;", "\npurgeWrite      3;", txt)
    txt = re.sub(r"^// \*+ //\s*$", "", txt, flags=re.M).rstrip() + "\n"
    txt += """
functions
{
"""
    txt += p_inlet_function(5)
    txt += """    cloudPositions
    {
        type            vtkCloud;
        libs            ("liblagrangianFunctionObjects.so");
        cloud           kinematicCloud;
        fields          (d);
        format          ascii;
        writeControl    adjustableRunTime;
        writeInterval   %g;
    }
}
""" % cloud_every
    write(cd, txt)


# ----------------------------------------------------------------------------------------------------
FOAM = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"


def make_dem(run, T, dt_flow=DT_FLOW_DEM, name="dem", start="settled"):
    d = os.path.join(run, name)
    if os.path.exists(d):
        shutil.rmtree(d)
    # settled: the common packed start; lattice: the tutorial's own start (kinematicCloudPositions)
    pos = settled_positions(run) if start == "settled" else tutorial_positions()
    xw = XW if start == "settled" else XW_LATTICE
    mu = RHO_G * NU_G
    write(os.path.join(d, "system", "blockMeshDict"), FOAM % ("dictionary", "blockMeshDict") + f"""
// The tutorial's block: 15 (x, depth) x 150 (y, width) x 450 mm (z, height), 2 x 30 x 90 cells
convertToMeters 1;
vertices ( ({X0} {Y0} {Z0}) ({X1} {Y0} {Z0}) ({X1} {Y1} {Z0}) ({X0} {Y1} {Z0})
           ({X0} {Y0} {Z1}) ({X1} {Y0} {Z1}) ({X1} {Y1} {Z1}) ({X0} {Y1} {Z1}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({NX} {NY} {NZ}) simpleGrading (1 1 1) );
boundary
(
    bottom       {{ type patch; faces ((0 1 2 3)); }}
    top          {{ type patch; faces ((4 5 6 7)); }}
    walls        {{ type wall;  faces ((0 1 5 4) (2 3 7 6)); }}
    frontAndBack {{ type symmetry; faces ((1 2 6 5) (3 0 4 7)); }}
);
""")
    write(os.path.join(d, "system", "controlDict"), FOAM % ("dictionary", "controlDict") + f"""
application     denseDemFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {T:g};
deltaT          {dt_flow:g};
writeControl    runTime;
writeInterval   {T:g};
purgeWrite      0;
writeFormat     binary;
writePrecision  10;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
functions
{{
{p_inlet_function(max(1, int(round(1e-4 / dt_flow))))}}}
""")
    write(os.path.join(d, "system", "fvSchemes"), FOAM % ("dictionary", "fvSchemes") + """
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default         none;
    div(alphaRhoPhi,U) Gauss linearUpwindV unlimited;
    div(((alpha*muGas)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""")
    write(os.path.join(d, "system", "fvSolution"), FOAM % ("dictionary", "fvSolution") + """
solvers
{
    p      { solver GAMG; tolerance 1e-06; relTol 0.01; smoother GaussSeidel; }
    pFinal { solver GAMG; tolerance 1e-06; relTol 0; smoother GaussSeidel; }
    U      { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0.1; }
    UFinal { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0; }
}
PIMPLE
{
    momentumPredictor yes;
    nOuterCorrectors 1;
    nCorrectors 2;
    nNonOrthogonalCorrectors 0;
}
""")
    write(os.path.join(d, "constant", "g"), FOAM % ("uniformDimensionedVectorField", "g") +
          "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n")
    write(os.path.join(d, "constant", "couplingProperties"), FOAM % ("dictionary", "couplingProperties") + f"""
liggghtsScript      "constant/liggghts/in.liggghts";
dragModel           ErgunWenYu;
voidFractionKernel  centre;       // DPMFoam: the parcel's volume goes to the cell holding its centre
gasDensity          {RHO_G};
gasViscosity        {mu:g};
minVoidFraction     0.1;          // DPMFoam: alphaMax 0.99 (clip at 0.01); the limiter's range is [0.05, 0.9]
momentumExchange    conservative;
""")
    write(os.path.join(d, "0", "U"), FOAM % ("volVectorField", "U") + f"""
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    bottom       {{ type fixedValue; value uniform (0 0 {U_IN}); }}   // superficial (alpha = 1 at the inlet)
    top          {{ type pressureInletOutletVelocity; value uniform (0 0 0); }}
    walls        {{ type noSlip; }}
    frontAndBack {{ type symmetry; }}
}}
""")
    write(os.path.join(d, "0", "p"), FOAM % ("volScalarField", "p") + """
dimensions [1 -1 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    bottom       { type fixedFluxPressure; value uniform 0; }
    top          { type fixedValue; value uniform 0; }
    walls        { type fixedFluxPressure; value uniform 0; }
    frontAndBack { type symmetry; }
}
""")
    write(os.path.join(d, "0", "alpha"), FOAM % ("volScalarField", "alpha") + """
dimensions [0 0 0 0 0 0 0];
internalField uniform 1;
boundaryField
{
    bottom       { type fixedValue; value uniform 1; }
    top          { type zeroGradient; }
    walls        { type zeroGradient; }
    frontAndBack { type symmetry; }
}
""")
    lines = [f"LIGGGHTS data file: Goldschmidt bed, start '{start}' (bench/dpm/make_cases.py)", "",
             f"{len(pos)} atoms", "1 atom types", "",
             f"{-xw} {xw} xlo xhi", f"{Y0} {Y1} ylo yhi", f"{Z0} {Z1} zlo zhi", "", "Atoms", ""]
    for i, (x, y, z) in enumerate(pos, 1):
        lines.append(f"{i} 1 {D} {RHO_P} {x:.7f} {y:.7f} {z:.7f}")
    write(os.path.join(d, "constant", "liggghts", "bed.data"), "\n".join(lines) + "\n")
    nevery = int(round(1e-3 / DT_DEM))
    write(os.path.join(d, "constant", "liggghts", "in.liggghts"), f"""# Goldschmidt tutorial bed for denseDemFoam: 24,750 x 2.5 mm glass, rho 2526, start: {start}
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data constant/liggghts/bed.data
neighbor 0.0005 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 {KN:g}
fix m2 all property/global coefficientRestitution peratomtypepair 1 {EN_PP}
fix m3 all property/global coefficientRestitutionTangential peratomtypepair 1 {ET}
fix m4 all property/global coefficientFriction peratomtypepair 1 {MU_PP}
pair_style gran/springdashpot
pair_coeff * *
timestep {DT_DEM:g}
fix grav all gravity 9.81 vector 0 0 -1
fix xwalls all wall/pseudo2d axis x lo {-xw} hi {xw} kn {KN_XW:g} en {EN_PW} et {ET} friction {MU_PW}
fix ywalls all wall/pseudo2d axis y lo {Y0} hi {Y1} kn {KN_W:g} en {EN_PW} et {ET} friction {MU_PW}
fix zwalls all wall/pseudo2d axis z lo {Z0} hi {Z1} kn {KN_W:g} en {EN_PW} et {ET} friction {MU_PW}
fix integr all nve/sphere
variable zc equal xcm(all,z)
variable tt equal time
fix zcm all print {nevery} "${{tt}} ${{zc}}" file zcm.txt screen no title "# t zcm"
""")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    what, run = sys.argv[1], sys.argv[2]
    if what == "settle":
        make_settle(run)
    elif what == "dpm":
        a = sys.argv[4:]
        opt = lambda k, dflt: type(dflt)(a[a.index(k) + 1]) if k in a else dflt
        make_dpm(run, float(sys.argv[3]), opt("--name", "dpm"), opt("--write-interval", 0.0) or None,
                 opt("--cloud-interval", 0.001))
    elif what == "dem":
        a = sys.argv[4:]
        dt = float(a[a.index("--flow-step") + 1]) if "--flow-step" in a else DT_FLOW_DEM
        nm = a[a.index("--name") + 1] if "--name" in a else "dem"
        st = a[a.index("--start") + 1] if "--start" in a else "settled"
        make_dem(run, float(sys.argv[3]), dt, nm, st)
    else:
        sys.exit(__doc__)
