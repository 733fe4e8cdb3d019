// Phase Courant number Co = 0.5 max_k max_cells sum|phi_k|/V dt and the
// adaptive time step of v1912's setDeltaT.H logic (controlDict:
// adjustTimeStep, maxCo, maxDeltaT): immediate decrease, damped increase.
{
    const scalarField sumPhi
    (
        max
        (
            fvc::surfaceSum(mag(phi1))().primitiveField(),
            fvc::surfaceSum(mag(phi2))().primitiveField()
        )
    );
    CoNum = 0.5*gMax(sumPhi/mesh.V().field())*runTime.deltaTValue();
    Info<< "Courant Number max: " << CoNum << endl;

    if (adjustTimeStep)
    {
        const scalar maxDeltaTFact = maxCo/(CoNum + SMALL);
        const scalar deltaTFact = min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);
        runTime.setDeltaT(min(deltaTFact*runTime.deltaTValue(), maxDeltaT));
        Info<< "deltaT = " << runTime.deltaTValue() << endl;
    }
}
