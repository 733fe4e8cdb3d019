// Fields of denseTfmFoam: solids fraction, phase velocities, gas pressure,
// granular temperature (read); closures and fluxes (derived).

denseTfm::tfmModels models(mesh);

const dimensionedScalar rhoS("rhoS", dimDensity, models.rhoS());
const dimensionedScalar rhoG("rhoG", dimDensity, models.rhoG());
const dimensionedScalar muG("muG", dimDynamicViscosity, models.muG());
const scalar alphaMax = models.maxPacking();
const scalar residualAlpha = models.residualAlpha();

Info<< "Reading field alpha.solids\n" << endl;
volScalarField alpha1
(
    IOobject("alpha.solids", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
alpha1.oldTime();
{
    UPtrList<const volScalarField> a(1);
    a.set(0, &alpha1);
    // A fresh start: no correction state (pPrime.solids) in the time directory.
    const bool freshStart =
        !IOobject("pPrime.solids", runTime.timeName(), mesh).typeHeaderOk<volScalarField>(true);
    densePhase::checkSolidsFractions
    (
        a, scalarField(mesh.nCells(), alphaMax), "constant/tfmProperties", freshStart
    );
}

volScalarField alpha2
(
    IOobject("alpha.gas", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    1.0 - alpha1
);

Info<< "Reading field U.solids\n" << endl;
volVectorField U1
(
    IOobject("U.solids", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U.gas\n" << endl;
volVectorField U2
(
    IOobject("U.gas", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field Theta\n" << endl;
volScalarField Theta
(
    IOobject("Theta", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
// The transported theta's production (viscous heating, ~ mu_s ~ sqrt(theta)) vanishes at theta = 0: a
// start from Theta = 0 everywhere would stay there, a bed without granular stresses.
if (models.transportTheta() && gMax(Theta.primitiveField()) <= 0)
{
    FatalErrorInFunction
        << "granularTemperature transport (constant/tfmProperties) with Theta = 0 in every cell of "
        << runTime.timeName() << "/Theta: the production of theta is proportional to sqrt(theta), so "
        << "it would stay 0; start from a small positive value (e.g. internalField uniform 1e-4; "
        << "[m2/s2]) or use granularTemperature algebraic" << exit(FatalError);
}

// Phase volumetric fluxes (of the phase velocity) and phase-volume fluxes.
surfaceScalarField phi1
(
    IOobject("phi.solids", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(U1)
);
surfaceScalarField phi2
(
    IOobject("phi.gas", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(U2)
);
phi1.oldTime();
phi2.oldTime();

surfaceScalarField alphaPhi1
(
    IOobject("alphaPhi.solids", runTime.timeName(), mesh),
    fvc::interpolate(alpha1)*phi1
);
// Mixture volume flux (divergence free after the pressure equation).
surfaceScalarField phi
(
    // Written and read back: the MULES step bounds alpha about this flux, so a restart must see the
    // same one (recomputed from the phase fluxes it differs by the pressure solver's tolerance).
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    alphaPhi1 + fvc::interpolate(alpha2)*phi2
);
surfaceScalarField alphaPhi2("alphaPhi.gas", phi - alphaPhi1);

// Closures.
denseTfm::ktgfCoeffs ktgf(alpha1);

volScalarField beta
(
    IOobject("beta", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);

volScalarField Pf
(
    IOobject("Pf.solids", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimPressure, Zero),
    zeroGradientFvPatchScalarField::typeName
);
volScalarField dPf
(
    IOobject("dPfdAlpha.solids", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimPressure, Zero),
    zeroGradientFvPatchScalarField::typeName
);
// Frictional shear viscosity (Schaeffer; 0 unless frictionalViscosity is on) [Pa s]
volScalarField muF
(
    IOobject("muFriction.solids", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimPressure*dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);

// Total solids normal stress P_s(kinetic) + P_f(frictional) [Pa]; written.
volScalarField Ps
(
    IOobject("Ps.solids", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimPressure, Zero),
    zeroGradientFvPatchScalarField::typeName
);
// dPs/d alpha at constant theta [Pa] and the face coefficients of the solids
// flux sensitivity to grad(Ps) (m^3 s/kg), kept from one step to the next
// for the implicit solids-pressure correction.  Both are written and read
// back on restart, so that a resumed run continues the uninterrupted one to
// round-off (docs/stability.md); a case without them starts from zero.
const bool resumedState =
    IOobject("rA1P", runTime.timeName(), mesh).typeHeaderOk<surfaceScalarField>(true)
 && IOobject("pPrime.solids", runTime.timeName(), mesh).typeHeaderOk<volScalarField>(true);
volScalarField pPrime
(
    resumedState
  ? volScalarField
    (
        IOobject("pPrime.solids", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
        mesh
    )
  : volScalarField
    (
        IOobject("pPrime.solids", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        zeroGradientFvPatchScalarField::typeName
    )
);
surfaceScalarField rA1Pf
(
    resumedState
  ? surfaceScalarField
    (
        IOobject("rA1P", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
        mesh
    )
  : surfaceScalarField
    (
        IOobject("rA1P", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh,
        dimensionedScalar(dimVolume*dimTime/dimMass, Zero)
    )
);

// Patches whose fluxes are prescribed by the velocity BCs: p is
// fixedFluxPressure there (walls, inlets).
const labelList fixedFluxPatches(densePhase::fixedFluxPressurePatches(p));

mesh.setFluxRequired(p.name());
mesh.setFluxRequired(alpha1.name());

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
// v1912's setRefCell reads pRefCell as a cell of the master's subdomain, so a
// decomposed closed box would fix p in another cell than the serial run.
if (Pstream::parRun() && p.needReference() && pimple.dict().found("pRefCell"))
{
    WarningInFunction
        << "pRefCell " << pimple.dict().get<label>("pRefCell") << " is a cell of the master's"
        << " subdomain in a parallel run; use pRefPoint (docs/parallel.md)" << endl;
}
