#!/usr/bin/env python3
"""Writes one denseTfmFoam case of the chapter-4 TFM injection (cases.md §5.3, thesis Table 4.5): the
2 mm "small" bed, 0.21 m wide, 0.60 m high, 15 mm deep, emulsion 0.23 m high at the background velocity
U_bg = 1.07 m/s, and a 14 mm central orifice at U_o for t_inj from t_start (orificeInletVelocity).

  makeCase.py <case dir> --velocity 10 [--nx 60 --ny 170] [--start 0.05] [--duration 0.2]
              [--endTime 0.35] [--write 0.005] [--maxDeltaT 1e-4] [--theta transport|algebraic]
              [--friction JohnsonJackson|none]
"""
import argparse
import os

p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("case")
p.add_argument("--velocity", type=float, required=True, help="orifice velocity U_o [m/s]")
p.add_argument("--nx", type=int, default=60)
p.add_argument("--ny", type=int, default=170)
p.add_argument("--start", type=float, default=0.05, help="orifice opens [s]")
p.add_argument("--duration", type=float, default=0.2, help="injection time t_inj [s]")
p.add_argument("--endTime", type=float, default=0.35)
p.add_argument("--write", type=float, default=0.005, help="write interval [s]")
p.add_argument("--maxDeltaT", type=float, default=1e-4)
p.add_argument("--theta", choices=["transport", "algebraic"], default="transport")
p.add_argument("--friction", choices=["JohnsonJackson", "none"], default="JohnsonJackson")
a = p.parse_args()

W, H, DEPTH, H0 = 0.21, 0.60, 0.015, 0.23   # Table 4.5, 2 mm small bed
U_BG, ORIFICE = 1.07, 0.014
ALPHA0 = 0.55                              # emulsion at eps = 0.45, below its Ergun U_mf of 1.30 m/s


def write(rel, text):
    path = os.path.join(a.case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def header(cls, obj):
    return "FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % (cls, obj)


write("system/blockMeshDict", header("dictionary", "blockMeshDict") + f"""convertToMeters 1;
vertices ( (0 0 0) ({W} 0 0) ({W} {H} 0) (0 {H} 0) (0 0 {DEPTH}) ({W} 0 {DEPTH}) ({W} {H} {DEPTH}) (0 {H} {DEPTH}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({a.nx} {a.ny} 1) simpleGrading (1 1 1) );
boundary
(
    inlet     {{ type patch; faces ((1 5 4 0)); }}
    outlet    {{ type patch; faces ((3 7 6 2)); }}
    walls     {{ type wall;  faces ((0 4 7 3) (2 6 5 1)); }}
    frontBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
""")
write("system/setFieldsDict", header("dictionary", "setFieldsDict") + f"""defaultFieldValues ( volScalarFieldValue alpha.solids 0 );
regions ( boxToCell {{ box (-1 -1 -1) (1 {H0} 1); fieldValues ( volScalarFieldValue alpha.solids {ALPHA0} ); }} );
""")
write("system/controlDict", header("dictionary", "controlDict") + f"""application     denseTfmFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {a.endTime};
deltaT          1e-5;
adjustTimeStep  yes;
maxCo           0.2;
maxDeltaT       {a.maxDeltaT};
writeControl    adjustableRunTime;
writeInterval   {a.write};
purgeWrite      0;
writeFormat     binary;
writePrecision  12;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
""")
write("system/fvSchemes", header("dictionary", "fvSchemes") + """ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default                         none;
    div(phi.solids,alpha.solids)    Gauss vanLeer;
    div(alphaPhi.solids,U.solids)   Gauss upwind;
    div(alphaPhi.gas,U.gas)         Gauss upwind;
    div(alphaPhi.solids,Theta)      Gauss upwind;
    div(stress.solids)              Gauss linear;
    div(stress.gas)                 Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""")
write("system/fvSolution", header("dictionary", "fvSolution") + """solvers
{
    "alpha.solids.*" { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; nLimiterIter 3; }
    "p.*"            { solver GAMG; smoother DIC; tolerance 1e-9; relTol 0; }
    "Theta.*"        { solver PBiCGStab; preconditioner DILU; tolerance 1e-10; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 1; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
""")
friction = ("frictionalPressure  JohnsonJackson;\nJohnsonJacksonCoeffs { Fr 0.05; eta 2; p 5; alphaMinFriction 0.50; }\n"
            if a.friction == "JohnsonJackson" else "frictionalPressure  none;\n")
write("constant/tfmProperties", header("dictionary", "tfmProperties") + f"""// Thesis Table 4.5: Ergun/Wen-Yu, KTGF, glass 2526 kg/m3, 2 mm.
dragModel           ErgunWenYu;
radialDistribution  MaAhmadi;
maxPacking          0.60;
restitution         0.97;
granularTemperature {a.theta};
particles {{ diameter 2e-3; density 2526; }}
gas       {{ density 1.2; viscosity 1.8e-5; }}
// The thesis TFM has no frictional stress; without it a KTGF bed at rest (theta = 0) has no solids
// pressure below U_mf (docs/tfm.md), so the default here is Johnson-Jackson from alpha = 0.50.
{friction}""")
write("constant/g", header("uniformDimensionedVectorField", "g") + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n")
write("0/alpha.solids", header("volScalarField", "alpha.solids") + """dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet     { type fixedValue; value uniform 0; }
    outlet    { type inletOutlet; phi phi.solids; inletValue uniform 0; value uniform 0; }
    walls     { type zeroGradient; }
    frontBack { type empty; }
}
""")
write("0/U.solids", header("volVectorField", "U.solids") + """dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    inlet     { type slip; }
    outlet    { type inletOutlet; phi phi.solids; inletValue uniform (0 0 0); value uniform (0 0 0); }
    walls     { type slip; }   // free-slip solids walls (thesis)
    frontBack { type empty; }
}
""")
write("0/U.gas", header("volVectorField", "U.gas") + f"""dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    inlet
    {{
        type            orificeInletVelocity;   // U_bg everywhere, U_o through the orifice while open
        background      (0 {U_BG} 0);
        jet             (0 {a.velocity:g} 0);
        orificeCentre   ({W / 2} 0 0);
        orificeWidth    {ORIFICE};
        widthDirection  (1 0 0);
        startTime       {a.start};
        duration        {a.duration};
        value           uniform (0 {U_BG} 0);
    }}
    outlet    {{ type pressureInletOutletVelocity; phi phi.gas; value uniform (0 0 0); }}
    walls     {{ type slip; }}
    frontBack {{ type empty; }}
}}
""")
write("0/p", header("volScalarField", "p") + """dimensions [1 -1 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet     { type fixedFluxPressure; value uniform 0; }
    outlet    { type fixedValue; value uniform 0; }
    walls     { type fixedFluxPressure; value uniform 0; }
    frontBack { type empty; }
}
""")
write("0/Theta", header("volScalarField", "Theta") + """dimensions [0 2 -2 0 0 0 0];
internalField uniform 1e-8;
boundaryField
{
    inlet     { type zeroGradient; }
    outlet    { type zeroGradient; }
    walls     { type zeroGradient; }
    frontBack { type empty; }
}
""")
print(f"wrote {a.case}: {a.nx} x {a.ny} cells, U_o = {a.velocity:g} m/s from {a.start} s for {a.duration} s")
