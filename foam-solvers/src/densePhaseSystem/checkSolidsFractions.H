/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Description
    Start-up check of the solids fractions read from the time directory:
    every alpha_i in [0, 1] and their sum in [0, maxPacking] (the closures
    diverge at the packing limit).  A FatalError names the file, the cell,
    the value and the allowed range; nothing has been written yet.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_checkSolidsFractions_H
#define densePhase_checkSolidsFractions_H

#include "fvCFD.H"

namespace Foam
{
namespace densePhase
{

inline void checkSolidsFractions
(
    const UPtrList<const volScalarField>& alphas,
    const scalarField& maxPacking,
    const word& propertiesFile
)
{
    const fvMesh& mesh = alphas[0].mesh();
    const scalar tol = 1e-12;
    scalarField total(mesh.nCells(), 0.0);
    forAll(alphas, i)
    {
        const volScalarField& a = alphas[i];
        forAll(a, c)
        {
            if (!(a[c] >= -tol && a[c] <= 1 + tol))
            {
                FatalErrorInFunction
                    << a.objectPath() << ": cell " << c << " has " << a.name() << " = "
                    << a[c] << "; a solids fraction must lie in [0, 1]" << exit(FatalError);
            }
            total[c] += a[c];
        }
    }
    forAll(total, c)
    {
        if (total[c] > maxPacking[c] + tol)
        {
            FatalErrorInFunction
                << alphas[0].objectPath() << ": cell " << c << " has a total solids fraction "
                << total[c] << (alphas.size() > 1 ? " (sum over the species)" : "")
                << " above maxPacking = " << maxPacking[c] << " of " << propertiesFile
                << "; the initial bed must be at or below the packing limit" << exit(FatalError);
        }
    }
}

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
