#!/usr/bin/python3
"""Writes one denseDemFoam case of a binary pseudo-2D bed (tutorials ch2-equipartition and
ch3-dia-verification; README.md of each): a W x H x D column (x across, y up, z the depth), a uniform
inlet at the superficial velocity U over the whole bottom, slip side walls, fixed pressure at the top,
one CFD cell across the depth; two glass species (LIGGGHTS types 1 = small, 2 = large) on a loose
cubic lattice with the types shuffled at random (exact counts), released at t = 0 into the upflow
(the thesis initialisation, "random positions on a lattice", cases.md §4.4/§6.2). The particles
settle onto the distributor through the gas and the bed fluidizes; the analysis skips t < t_min.

  makeCase.py <case dir> --diameters 2.5e-3,3.5e-3 --fractions 0.5,0.5 (volume) --U 2.0 --drag NAME
              [--width 0.15 --depth 0.015 --column 0.5 --cells 15,50] [--h0 0.1 | --counts N1,N2]
              [--kn 5000 --en 0.97 --et 0.33 --mu 0.1 --mu-wall 0.1] [--dem-dt 5e-6 --flow-dt 1e-5]
              [--end 10 --dump 0.01 --write 1.0] [--density 2526] [--seed 1]

--h0 sizes the bed (settled height at solids fraction 0.60, thesis Case D); --counts gives the particle
numbers directly (the thesis' 24,712 + 9,061 of Case D). The particle snapshots (id type x y z vx vy
vz radius, every --dump seconds, sorted by id) go to post/bed.dump, one file; LIGGGHTS timestep k is
the time k * dem-dt. caseParameters.json records every number used.
"""
import argparse
import json
import math
import os
import random

p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("case")
p.add_argument("--diameters", default="2.5e-3,3.5e-3", help="small,large [m]")
p.add_argument("--fractions", default="0.5,0.5", help="volume (= mass) fractions small,large")
p.add_argument("--density", type=float, default=2526.0, help="glass [kg/m^3] (cases.md §2)")
p.add_argument("--U", type=float, required=True, help="superficial gas velocity [m/s]")
p.add_argument("--drag", required=True, help="couplingProperties dragModel (denseBed drag --list)")
p.add_argument("--width", type=float, default=0.15)
p.add_argument("--depth", type=float, default=0.015)
p.add_argument("--column", type=float, default=0.5, help="column height [m]")
p.add_argument("--cells", default="15,50", help="CFD cells across, up")
p.add_argument("--h0", type=float, default=None, help="settled bed height at solids fraction 0.60 [m]")
p.add_argument("--counts", default=None, help="particle numbers small,large (instead of --h0)")
p.add_argument("--kn", type=float, default=5000.0)
p.add_argument("--en", type=float, default=0.97)
p.add_argument("--et", type=float, default=0.33)
p.add_argument("--mu", type=float, default=0.1, help="particle-particle friction")
p.add_argument("--mu-wall", type=float, default=0.1, help="particle-wall friction")
p.add_argument("--dem-dt", type=float, default=5e-6)
p.add_argument("--flow-dt", type=float, default=1e-5)
p.add_argument("--end", type=float, default=10.0, help="end time [s]")
p.add_argument("--dump", type=float, default=0.01, help="particle snapshot interval [s]")
p.add_argument("--write", type=float, default=None, help="time-directory interval [s] (default: end time)")
p.add_argument("--seed", type=int, default=1)
a = p.parse_args()

PHI_SETTLED = 0.60        # solids fraction of the settled bed used to size it (Case D, cases.md §6.3)
d = [float(v) for v in a.diameters.split(",")]
x = [float(v) for v in a.fractions.split(",")]
if len(d) != 2 or len(x) != 2 or not d[0] < d[1] or abs(sum(x) - 1) > 1e-9:
    raise SystemExit("makeCase.py: --diameters needs small,large (small < large) and --fractions two numbers summing to 1")
vol = [math.pi * di ** 3 / 6 for di in d]
if a.counts:
    counts = [int(v) for v in a.counts.split(",")]
elif a.h0:
    solids = PHI_SETTLED * a.width * a.depth * a.h0
    counts = [round(xi * solids / vi) for xi, vi in zip(x, vol)]
else:
    raise SystemExit("makeCase.py: give --h0 or --counts")
ratio = a.flow_dt / a.dem_dt
if abs(ratio - round(ratio)) > 1e-9 * ratio:
    raise SystemExit("makeCase.py: flow step %g is not a multiple of the DEM step %g" % (a.flow_dt, a.dem_dt))
nx, ny = (int(v) for v in a.cells.split(","))

# contact time of the smallest pair (T1-12, m_ab = m/2) and the DEM step as a fraction of it
m_small = a.density * vol[0]
tc = math.sqrt(m_small / 2 * (math.pi ** 2 + math.log(a.en) ** 2) / a.kn)

# loose cubic lattice: spacing 1.07 d_large, so no two particles touch; types shuffled with exact counts
spacing = 1.07 * d[1]
sx, sz = int(a.width / spacing), int(a.depth / spacing)
if sx < 1 or sz < 1:
    raise SystemExit("makeCase.py: the box is narrower than one lattice spacing (%g m)" % spacing)
ox, oz = (a.width - sx * spacing) / 2 + spacing / 2, (a.depth - sz * spacing) / 2 + spacing / 2
n = sum(counts)
layers = math.ceil(n / (sx * sz))
top = (layers + 0.5) * spacing
if top > 0.95 * a.column:
    raise SystemExit("makeCase.py: the lattice of %d particles reaches %.3f m, above 95%% of the column (%.3f m)"
                     % (n, top, a.column))
types = [1] * counts[0] + [2] * counts[1]
rng = random.Random(a.seed)
rng.shuffle(types)
sites = [(ox + i * spacing, (j + 0.5) * spacing + 0.5 * spacing, oz + k * spacing)
         for j in range(layers) for k in range(sz) for i in range(sx)][:n]

dump_every = round(a.dump / a.dem_dt)
end_steps = round(a.end / a.flow_dt)
write_steps = round((a.write or a.end) / a.flow_dt)


def out(rel, text):
    path = os.path.join(a.case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def header(cls, obj):
    return "FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % (cls, obj)


W, H, D = a.width, a.column, a.depth
out("system/blockMeshDict", header("dictionary", "blockMeshDict") + f"""// {W} x {H} x {D} m, {nx} x {ny} x 1 cells
convertToMeters 1;
vertices ( (0 0 0) ({W} 0 0) ({W} {H} 0) (0 {H} 0) (0 0 {D}) ({W} 0 {D}) ({W} {H} {D}) (0 {H} {D}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1) );
boundary
(
    inlet  {{ type patch; faces ((1 5 4 0)); }}
    outlet {{ type patch; faces ((3 7 6 2)); }}
    walls  {{ type wall;  faces ((0 4 7 3) (2 6 5 1) (0 3 2 1) (4 5 6 7)); }}
);
""")
out("system/controlDict", header("dictionary", "controlDict") + f"""application     denseDemFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {a.end:.10g};
deltaT          {a.flow_dt:.10g};
writeControl    timeStep;
writeInterval   {write_steps};
purgeWrite      0;
writeFormat     ascii;
writePrecision  10;
timeFormat      general;
timePrecision   8;
runTimeModifiable true;
""")
out("system/fvSchemes", header("dictionary", "fvSchemes") + """ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default         none;
    div(alphaRhoPhi,U) Gauss linearUpwind grad(U);
    div(((alpha*muGas)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""")
out("system/fvSolution", header("dictionary", "fvSolution") + """solvers
{
    p     { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
    pFinal { $p; }
    U     { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0; }
    UFinal { $U; }
}
PIMPLE { momentumPredictor yes; nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; }
// grad(U) is needed three times per step: computed once, the same to the bit (docs/benchmarks.md)
cache { grad(U); }
""")
out("0/U", header("volVectorField", "U") + f"""dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    inlet  {{ type fixedValue; value uniform (0 {a.U:.10g} 0); }}   // superficial (alpha = 1 at the inlet)
    outlet {{ type pressureInletOutletVelocity; value uniform (0 0 0); }}
    walls  {{ type slip; }}   // impermeable, free slip (thesis L8525-8529)
}}
""")
out("0/p", header("volScalarField", "p") + """dimensions [1 -1 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet  { type fixedFluxPressure; value uniform 0; }
    outlet { type fixedValue; value uniform 0; }
    walls  { type fixedFluxPressure; value uniform 0; }
}
""")
out("0/alpha", header("volScalarField", "alpha") + """dimensions [0 0 0 0 0 0 0];
internalField uniform 1;
boundaryField
{
    inlet  { type fixedValue; value uniform 1; }
    outlet { type zeroGradient; }
    walls  { type zeroGradient; }
}
""")
out("constant/g", header("uniformDimensionedVectorField", "g") + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n")
out("constant/couplingProperties", header("dictionary", "couplingProperties") + f"""liggghtsScript      "constant/liggghts/in.liggghts";
dragModel           {a.drag};
voidFractionKernel  divided;
gasDensity          1.2;
gasViscosity        1.8e-5;
minVoidFraction     0.3;
""")


def pair(v):
    return " ".join(["%.10g" % v] * 4)


out("constant/liggghts/in.liggghts", f"""# Binary pseudo-2D bed (tutorials/ch2-equipartition/makeCase.py): {counts[0]} x {d[0] * 1e3:g} mm (type 1) +
# {counts[1]} x {d[1] * 1e3:g} mm (type 2) glass, {a.density:g} kg/m^3, in a {W} x {H} x {D} m box (x across,
# y up, z the depth), on a loose cubic lattice ({spacing * 1e3:.4g} mm) with the types shuffled, released at
# t = 0 into the upflow. Contact law thesis Table 2.1: k_n {a.kn:g} N/m, e_n {a.en}, e_t {a.et}, mu_f {a.mu};
# DEM step {a.dem_dt:g} s = t_c/{tc / a.dem_dt:.1f} of the small pair. A run resumed from a time directory
# (${{resume}} = 1) reads the DEM state written there.
if "${{resume}} == 1" then "jump SELF resume"
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data constant/liggghts/particles.data
# small random horizontal velocities break the lattice symmetry
variable vx0 atom 0.05*sin(1e3*id)
variable vz0 atom 0.05*cos(7e2*id)
set group all vx v_vx0 vz v_vz0
jump SELF common
label resume
atom_modify map array
newton off
communicate single vel yes
read_restart ${{restartFile}}
label common
neighbor {0.2 * d[0]:.6g} bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 2 {pair(a.kn)}
fix m2 all property/global coefficientRestitution peratomtypepair 2 {pair(a.en)}
fix m3 all property/global coefficientRestitutionTangential peratomtypepair 2 {pair(a.et)}
fix m4 all property/global coefficientFriction peratomtypepair 2 {pair(a.mu)}
pair_style gran/springdashpot
pair_coeff * *
timestep {a.dem_dt:.12g}
fix grav all gravity 9.81 vector 0 -1 0
fix xwalls all wall/pseudo2d axis x lo 0 hi {W} kn {a.kn:g} en {a.en} et {a.et} friction {a.mu_wall}
fix ywalls all wall/pseudo2d axis y lo 0 hi {H} kn {a.kn:g} en {a.en} et {a.et} friction {a.mu_wall}
fix zwalls all wall/pseudo2d axis z lo 0 hi {D} kn {a.kn:g} en {a.en} et {a.et} friction {a.mu_wall}
fix integr all nve/sphere
# particle snapshots every {dump_every} DEM steps ({a.dump:g} s) for the analysis
dump snaps all custom {dump_every} post/bed.dump id type x y z vx vy vz radius
dump_modify snaps sort id append yes
thermo {max(1, round(0.1 / a.dem_dt))}
thermo_style custom step atoms ke
variable n equal atoms
variable m equal mass(all)
print "BED ${{n}} particles, mass ${{m}} kg"
""")
lines = ["# %d + %d particles on a loose lattice (tutorials/ch2-equipartition/makeCase.py, seed %d)" % (counts[0], counts[1], a.seed),
         "", "%d atoms" % n, "2 atom types", "",
         "0 %.10g xlo xhi" % W, "0 %.10g ylo yhi" % H, "0 %.10g zlo zhi" % D, "", "Atoms", ""]
lines += ["%d %d %.6g %.6g %.9g %.9g %.9g" % (i + 1, t, d[t - 1], a.density, *s) for i, (t, s) in enumerate(zip(types, sites))]
out("constant/liggghts/particles.data", "\n".join(lines) + "\n")
os.makedirs(os.path.join(a.case, "post"), exist_ok=True)

solid = [c * v for c, v in zip(counts, vol)]
par = dict(diameters=d, counts=counts, volumeFractions=[s / sum(solid) for s in solid], density=a.density,
           U=a.U, drag=a.drag, width=W, depth=D, column=H, cells=[nx, ny], h0=sum(solid) / (PHI_SETTLED * W * D),
           kn=a.kn, en=a.en, et=a.et, mu=a.mu, muWall=a.mu_wall, demDt=a.dem_dt, flowDt=a.flow_dt,
           contactTime=tc, tcOverDt=tc / a.dem_dt, end=a.end, dump=a.dump, dumpEvery=dump_every,
           latticeSpacing=spacing, latticeTop=top, seed=a.seed)
with open(os.path.join(a.case, "caseParameters.json"), "w") as f:
    json.dump(par, f, indent=1)
print("makeCase.py: %s: %d + %d particles (h0 %.4f m), k_n %g N/m, DEM step %g s (t_c/%.1f), flow step %g s, %s, U %g m/s, to %g s"
      % (a.case, counts[0], counts[1], par["h0"], a.kn, a.dem_dt, tc / a.dem_dt, a.flow_dt, a.drag, a.U, a.end))
