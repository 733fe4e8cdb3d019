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
const dimensionedScalar muGas("muGas", dimDynamicViscosity, coupling.gasViscosity());
// d rho/d p of the equation of state (couplingProperties equationOfState): M/(R T), or 0.
const dimensionedScalar psi(coupling.compressibility());

Info<< "Gas density rho (equationOfState of constant/couplingProperties)\n" << endl;
volScalarField rho
(
    IOobject
    (
        "rho", runTime.timeName(), mesh, IOobject::NO_READ,
        coupling.compressible() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimDensity, Zero),
    calculatedFvPatchScalarField::typeName
);
coupling.correctGasDensity(p, rho);
rho.oldTime();  // keep the old-time density from here on (ddt(alpha, rho))

#include "mapParticles.H"
alpha.oldTime();  // keep the old-time void fraction from here on (d(eps)/dt in the gas equations)
surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
// Gas mass flux eps_f rho_f phi [kg/s] (phi is the volumetric interstitial flux).
surfaceScalarField alphaRhoPhi("alphaRhoPhi", alphaf*fvc::interpolate(rho)*phi);

// A closed incompressible case needs a pressure level; a compressible gas has its own (its mass).
label pRefCell = 0;
scalar pRefValue = 0.0;
if (!coupling.compressible())
{
    setRefCell(p, pimple.dict(), pRefCell, pRefValue);
}
mesh.setFluxRequired(p.name());
