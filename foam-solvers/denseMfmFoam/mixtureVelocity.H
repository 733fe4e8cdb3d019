// Mass-averaged solids velocity u_s and flux (the KTGF mixture velocity);
// for one species exactly U and phi of that species.
{
    if (nSpecies == 1)
    {
        Umix = Us[0];
        phiMix = phis[0];
    }
    else
    {
        volScalarField rhoAlpha(rhos[0]*max(alphas[0], residualAlpha));
        surfaceScalarField rhoAlphaf(fvc::interpolate(rhoAlpha));
        volVectorField momentum(rhoAlpha*Us[0]);
        surfaceScalarField massFlux(rhoAlphaf*phis[0]);
        for (label i = 1; i < nSpecies; ++i)
        {
            const volScalarField ra(rhos[i]*max(alphas[i], residualAlpha));
            const surfaceScalarField raf(fvc::interpolate(ra));
            momentum += ra*Us[i];
            massFlux += raf*phis[i];
            rhoAlpha += ra;
            rhoAlphaf += raf;
        }
        Umix = momentum/rhoAlpha;
        Umix.correctBoundaryConditions();
        phiMix = massFlux/rhoAlphaf;
    }

}
