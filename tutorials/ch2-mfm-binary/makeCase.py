#!/usr/bin/env python3
"""Write the chapter-2 MFM binary-bed case (cases.md §3.3, C2.2/C2.4/C2.8): a pseudo-2D column 0.15 m wide and
0.40 m high (45 x 120 cells in the thesis), initial bed 0.15 m of a fully mixed 25/75 mixture of 1.5/2.5 mm glass
(2526 kg/m3), background gas at U (1.20 m/s) with a 5% random fluctuation of the inlet velocity, Ergun/Wen-Yu drag,
Ma-Ahmadi g0 with eps_max 0.60, restitution e.  Left/right walls: gas no-slip, particles free-slip; top:
atmospheric pressure; front/back: 2-D (one cell, empty).
With --solver denseTfmFoam it writes the same bed for the two-fluid model, one solids phase of the first species'
diameter (the TFM side of the pseudo-bidisperse comparison, C2.1).
Usage: makeCase.py <case dir> [--nx 45 --ny 120 --U 1.20 --e 0.97 --epsMax 0.60 --endTime 20 --alpha0 0.579
       --small 0.25 --write 0.05 --species small:1.5e-3,large:2.5e-3 --solver denseMfmFoam]"""
import argparse
import os
import shutil

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
p.add_argument("case")
p.add_argument("--nx", type=int, default=45)
p.add_argument("--ny", type=int, default=120)
p.add_argument("--U", type=float, default=1.20, help="background superficial gas velocity [m/s]")
p.add_argument("--e", type=float, default=0.97, help="coefficient of restitution")
p.add_argument("--epsMax", type=float, default=0.60, help="maximum packing of g0 (fixed)")
p.add_argument("--endTime", type=float, default=20.0)
p.add_argument("--alpha0", type=float, default=None,
               help="initial total solids fraction of the bed (default min(0.579, 0.965 epsMax), just below the "
                    "start-up limit 0.97 epsMax: the bed starts near the packing it rests at; earlier 0.55)")
p.add_argument("--h0", type=float, default=0.15, help="initial bed height [m]")
p.add_argument("--small", type=float, default=0.25, help="volume fraction of the first species in the solids")
p.add_argument("--species", default="small:1.5e-3,large:2.5e-3", help="name:diameter,... (1 to 8 species)")
p.add_argument("--write", type=float, default=0.05, help="write interval [s]")
p.add_argument("--series", type=float, default=0.01, help="bedSeries interval [s]")
p.add_argument("--maxDeltaT", type=float, default=5e-5,
               help="largest time step [s] (earlier 2e-4; with the frictional stress from 0.59, 2e-4 failed at 0.22 s "
                    "on the quick grid)")
p.add_argument("--fluctuation", type=float, default=0.05, help="amplitude of the uniform random inlet fluctuation")
p.add_argument("--residualAlphaKtgf", type=float, default=1e-2,
               help="no particle interaction below this solids fraction (thesis 0.01%%, i.e. 1e-4; 1e-2 here: with 1e-4 "
                    "the dilute cells above the bed surface go unstable on the thesis grid, README)")
p.add_argument("--friction", choices=["JohnsonJackson", "none"], default="JohnsonJackson",
               help="frictional normal stress (the thesis has none; see README)")
p.add_argument("--alphaMinFriction", type=float, default=None,
               help="solids fraction where the frictional normal stress starts (default epsMax - 0.01: the bed packs "
                    "at eps_g = 0.41, the thesis' eps_mf being 0.40, and is fluidized at 1.2 m/s; from the earlier "
                    "0.50 it rested at 0.54, below its minimum fluidization: README)")
p.add_argument("--frictionShare", choices=["massFraction", "numberFraction"], default="massFraction",
               help="share of the frictional normal stress among the species (docs/mfm.md)")
p.add_argument("--viscousShare", choices=["kineticTheory", "massFraction"], default="kineticTheory",
               help="share of the mixture viscous stress among the species (mfm-closures.md §8.4; docs/mfm.md)")
p.add_argument("--identicalSpecies", type=int, default=1,
               help="split the first species into this many identical species a, b, ... (the pseudo-bidisperse bed "
                    "of C2.1 with 2; fractions --small and the rest shared equally)")
p.add_argument("--solver", choices=["denseMfmFoam", "denseTfmFoam"], default="denseMfmFoam",
               help="denseTfmFoam: one solids phase 'solids' of the first species' diameter, transported theta")
a = p.parse_args()
if a.alphaMinFriction is None:
    a.alphaMinFriction = a.epsMax - 0.01
if a.alpha0 is None:
    a.alpha0 = min(0.579, 0.965 * a.epsMax)

species = [(s.split(":")[0], float(s.split(":")[1])) for s in a.species.split(",")]
if a.identicalSpecies > 1:
    species = [(chr(ord("a") + k), species[0][1]) for k in range(a.identicalSpecies)]
tfm = a.solver == "denseTfmFoam"
if tfm:
    species = [("solids", species[0][1])]
frac = [a.small] + [(1 - a.small) / (len(species) - 1)] * (len(species) - 1) if len(species) > 1 else [1.0]
W, H, D = 0.15, 0.40, 0.15 / a.nx
if os.path.exists(a.case):
    shutil.rmtree(a.case)
for d in ("0", "constant", "system"):
    os.makedirs(os.path.join(a.case, d))


def write(path, text):
    with open(os.path.join(a.case, path), "w") as f:
        f.write(text)


def header(cls, obj):
    return "FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % (cls, obj)


def field(path, cls, dims, internal, bcs):
    write(path, header(cls, os.path.basename(path)) + "dimensions %s;\ninternalField %s;\nboundaryField\n{\n%s}\n"
          % (dims, internal, "".join("    %-9s { %s }\n" % kv for kv in bcs)))


write("system/blockMeshDict", header("dictionary", "blockMeshDict") + """scale 1;
vertices ( (0 0 0) (%(W)g 0 0) (%(W)g %(H)g 0) (0 %(H)g 0) (0 0 %(D)g) (%(W)g 0 %(D)g) (%(W)g %(H)g %(D)g) (0 %(H)g %(D)g) );
blocks ( hex (0 1 2 3 4 5 6 7) (%(nx)d %(ny)d 1) simpleGrading (1 1 1) );
boundary
(
    inlet     { type patch; faces ((1 5 4 0)); }
    outlet    { type patch; faces ((3 7 6 2)); }
    walls     { type wall;  faces ((0 4 7 3) (2 6 5 1)); }
    frontBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
""" % dict(W=W, H=H, D=D, nx=a.nx, ny=a.ny))
fb = ("frontBack", "type empty;")
for (name, d), x in zip(species, frac):
    field("0/alpha." + name, "volScalarField", "[0 0 0 0 0 0 0]", "uniform 0",
          [("inlet", "type fixedValue; value uniform 0;"),
           ("outlet", "type inletOutlet; phi phi.%s; inletValue uniform 0; value uniform 0;" % name),
           ("walls", "type zeroGradient;"), fb])
    field("0/U." + name, "volVectorField", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
          [("inlet", "type slip;"),
           ("outlet", "type inletOutlet; phi phi.%s; inletValue uniform (0 0 0); value uniform (0 0 0);" % name),
           ("walls", "type slip;"), fb])
# 5% random fluctuation of the inlet velocity (thesis L3047-3051), read as a uniform +-5% amplitude, new and
# independent on every inlet face in every step: v1912's turbulentInlet with alpha 1 (no temporal
# correlation) draws uniform values of RMS fluctuationScale, so the scale is 0.05/sqrt(3).
field("0/U.gas", "volVectorField", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)",
      [("inlet", "type turbulentInlet; referenceField uniform (0 %.12g 0); fluctuationScale (0 %.12g 0); alpha 1; "
        "value uniform (0 %.12g 0);" % (a.U, a.fluctuation / 3 ** 0.5, a.U)),
       ("outlet", "type pressureInletOutletVelocity; phi phi.gas; value uniform (0 0 0);"),
       ("walls", "type noSlip;"), fb])
field("0/p", "volScalarField", "[1 -1 -2 0 0 0 0]", "uniform 0",
      [("inlet", "type fixedFluxPressure; value uniform 0;"), ("outlet", "type fixedValue; value uniform 0;"),
       ("walls", "type fixedFluxPressure; value uniform 0;"), fb])
m0 = 2526 * 3.141592653589793 * species[0][1] ** 3 / 6
# theta0 = 1e-4 m2/s2; the MFM's mixture temperature is in J (m theta), the TFM's in m2/s2
field("0/Theta", "volScalarField", "[0 2 -2 0 0 0 0]" if tfm else "[1 2 -2 0 0 0 0]",
      "uniform %.12g" % (1e-4 if tfm else m0 * 1e-4),
      [("inlet", "type zeroGradient;"), ("outlet", "type zeroGradient;"), ("walls", "type zeroGradient;"), fb])

write("constant/g", header("uniformDimensionedVectorField", "g") + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n")
if tfm:
    props = header("dictionary", "tfmProperties") + "granularTemperature transport;\n" + \
        "particles { diameter %.12g; density 2526; }\n" % species[0][1]
else:
    props = header("dictionary", "mfmProperties") + "species\n{\n" + \
        "".join("    %s { diameter %.12g; density 2526; }\n" % (n, d) for n, d in species) + "}\n"
shareLine = "" if tfm else "frictionalStressShare %s;\nviscousStressShare  %s;\n" % (a.frictionShare, a.viscousShare)
write("constant/" + ("tfmProperties" if tfm else "mfmProperties"), props +
      """dragModel           ErgunWenYu;
radialDistribution  MaAhmadi;
maxPacking          %.12g;
restitution         %.12g;
gas { density 1.2; viscosity 1.8e-5; }
// The thesis has no frictional stress; with g0 capped at 0.999 eps_max (models.md §3.3) the kinetic
// pressure cannot hold a bed near U_mf, and the total solids fraction then passes eps_max (README).
// From alphaMinFriction 0.50 the bed rests at 0.54 and is not fluidized at 1.2 m/s; 0.59 lets it pack
// at eps_g = 0.41, next to the thesis' eps_mf = 0.40 (README, "Why the bed segregates within seconds").
frictionalPressure  %s;
JohnsonJacksonCoeffs { Fr 0.05; eta 2; p 5; alphaMinFriction %.12g; }
%s// thesis: no particle-particle interaction below 0.01%% solids (L2867-2877); 1%% here by default (README)
residualAlphaKtgf   %.12g;
""" % (a.epsMax, a.e, a.friction, a.alphaMinFriction, shareLine, a.residualAlphaKtgf))
write("system/controlDict", header("dictionary", "controlDict") + """application     %s;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         %.12g;
deltaT          1e-5;
adjustTimeStep  yes;
maxCo           0.2;
maxDeltaT       %.12g;
writeControl    adjustableRunTime;
writeInterval   %.12g;
seriesInterval  %.12g;
purgeWrite      0;
writeFormat     binary;
writePrecision  12;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
""" % (a.solver, a.endTime, a.maxDeltaT, a.write, a.series))
div = "".join("    div(phi.%s,alpha.%s) Gauss vanLeer;\n    div(alphaPhi.%s,U.%s) Gauss upwind;\n"
              "    div(stress.%s) Gauss linear;\n" % ((n,) * 5) for n, _ in species)
write("system/fvSchemes", header("dictionary", "fvSchemes") + """ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default none;
%s    div(alphaPhi.gas,U.gas) Gauss upwind;
    %s Gauss upwind;
    div(stress.gas) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""" % (div, "div(alphaPhi.solids,Theta)" if tfm else "div(nPhi,Theta)"))
write("system/fvSolution", header("dictionary", "fvSolution") + """solvers
{
    "alpha.*" { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; nLimiterIter 3; }
    "p.*"     { solver GAMG; smoother DIC; tolerance 1e-9; relTol 0; }
    "Theta.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; }
""")
write("system/setFieldsDict", header("dictionary", "setFieldsDict") +
      "defaultFieldValues ( %s );\n" % " ".join("volScalarFieldValue alpha.%s 0" % n for n, _ in species) +
      "regions ( boxToCell { box (-1 -1 -1) (1 %.12g 1); fieldValues ( %s ); } );\n"
      % (a.h0, " ".join("volScalarFieldValue alpha.%s %.12g" % (n, a.alpha0 * x) for (n, _), x in zip(species, frac))))
print("wrote %s: %d x %d cells, %s, U = %g m/s, e = %g, eps_max = %g, endTime %g s"
      % (a.case, a.nx, a.ny, ", ".join("%s %g mm %.0f%%" % (n, 1e3 * d, 100 * x) for (n, d), x in zip(species, frac)),
         a.U, a.e, a.epsMax, a.endTime))
