/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Description
    Start-up check of the solids fractions read from the time directory:
    every alpha_i in [0, 1] and their sum in [0, maxPacking] (the closures
    diverge at the packing limit).  A fresh start (no correction state in the
    time directory) must also keep the sum at or below freshStartMargin x
    maxPacking: there the frictional pressure, which diverges at maxPacking,
    acts as an explicit force on the bed surface in the first step, before
    any implicit correction exists (a bed at 0.59 of 0.60 starts at 65 m/s,
    at 0.60 at 8e6 m/s; tests/stress *_packing).  A restart of a running bed
    is not limited.  A FatalError names the file, the cell, the value and the
    allowed range; nothing has been written yet.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_checkSolidsFractions_H
#define densePhase_checkSolidsFractions_H

#include "fvCFD.H"

namespace Foam
{
namespace densePhase
{

//- Largest share of maxPacking a fresh start may begin at
constexpr scalar freshStartMargin = 0.97;

inline void checkSolidsFractions
(
    const UPtrList<const volScalarField>& alphas,
    const scalarField& maxPacking,
    const word& propertiesFile,
    const bool freshStart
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
        if (freshStart && total[c] > freshStartMargin*maxPacking[c] + tol)
        {
            FatalErrorInFunction
                << setprecision(6)
                << alphas[0].objectPath() << ": cell " << c << " has a total solids fraction "
                << total[c] << (alphas.size() > 1 ? " (sum over the species)" : "")
                << ", within " << 100*(1 - freshStartMargin) << "% of maxPacking = " << maxPacking[c]
                << " of " << propertiesFile << ". At a fresh start the solids pressure there, which"
                << " diverges at maxPacking, acts explicitly on the bed surface in the first step and"
                << " throws the solids out at up to 1e6 m/s. Remedy: start the bed at or below "
                << freshStartMargin*maxPacking[c] << " (" << freshStartMargin << " maxPacking; a"
                << " poured bed is 0.55-0.58 for maxPacking 0.60) and let it settle. A restart from"
                << " a time directory of a running case is not limited" << exit(FatalError);
        }
    }
}

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
