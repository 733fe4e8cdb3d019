// Phase Courant number and adaptive time step: the phase-system core's
// densePhase::phaseCourantNumber (src/densePhaseSystem/solidsContinuity.H).
{
    UPtrList<const surfaceScalarField> phis(2);
    phis.set(0, &phi1);
    phis.set(1, &phi2);
    CoNum = densePhase::phaseCourantNumber(phis, runTime, adjustTimeStep, maxCo, maxDeltaT);
}
