Info<< "Reading field p (gas pressure, Pa)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U (interstitial gas velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field alpha (gas volume fraction)\n" << endl;
volScalarField alpha
(
    IOobject("alpha", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

volScalarField Ksl
(
    IOobject("Ksl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);

volVectorField Us
(
    IOobject("Us", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector(dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);

#include "createPhi.H"

cfdDemCoupling coupling(mesh, runTime);
const dimensionedScalar rhoGas("rhoGas", dimDensity, coupling.gasDensity());
const dimensionedScalar nuGas("nuGas", dimViscosity, coupling.gasViscosity()/coupling.gasDensity());

#include "mapParticles.H"
alpha.oldTime();  // keep the old-time void fraction from here on (d(eps)/dt in the gas equations)
surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
surfaceScalarField alphaPhi("alphaPhi", alphaf*phi);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());
