/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
\*---------------------------------------------------------------------------*/

#include "NieuwlandViscosity.H"
#include "closureFields.H"
#include "addToRunTimeSelectionTable.H"

#include "denseBed/closures/kineticTheory/TwoFluidClosures.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{
    defineTypeNameAndDebug(Nieuwland, 0);
    addToRunTimeSelectionTable(viscosityModel, Nieuwland, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::viscosityModels::Nieuwland::Nieuwland
(
    const dictionary& dict
)
:
    viscosityModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::viscosityModels::Nieuwland::nu
(
    const volScalarField& alpha1,
    const volScalarField& Theta,
    const volScalarField& g0,
    const volScalarField& rho1,
    const volScalarField& da,
    const dimensionedScalar& e
) const
{
    namespace kt = ::denseBed::closures::kineticTheory;

    const scalar ev = e.value();
    auto op = [ev](scalar a, scalar theta, scalar g, scalar rho, scalar d)
    {
        return
            kt::solidsShearViscosity(kt::GranularState{a, d, rho, theta, ev, g})
           /rho;
    };

    return denseFoamModels::cellwise
    (
        typeName,
        "nu",
        dimViscosity,
        op,
        alpha1,
        Theta,
        g0,
        rho1,
        da
    );
}


// ************************************************************************* //
