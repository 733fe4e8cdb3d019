#!/usr/bin/env python3
"""Writes the two cases of the issue-5 peer comparison (docs/benchmarks.md, "denseTfmFoam against
twoPhaseEulerFoam"): Debian's twoPhaseEulerFoam tutorial laminar/fluidisedBed, edited so that both
solvers see the same closures as far as both allow, and a denseTfmFoam case on the same mesh.

  make_peer_cases.py tpef <case dir> --lib <libdenseFoamModels.so> [--dt 2e-4] [--endTime 1.5] [--write 0.01]
                     [--nOuter N]   (PIMPLE nOuterCorrectors; the tutorial's 3 if not given)
  make_peer_cases.py tfm  <case dir> [--dt 2e-4] [--endTime 1.5] [--write 0.01]

Both: 0.15 x 1 m, 30 x 200 cells (the tutorial's blockMeshDict), bed 0 <= y <= 0.5 m at alpha 0.55,
300 um particles of 2500 kg/m3, air rho 1.2 kg/m3 (constant) and mu 1.8e-5 Pa s, superficial inlet
velocity 0.25 m/s, Ergun/Wen-Yu drag (switch at alpha_s = 0.2), no virtual mass, no lift, Ma-Ahmadi g0
with alpha_max 0.62, restitution 0.8, algebraic (equilibrium) granular temperature, Nieuwland pressure /
viscosity / conductivity, Johnson-Jackson frictional normal stress (Fr 0.05, eta 2, p 5, alpha_min 0.5,
delta 0.05) and no frictional shear, no-slip walls for both phases, fixed time step dt (no Courant control).
"""
import argparse
import os
import re
import shutil
import subprocess

TUTORIAL = "/usr/share/doc/openfoam-examples/examples/multiphase/twoPhaseEulerFoam/laminar/fluidisedBed"

# The common physical set (one place; both writers below use it).
D_P, RHO_P = 3e-4, 2500.0
RHO_G, MU_G = 1.2, 1.8e-5
U0 = 0.25                     # superficial gas velocity at the inlet [m/s]
ALPHA0, H0 = 0.55, 0.5        # initial bed
ALPHA_MAX, E = 0.62, 0.8      # tutorial values
JJ = dict(Fr=0.05, eta=2, p=5, alphaMin=0.5, delta=0.05)   # tutorial's JohnsonJacksonCoeffs (phi -> 0)


def sub(path, pattern, repl, count=1, flags=re.M):
    text = open(path).read()
    new, n = re.subn(pattern, repl, text, count=count, flags=flags)
    if n == 0:
        raise SystemExit(f"make_peer_cases.py: pattern {pattern!r} not found in {path}")
    open(path, "w").write(new)


def control(path, dt, endTime, write):
    sub(path, r"^endTime\s+.*$", f"endTime         {endTime:g};")
    sub(path, r"^deltaT\s+.*$", f"deltaT          {dt:g};")
    sub(path, r"^writeInterval\s+.*$", f"writeInterval   {write:g};")


def make_tpef(case, lib, dt, endTime, write, nOuter=None):
    shutil.copytree(TUTORIAL, case)
    for root, _, files in os.walk(case):
        for f in files:
            os.chmod(os.path.join(root, f), 0o644)
    os.chmod(case, 0o755)
    for d in ("0", "constant", "system"):
        os.chmod(os.path.join(case, d), 0o755)
    # What the tutorial's Allrun does: restore the .orig fields (the .gz are pre-set copies), then
    # blockMesh and setFields (run by the caller).
    for f in os.listdir(os.path.join(case, "0")):
        p = os.path.join(case, "0", f)
        if f.endswith(".gz"):
            os.remove(p)
    for f in os.listdir(os.path.join(case, "0")):
        if f.endswith(".orig"):
            shutil.copy(os.path.join(case, "0", f), os.path.join(case, "0", f[:-5]))

    cd = os.path.join(case, "system/controlDict")
    control(cd, dt, endTime, write)
    # The tutorial's fieldAverage function object is removed: denseTfmFoam has none, and the averages
    # are computed by the post-processing script from the written fields.
    text = open(cd).read()
    i = text.find("\nfunctions")
    if i >= 0:
        text = text[:i] + "\n"
    text += f'\nlibs ("{lib}");\n'
    open(cd, "w").write(text)

    pp = os.path.join(case, "constant/phaseProperties")
    # No virtual mass (denseTfmFoam has none). Drag stays the stock GidaspowErgunWenYu, which equals
    # denseBed's ErgunWenYu (docs/foam-models.md, parity test). swarmCorrection none is the tutorial's.
    sub(pp, r"virtualMass\s*\(.*?\n\);", "virtualMass\n(\n);", flags=re.S)
    sub(pp, r"(particles\s*\{.*?d\s+)3e-4;", rf"\g<1>{D_P:g};", flags=re.S)

    air = os.path.join(case, "constant/thermophysicalProperties.air")
    sub(air, r"equationOfState\s+perfectGas;", "equationOfState rhoConst;")
    sub(air, r"(specie\s*\{\s*molWeight\s+28.9;\s*\})",
        rf"\1\n    equationOfState\n    {{\n        rho         {RHO_G:g};\n    }}")
    sub(air, r"mu\s+1.84e-05;", f"mu          {MU_G:g};")
    part = os.path.join(case, "constant/thermophysicalProperties.particles")
    sub(part, r"rho\s+2500;", f"rho         {RHO_P:g};")

    open(os.path.join(case, "constant/turbulenceProperties.particles"), "w").write(f"""\
FoamFile {{ version 2.0; format ascii; class dictionary; location "constant"; object turbulenceProperties.particles; }}
// Peer comparison (bench/tfm/make_peer_cases.py): kinetic theory with the algebraic (equilibrium)
// granular temperature and denseBed's closures from libdenseFoamModels (docs/foam-models.md).
simulationType  RAS;
RAS
{{
    RASModel kineticTheory;
    turbulence      on;
    printCoeffs     on;
    kineticTheoryCoeffs
    {{
        equilibrium             on;
        e                       {E:g};
        alphaMax                {ALPHA_MAX:g};
        alphaMinFriction        {JJ['alphaMin']:g};
        residualAlpha           1e-4;
        viscosityModel          denseBed::Nieuwland;
        conductivityModel       denseBed::Nieuwland;
        granularPressureModel   denseBed::Nieuwland;
        radialModel             denseBed::MaAhmadi;
        frictionalStressModel   JohnsonJackson;
        JohnsonJacksonCoeffs
        {{
            Fr                      {JJ['Fr']:g};
            eta                     {JJ['eta']:g};
            p                       {JJ['p']:g};
            phi                     0;      // no frictional shear viscosity: denseTfmFoam has none
            alphaDeltaMin           {JJ['delta']:g};
        }}
    }}
}}
""")
    if nOuter is not None:
        sub(os.path.join(case, "system/fvSolution"), r"nOuterCorrectors\s+\d+;", f"nOuterCorrectors    {nOuter};")
    # Scheme of the kinetic-theory particle stress (from the RAS/fluidisedBed variant).
    fs = os.path.join(case, "system/fvSchemes")
    sub(fs, r"(div\(\(\(\(alpha\.air\*thermo:rho\.air\)\*nuEff\.air\)\*dev2\(T\(grad\(U\.air\)\)\)\)\) Gauss linear;)",
        r"\1\n    div((((thermo:rho.particles*nut.particles)*dev2(T(grad(U.particles))))"
        r"+(((thermo:rho.particles*lambda.particles)*div(phi.particles))*I)))  Gauss linear;"
        r"\n    div(alphaRhoPhi.particles,Theta.particles) Gauss limitedLinear 1;")


def header(cls, obj):
    return "FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % (cls, obj)


def make_tfm(case, dt, endTime, write):
    os.makedirs(os.path.join(case, "system"))
    os.makedirs(os.path.join(case, "constant"))
    os.makedirs(os.path.join(case, "0"))

    def w(rel, text):
        open(os.path.join(case, rel), "w").write(text)

    shutil.copy(os.path.join(TUTORIAL, "system/blockMeshDict"), os.path.join(case, "system/blockMeshDict"))
    os.chmod(os.path.join(case, "system/blockMeshDict"), 0o644)
    shutil.copy(os.path.join(TUTORIAL, "constant/g"), os.path.join(case, "constant/g"))
    os.chmod(os.path.join(case, "constant/g"), 0o644)
    w("system/setFieldsDict", header("dictionary", "setFieldsDict") + f"""\
defaultFieldValues ( volScalarFieldValue alpha.solids 0 );
regions ( boxToCell {{ box (0 0 -0.1) (0.15 {H0:g} 0.1); fieldValues ( volScalarFieldValue alpha.solids {ALPHA0:g} ); }} );
""")
    w("system/controlDict", header("dictionary", "controlDict") + f"""\
application     denseTfmFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {endTime:g};
deltaT          {dt:g};
adjustTimeStep  no;          // fixed step, as the tutorial
maxCo           0.9;
maxDeltaT       {dt:g};
writeControl    runTime;
writeInterval   {write:g};
purgeWrite      0;
writeFormat     ascii;
writePrecision  6;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
""")
    # Schemes as close to the tutorial's as the solver's keys allow (vanLeer alpha, limitedLinearV 1 U).
    w("system/fvSchemes", header("dictionary", "fvSchemes") + """\
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default                         none;
    div(phi.solids,alpha.solids)    Gauss vanLeer;
    div(alphaPhi.solids,U.solids)   Gauss limitedLinearV 1;
    div(alphaPhi.gas,U.gas)         Gauss limitedLinearV 1;
    div(alphaPhi.solids,Theta)      Gauss limitedLinear 1;
    div(stress.solids)              Gauss linear;
    div(stress.gas)                 Gauss linear;
}
laplacianSchemes { default Gauss linear uncorrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default uncorrected; }
""")
    w("system/fvSolution", header("dictionary", "fvSolution") + """\
solvers
{
    "alpha.solids.*" { solver PCG; preconditioner DIC; tolerance 1e-9; relTol 0; nLimiterIter 3; }
    "p.*"            { solver GAMG; smoother DIC; tolerance 1e-8; relTol 0; }
    "Theta.*"        { solver PBiCGStab; preconditioner DILU; tolerance 1e-6; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 1; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
""")
    w("constant/tfmProperties", header("dictionary", "tfmProperties") + f"""\
// Peer comparison with twoPhaseEulerFoam laminar/fluidisedBed (bench/tfm/make_peer_cases.py).
dragModel           ErgunWenYu;
radialDistribution  MaAhmadi;
maxPacking          {ALPHA_MAX:g};
restitution         {E:g};
granularTemperature algebraic;
particles {{ diameter {D_P:g}; density {RHO_P:g}; }}
gas       {{ density {RHO_G:g}; viscosity {MU_G:g}; }}
residualAlpha       1e-6;    // the tutorial's residualAlpha of the particles
frictionalPressure  JohnsonJackson;
JohnsonJacksonCoeffs {{ Fr {JJ['Fr']:g}; eta {JJ['eta']:g}; p {JJ['p']:g}; alphaMinFriction {JJ['alphaMin']:g}; delta {JJ['delta']:g}; }}
""")
    w("0/alpha.solids", header("volScalarField", "alpha.solids") + """\
dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet     { type fixedValue; value uniform 0; }   // gas only through the distributor
    outlet    { type inletOutlet; phi phi.solids; inletValue uniform 0; value uniform 0; }
    walls     { type zeroGradient; }
    frontAndBackPlanes { type empty; }
}
""")
    w("0/U.solids", header("volVectorField", "U.solids") + """\
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    inlet     { type fixedValue; value uniform (0 0 0); }   // the tutorial's U.particles: zero everywhere
    outlet    { type fixedValue; value uniform (0 0 0); }
    walls     { type fixedValue; value uniform (0 0 0); }
    frontAndBackPlanes { type empty; }
}
""")
    w("0/U.gas", header("volVectorField", "U.gas") + f"""\
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 {U0:g} 0);
boundaryField
{{
    // alpha.solids = 0 on the inlet, so this is the superficial velocity: the same gas flux as the
    // tutorial's interstitialInletVelocity (0 {U0:g} 0) on alpha.air.
    inlet     {{ type fixedValue; value uniform (0 {U0:g} 0); }}
    outlet    {{ type pressureInletOutletVelocity; phi phi.gas; value uniform (0 {U0:g} 0); }}
    walls     {{ type noSlip; }}
    frontAndBackPlanes {{ type empty; }}
}}
""")
    w("0/p", header("volScalarField", "p") + """\
dimensions [1 -1 -2 0 0 0 0];
internalField uniform 1e5;
boundaryField
{
    inlet     { type fixedFluxPressure; value uniform 1e5; }
    outlet    { type fixedValue; value uniform 1e5; }
    walls     { type fixedFluxPressure; value uniform 1e5; }
    frontAndBackPlanes { type empty; }
}
""")
    w("0/Theta", header("volScalarField", "Theta") + """\
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet     { type zeroGradient; }
    outlet    { type zeroGradient; }
    walls     { type zeroGradient; }
    frontAndBackPlanes { type empty; }
}
""")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("solver", choices=["tpef", "tfm"])
    ap.add_argument("case")
    ap.add_argument("--lib", help="absolute path of libdenseFoamModels.so (tpef)")
    ap.add_argument("--dt", type=float, default=2e-4)
    ap.add_argument("--endTime", type=float, default=1.5)
    ap.add_argument("--write", type=float, default=0.01)
    ap.add_argument("--nOuter", type=int, help="tpef: PIMPLE nOuterCorrectors (tutorial: 3)")
    a = ap.parse_args()
    if os.path.exists(a.case):
        shutil.rmtree(a.case)
    if a.solver == "tpef":
        if not a.lib or not os.path.isfile(a.lib):
            raise SystemExit("make_peer_cases.py: tpef needs --lib <existing libdenseFoamModels.so>")
        make_tpef(a.case, os.path.abspath(a.lib), a.dt, a.endTime, a.write, a.nOuter)
    else:
        make_tfm(a.case, a.dt, a.endTime, a.write)
    for tool in ("blockMesh", "setFields"):
        with open(os.path.join(a.case, "log." + tool), "w") as log:
            subprocess.run([tool], cwd=a.case, stdout=log, stderr=subprocess.STDOUT, check=True)
    print(f"wrote {a.case} ({a.solver}, dt {a.dt:g} s, endTime {a.endTime:g} s, write {a.write:g} s)")


if __name__ == "__main__":
    main()
