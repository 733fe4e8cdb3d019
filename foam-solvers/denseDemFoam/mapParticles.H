// Particles -> cells (void fraction, Ksl, Us). An error of the coupling core (the solids do not fit in the
// mesh at 1 - minVoidFraction, the limiter cannot place them) is a FatalError with its message, not an
// uncaught exception (std::terminate, SIGABRT, and no word of the cause).
try
{
    coupling.mapParticles(alpha, Ksl, Us);
}
catch (const std::exception& e)
{
    FatalErrorInFunction
        << e.what() << nl << "    (at t = " << runTime.timeName()
        << ", mapping the particles of the DEM onto the gas mesh)" << exit(FatalError);
}
