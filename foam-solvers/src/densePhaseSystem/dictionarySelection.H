/*---------------------------------------------------------------------------*\
    denseBed: phase-system core shared by denseTfmFoam and denseMfmFoam
-------------------------------------------------------------------------------
Description
    What both continuum solvers read the same way from their properties
    dictionary: a positive number, the drag law, the radial distribution and
    the kinetic-theory closures by name (the closures library's lists; a bad name is a FatalIOError that
    names the file, the key and the valid values), and the patches whose
    pressure is fixedFluxPressure.

\*---------------------------------------------------------------------------*/

#ifndef densePhase_dictionarySelection_H
#define densePhase_dictionarySelection_H

#include "fvCFD.H"
#include "fixedFluxPressureFvPatchScalarField.H"

#include "denseBed/closures/drag/DragLaws.h"
#include "denseBed/closures/kineticTheory/KineticTheoryModels.h"
#include "denseBed/closures/kineticTheory/RadialDistributions.h"

namespace Foam
{
namespace densePhase
{

//- A value > 0 of key in d; file names the dictionary in the message
template<class T>
inline T positiveEntry(const dictionary& d, const word& file, const word& key)
{
    const T v = d.get<T>(key);
    if (!(v > 0))
    {
        FatalIOErrorInFunction(d)
            << file << ": " << d.dictName() << "." << key << " = " << v
            << " must be > 0" << exit(FatalIOError);
    }
    return v;
}

//- key in d, one of the two words first (the default) and second; file names the dictionary
inline bool isSecondChoice
(
    const dictionary& d,
    const word& file,
    const word& key,
    const word& first,
    const word& second
)
{
    const word v = d.getOrDefault<word>(key, first);
    if (v != first && v != second)
    {
        FatalIOErrorInFunction(d)
            << file << ": " << key << " " << v << " is unknown; valid values: " << first << ", " << second
            << exit(FatalIOError);
    }
    return v == second;
}

//- The drag law named by dragModel; false for "none" (no gas-solids coupling)
inline bool selectDragLaw
(
    const dictionary& d,
    const word& file,
    word& name,
    ::denseBed::closures::drag::DragLawEntry& law
)
{
    namespace drag = ::denseBed::closures::drag;
    name = d.get<word>("dragModel");
    if (name == "none")
    {
        return false;
    }
    try
    {
        law = drag::findDragLaw(name);
    }
    catch (const ::denseBed::ClosureError&)
    {
        FatalIOErrorInFunction(d)
            << file << ": dragModel " << name << " is unknown; valid values: "
            << drag::dragLawNames().c_str()
            << ", none (no gas-solids coupling, for granular-only tests)"
            << exit(FatalIOError);
    }
    return true;
}

//- The radial distribution named by radialDistribution
inline ::denseBed::closures::kineticTheory::RadialDistributionModel selectRadialDistribution
(
    const dictionary& d,
    const word& file
)
{
    namespace kt = ::denseBed::closures::kineticTheory;
    const word name = d.get<word>("radialDistribution");
    try
    {
        return kt::findRadialDistribution(name);
    }
    catch (const ::denseBed::ClosureError&)
    {
        FatalIOErrorInFunction(d)
            << file << ": radialDistribution " << name << " is unknown; valid values: "
            << kt::radialDistributionNames().c_str() << exit(FatalIOError);
    }
    return kt::defaultRadialDistributionModel();
}

//- A kinetic-theory family member named by key (default: the thesis's, the
//  table's first entry); find and names are the closures library's
template<class Entry, class Find, class Names>
inline Entry selectKineticTheoryModel
(
    const dictionary& d,
    const word& file,
    const word& key,
    Find find,
    Names names,
    const Entry& thesis
)
{
    const word name = d.getOrDefault<word>(key, thesis.name);
    try
    {
        return find(name);
    }
    catch (const ::denseBed::ClosureError&)
    {
        FatalIOErrorInFunction(d)
            << file << ": " << key << " " << name << " is unknown; valid values: "
            << names().c_str() << exit(FatalIOError);
    }
    return thesis;
}

//- Patches with prescribed phase fluxes: p is fixedFluxPressure there
inline labelList fixedFluxPressurePatches(const volScalarField& p)
{
    labelList patches;
    forAll(p.boundaryField(), patchi)
    {
        if (isA<fixedFluxPressureFvPatchScalarField>(p.boundaryField()[patchi]))
        {
            patches.append(patchi);
        }
    }
    return patches;
}

} // End namespace densePhase
} // End namespace Foam

#endif

// ************************************************************************* //
