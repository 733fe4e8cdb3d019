/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
\*---------------------------------------------------------------------------*/

#include "NieuwlandConductivity.H"
#include "closureFields.H"
#include "addToRunTimeSelectionTable.H"

#include "denseBed/closures/kineticTheory/TwoFluidClosures.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{
    defineTypeNameAndDebug(Nieuwland, 0);
    addToRunTimeSelectionTable(conductivityModel, Nieuwland, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::conductivityModels::Nieuwland::Nieuwland
(
    const dictionary& dict
)
:
    conductivityModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::conductivityModels::Nieuwland::kappa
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
        return kt::granularConductivity(kt::GranularState{a, d, rho, theta, ev, g});
    };

    return denseFoamModels::cellwise
    (
        typeName,
        "kappa",
        dimensionSet(1, -1, -1, 0, 0),
        op,
        alpha1,
        Theta,
        g0,
        rho1,
        da
    );
}


// ************************************************************************* //
