/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Description
    The run stops at once when a solids or gas speed exceeds velocityLimit
    (or is not a number): an unstable run otherwise goes on writing
    meaningless fields (tests/stress tfm_cells_small reached 1.8e4 m/s and
    exited 0).  The message names the speeds, the key and the remedies; the
    time directories written so far are intact.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_velocityLimit_H
#define densePhase_velocityLimit_H

#include "fvCFD.H"

namespace Foam
{
namespace densePhase
{

inline void checkVelocityLimit
(
    const Time& runTime,
    const scalar maxSolidsSpeed,
    const scalar maxGasSpeed,
    const scalar limit,
    const word& propertiesFile
)
{
    if (maxSolidsSpeed < limit && maxGasSpeed < limit) return;  // false for NaN too
    FatalErrorInFunction
        << setprecision(6) << "at t = " << runTime.timeName() << " the largest solids speed is " << maxSolidsSpeed
        << " m/s and the largest gas speed " << maxGasSpeed << " m/s, above velocityLimit = "
        << limit << " m/s of " << propertiesFile << " (or not a number): the run is unstable."
        << " Remedy: a smaller maxCo or maxDeltaT in system/controlDict; with cells of a few"
        << " particle diameters or less, the transported granular temperature"
        << " (granularTemperature transport) or a lower thetaMax; an initial bed below the packing"
        << " limit. The last time directory written is intact" << exit(FatalError);
}

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
