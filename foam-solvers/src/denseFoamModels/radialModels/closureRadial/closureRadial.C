/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
\*---------------------------------------------------------------------------*/

#include "closureRadial.H"

#include <type_traits>

#include "denseBed/closures/kineticTheory/RadialDistributions.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class Model>
const Foam::word
Foam::kineticTheoryModels::radialModels::closureRadial<Model>::typeName
(
    Foam::word("denseBed::") + Model::name
);


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Model>
template<class Fn>
Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::radialModels::closureRadial<Model>::evaluate
(
    const word& name,
    Fn fn,
    const volScalarField& alpha,
    const scalar alphaMax,
    const scalar alphaMin
) const
{
    namespace kt = ::denseBed::closures::kineticTheory;

    const scalar alphaCap = kt::radialDistributionCapFraction*alphaMax;

    label nLimited = 0;
    auto op = [&](scalar a)
    {
        if (a < 0 || a >= alphaMax)
        {
            a = min(max(a, scalar(0)), alphaCap);
            ++nLimited;
        }
        return fn(max(a, alphaMin), alphaMax);
    };

    tmp<volScalarField> tresult
    (
        denseFoamModels::cellwise(typeName, name, dimless, op, alpha)
    );

    limiter_.add(nLimited);

    return tresult;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Model>
Foam::kineticTheoryModels::radialModels::closureRadial<Model>::closureRadial
(
    const dictionary& dict
)
:
    radialModel(dict),
    limiter_
    (
        word("denseBed::") + Model::name,
        "alpha outside [0, alphaMax): evaluated at 0 or at 0.999 alphaMax"
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Model>
Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::radialModels::closureRadial<Model>::g0
(
    const volScalarField& alpha,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    return evaluate("g0", &Model::g0, alpha, alphaMax.value(), 0);
}


template<class Model>
Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::radialModels::closureRadial<Model>::g0prime
(
    const volScalarField& alpha,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    // dg0 of SinclairJackson is infinite at alpha = 0: the stock model's floor
    const scalar alphaMin =
        std::is_same
        <
            Model,
            ::denseBed::closures::kineticTheory::SinclairJackson
        >::value
      ? 1e-3
      : 0;

    return evaluate("g0prime", &Model::dg0, alpha, alphaMax.value(), alphaMin);
}


// ************************************************************************* //
