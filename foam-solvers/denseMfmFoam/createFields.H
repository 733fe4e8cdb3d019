// Fields of denseMfmFoam: per species alpha.<s>, U.<s> (read), the gas
// velocity U.gas, the pressure p and the mixture granular temperature Theta
// [J] (read); fluxes and closure fields (derived).

denseMfm::mfmModels models(mesh);
const label nSpecies = models.nSpecies();
const wordList& speciesNames = models.names();

const dimensionedScalar rhoG("rhoG", dimDensity, models.rhoG());
const dimensionedScalar muG("muG", dimDynamicViscosity, models.muG());
const scalar residualAlpha = models.residualAlpha();

// Uses of the Theta cap (reported once, and at the end of the run).
denseFoamModels::closureLimiter thetaCapped
(
    "denseMfmFoam Theta",
    "Theta above thetaMax (x the lightest particle mass): set to the cap"
);

// Cell-steps with a total solids fraction above eps_max (reported at the end).
label overPackedCells = 0;

// State carried from one step into the next step's solids continuity
// (x_i, dP/d alpha_i, the face response R_i): written, and read back on
// restart so that a resumed run continues the uninterrupted one.
const bool resumedState = IOobject("pPrime." + speciesNames[0], runTime.timeName(), mesh)
    .typeHeaderOk<volScalarField>(true);

// Make a cell-valued (zeroGradient) derived field.
auto derivedField = [&mesh, &runTime](const word& name, const dimensionSet& dims, bool write)
{
    if (write && IOobject(name, runTime.timeName(), mesh).typeHeaderOk<volScalarField>(true))
    {
        return new volScalarField
        (
            IOobject(name, runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
            mesh
        );
    }
    return new volScalarField
    (
        IOobject(name, runTime.timeName(), mesh, IOobject::NO_READ,
                 write ? IOobject::AUTO_WRITE : IOobject::NO_WRITE),
        mesh,
        dimensionedScalar(dims, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
};

PtrList<volScalarField> alphas(nSpecies);
PtrList<volVectorField> Us(nSpecies);
PtrList<surfaceScalarField> phis(nSpecies);
PtrList<surfaceScalarField> alphaPhis(nSpecies);
PtrList<dimensionedScalar> rhos(nSpecies);
forAll(speciesNames, i)
{
    const word& s = speciesNames[i];
    rhos.set(i, new dimensionedScalar("rho." + s, dimDensity, models.density(i)));
    Info<< "Reading field alpha." << s << endl;
    alphas.set
    (
        i,
        new volScalarField
        (
            IOobject("alpha." + s, runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
            mesh
        )
    );
    alphas[i].oldTime();
    Info<< "Reading field U." << s << endl;
    Us.set
    (
        i,
        new volVectorField
        (
            IOobject("U." + s, runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
            mesh
        )
    );
    phis.set
    (
        i,
        new surfaceScalarField
        (
            IOobject("phi." + s, runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
            fvc::flux(Us[i])
        )
    );
    phis[i].oldTime();
    alphaPhis.set
    (
        i,
        new surfaceScalarField
        (
            IOobject("alphaPhi." + s, runTime.timeName(), mesh),
            fvc::interpolate(alphas[i])*phis[i]
        )
    );
}

// Initial fractions: each in [0, 1], the total at or below the cell's eps_max.
{
    UPtrList<const volScalarField> a(nSpecies);
    forAll(alphas, i)
    {
        a.set(i, &alphas[i]);
    }
    scalarField epsMax(mesh.nCells());
    scalar eps[denseMfm::mf::maxSpecies];
    forAll(epsMax, c)
    {
        for (label i = 0; i < nSpecies; ++i)
        {
            eps[i] = alphas[i][c];
        }
        epsMax[c] = models.cellMaxPacking(eps);
    }
    densePhase::checkSolidsFractions(a, epsMax, "constant/mfmProperties", !resumedState);
}

// Total solids fraction (written) and gas fraction.
// (calculated patches: the sum of the species' patch values, so that the gas
// fraction on an inlet is that of the species' conditions)
tmp<volScalarField> tAlphaSum(1.0*alphas[0]);
for (label i = 1; i < nSpecies; ++i)
{
    tAlphaSum.ref() += alphas[i];
}
volScalarField alphaS
(
    IOobject("alpha.solids", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    tAlphaSum
);

volScalarField alphaG
(
    IOobject("alpha.gas", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    1.0 - alphaS
);

Info<< "Reading field U.gas\n" << endl;
volVectorField Ug
(
    IOobject("U.gas", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
surfaceScalarField phiG
(
    IOobject("phi.gas", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(Ug)
);
phiG.oldTime();

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field Theta (mixture granular temperature, J)\n" << endl;
volScalarField Theta
(
    IOobject("Theta", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
if (Theta.dimensions() != dimEnergy)
{
    FatalErrorInFunction
        << "field Theta has dimensions " << Theta.dimensions()
        << "; the MFM mixture granular temperature is in J [1 2 -2 0 0 0 0]"
        << " (theta = m <C^2>/3, mfm-closures.md §2)" << exit(FatalError);
}

// Mixture volume flux (divergence free after the pressure equation), built as
// pEqn.H builds it: sum_i alpha_i,f phi_i + (1 - sum_i alpha_i,f) phi_gas.
surfaceScalarField phiMixture
(
    "phiMixture", alphaPhis[0] + (1.0 - fvc::interpolate(alphas[0]))*phiG
);
for (label i = 1; i < nSpecies; ++i)
{
    phiMixture += alphaPhis[i] - fvc::interpolate(alphas[i])*phiG;
}
surfaceScalarField phi
(
    // Written and read back: the MULES step bounds alpha about this flux, so a restart must see the
    // same one (recomputed from the phase fluxes it differs by the pressure solver's tolerance).
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    phiMixture
);
surfaceScalarField alphaPhiG("alphaPhi.gas", phi);
forAll(alphaPhis, i)
{
    alphaPhiG -= alphaPhis[i];
}

// Closure fields (cell values, recomputed by updateClosures.H).
PtrList<volScalarField> betas(nSpecies);          // gas-species drag [kg/m3/s]
PtrList<volScalarField> muI(nSpecies);            // partial shear viscosity [Pa s]
PtrList<volScalarField> lambdaI(nSpecies);        // partial bulk viscosity [Pa s]
PtrList<volScalarField> numberFraction(nSpecies); // x_i = n_i/n: share of grad(P) on species i
PtrList<volScalarField> dPdAlpha(nSpecies);       // d(p_s + P_f)/d alpha_i at constant theta [Pa]
PtrList<volScalarField> thermalForce(nSpecies);   // t_i [Pa], force t_i grad ln theta
PtrList<volScalarField> speciesTheta(nSpecies);   // theta_i/m_i [m2/s2] (written)
PtrList<volVectorField> segregationForce(nSpecies); // G_i = Pi^ex_i - x_i sum_j Pi^ex_j [N/m3]
PtrList<volScalarField> idealPressure(nSpecies);   // n_i theta [Pa]: its gradient acts on the faces
PtrList<volScalarField> massFraction(nSpecies);    // w_i = alpha_i rho_i/sum_k alpha_k rho_k
PtrList<volScalarField> stressShareCell(nSpecies); // share of the normal-stress stiffness (implicit correction)
PtrList<volScalarField> frictionShare(nSpecies);   // share of grad(P_f): w_i (default) or x_i
forAll(speciesNames, i)
{
    const word& s = speciesNames[i];
    betas.set(i, derivedField("beta." + s, dimDensity/dimTime, false));
    muI.set(i, derivedField("mu." + s, dimDynamicViscosity, false));
    lambdaI.set(i, derivedField("lambda." + s, dimDynamicViscosity, false));
    numberFraction.set(i, derivedField("x." + s, dimless, true));
    dPdAlpha.set(i, derivedField("pPrime." + s, dimPressure, true));
    thermalForce.set(i, derivedField("thermalForce." + s, dimPressure, false));
    speciesTheta.set(i, derivedField("Theta." + s, dimVelocity*dimVelocity, true));
    idealPressure.set(i, derivedField("pIdeal." + s, dimPressure, false));
    massFraction.set(i, derivedField("w." + s, dimless, false));
    frictionShare.set(i, derivedField("shareFriction." + s, dimless, false));
    stressShareCell.set(i, derivedField("y." + s, dimless, false));
    segregationForce.set
    (
        i,
        new volVectorField
        (
            IOobject("Fseg." + s, runTime.timeName(), mesh),
            mesh,
            dimensionedVector(dimPressure/dimLength, Zero),
            zeroGradientFvPatchVectorField::typeName
        )
    );
}
// Solid-solid friction K_ij (i < j), pair index ij = i*nSpecies + j.
PtrList<volScalarField> friction(nSpecies*nSpecies);
for (label i = 0; i < nSpecies; ++i)
{
    for (label j = i + 1; j < nSpecies; ++j)
    {
        friction.set
        (
            i*nSpecies + j,
            derivedField("K." + speciesNames[i] + "." + speciesNames[j], dimDensity/dimTime, false)
        );
    }
}

autoPtr<volScalarField> PsPtr(derivedField("Ps.solids", dimPressure, true));
volScalarField& Ps = *PsPtr;
// p_s + P_f - sum_i n_i theta: the excess normal stress (its kinetic part shared as x_i on the faces)
autoPtr<volScalarField> PexPtr(derivedField("Pex.solids", dimPressure, false));
volScalarField& Pex = *PexPtr;   // p_s + P_f
// P_f: the frictional normal stress, shared by mass fraction (docs/mfm.md)
autoPtr<volScalarField> PfPtr(derivedField("Pf.solids", dimPressure, false));
volScalarField& Pfric = *PfPtr;
autoPtr<volScalarField> muSPtr(derivedField("mu.solids", dimDynamicViscosity, false));
volScalarField& muS = *muSPtr;
autoPtr<volScalarField> lambdaSPtr(derivedField("lambda.solids", dimDynamicViscosity, false));
volScalarField& lambdaS = *lambdaSPtr;
autoPtr<volScalarField> kappaSPtr(derivedField("kappa.solids", dimless/dimLength/dimTime, false));
volScalarField& kappaS = *kappaSPtr;
autoPtr<volScalarField> psByThetaPtr(derivedField("psByTheta", dimless/dimVolume, false));
volScalarField& psByTheta = *psByThetaPtr;
autoPtr<volScalarField> gamma0ByThetaPtr(derivedField("gamma0ByTheta", dimless/dimVolume/dimTime, false));
volScalarField& gamma0ByTheta = *gamma0ByThetaPtr;
autoPtr<volScalarField> gamma1ByThetaPtr(derivedField("gamma1ByTheta", dimless/dimVolume, false));
volScalarField& gamma1ByTheta = *gamma1ByThetaPtr;
autoPtr<volScalarField> betaByMassPtr(derivedField("betaByMass", dimless/dimVolume/dimTime, false));
volScalarField& betaByMass = *betaByMassPtr;
// eps_max per cell: written when it depends on the local composition.
autoPtr<volScalarField> maxPackingPtr
(
    derivedField("maxPacking", dimless, models.compositionDependentPacking())
);
volScalarField& maxPackingField = *maxPackingPtr;

// Face sensitivities of phi_i to a force on species i alone, kept from the
// last pressure solve for the implicit alpha correction (m^3 s/kg).
PtrList<surfaceScalarField> selfSensitivity(nSpecies);
forAll(speciesNames, i)
{
    IOobject rapIO("rAP." + speciesNames[i], runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE);
    if (resumedState && rapIO.typeHeaderOk<surfaceScalarField>(true))
    {
        selfSensitivity.set(i, new surfaceScalarField(rapIO, mesh));
    }
    else
    {
        selfSensitivity.set
        (
            i,
            new surfaceScalarField
            (
                IOobject("rAP." + speciesNames[i], runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
                mesh,
                dimensionedScalar(dimVolume*dimTime/dimMass, Zero)
            )
        );
    }
}

// Patches whose fluxes are prescribed by the velocity BCs: p is
// fixedFluxPressure there (walls, inlets).
const labelList fixedFluxPatches(densePhase::fixedFluxPressurePatches(p));

mesh.setFluxRequired(p.name());
forAll(alphas, i)
{
    mesh.setFluxRequired(alphas[i].name());
}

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

// Mass-averaged solids velocity u_s and its face flux (the KTGF mixture
// velocity: the species stresses and theta are built from it); for one
// species they are U and phi of that species.
volVectorField Umix
(
    IOobject("U.solids", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    Us[0]
);
surfaceScalarField phiMix
(
    IOobject("phi.solids", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    phis[0]
);
