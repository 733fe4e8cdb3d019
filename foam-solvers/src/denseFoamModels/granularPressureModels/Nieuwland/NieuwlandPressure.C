/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
\*---------------------------------------------------------------------------*/

#include "NieuwlandPressure.H"
#include "addToRunTimeSelectionTable.H"

#include "denseBed/closures/kineticTheory/TwoFluidClosures.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{
    defineTypeNameAndDebug(Nieuwland, 0);
    addToRunTimeSelectionTable
    (
        granularPressureModel,
        Nieuwland,
        dictionary
    );
}
}
}


namespace
{
namespace kt = ::denseBed::closures::kineticTheory;

// P_s/theta of the closure: any diameter (P_s does not depend on it), theta = 1
inline Foam::scalar pressureCoeff
(
    Foam::scalar alpha,
    Foam::scalar g0,
    Foam::scalar rho,
    Foam::scalar e
)
{
    return kt::solidsPressure(kt::GranularState{alpha, 1.0, rho, 1.0, e, g0});
}
} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::granularPressureModels::Nieuwland::Nieuwland
(
    const dictionary& dict
)
:
    granularPressureModel(dict),
    limiter_(typeName, "alpha < 0: evaluated at 0")
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::Nieuwland::
granularPressureCoeff
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    const scalar ev = e.value();
    label nLimited = 0;
    auto op = [ev, &nLimited](scalar a, scalar g, scalar rho)
    {
        if (a < 0)
        {
            a = 0;
            ++nLimited;
        }
        return pressureCoeff(a, g, rho, ev);
    };

    tmp<volScalarField> tresult
    (
        denseFoamModels::cellwise
        (
            typeName,
            "granularPressureCoeff",
            rho1.dimensions(),
            op,
            alpha1,
            g0,
            rho1
        )
    );
    limiter_.add(nLimited);
    return tresult;
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::Nieuwland::
granularPressureCoeffPrime
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& g0prime,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    const scalar ev = e.value();
    const scalar h = 0.01;
    label nLimited = 0;
    auto op = [ev, h, &nLimited](scalar a, scalar g, scalar gPrime, scalar rho)
    {
        if (a < 0)
        {
            a = 0;
            ++nLimited;
        }

        // Linear in g0: exact
        const scalar P = pressureCoeff(a, g, rho, ev);
        const scalar dPdg = (pressureCoeff(a, 2*g, rho, ev) - P)/g;

        // Quadratic in alpha: central or one-sided three-point, both exact
        const scalar dPda =
            a >= h
          ? (pressureCoeff(a + h, g, rho, ev) - pressureCoeff(a - h, g, rho, ev))
           /(2*h)
          : (
               -3*P
              + 4*pressureCoeff(a + h, g, rho, ev)
              - pressureCoeff(a + 2*h, g, rho, ev)
            )/(2*h);

        return dPda + dPdg*gPrime;
    };

    tmp<volScalarField> tresult
    (
        denseFoamModels::cellwise
        (
            typeName,
            "granularPressureCoeffPrime",
            rho1.dimensions(),
            op,
            alpha1,
            g0,
            g0prime,
            rho1
        )
    );
    limiter_.add(nLimited);
    return tresult;
}


// ************************************************************************* //
