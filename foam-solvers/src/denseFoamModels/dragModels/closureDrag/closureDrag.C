/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
\*---------------------------------------------------------------------------*/

#include "closureDrag.H"
#include "phasePair.H"

#include "denseBed/closures/drag/DragState.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class Law>
const Foam::word Foam::dragModels::closureDrag<Law>::typeName
(
    Foam::word("denseBed::") + Law::name
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Law>
Foam::dragModels::closureDrag<Law>::closureDrag
(
    const dictionary& dict,
    const phasePair& pair,
    const bool registerObject
)
:
    dragModel(dict, pair, registerObject),
    limiter_
    (
        word("denseBed::") + Law::name,
        "alpha." + pair.dispersed().name()
      + " outside [0, 1 - residualAlpha." + pair.continuous().name()
      + "]: evaluated at the nearest bound"
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Law>
Foam::tmp<Foam::volScalarField>
Foam::dragModels::closureDrag<Law>::CdRe() const
{
    namespace drag = ::denseBed::closures::drag;

    const scalar phiMax =
        1.0 - max(pair_.continuous().residualAlpha().value(), SMALL);

    label nLimited = 0;
    auto op =
        [phiMax, &nLimited]
        (
            scalar alphaD,
            scalar magUr,
            scalar d,
            scalar rhoC,
            scalar nuC
        )
        {
            scalar phi = alphaD;
            if (phi < 0 || phi > phiMax)
            {
                phi = min(max(phi, scalar(0)), phiMax);
                ++nLimited;
            }
            const drag::DragState s =
                drag::DragState::monodisperse(phi, magUr, d, rhoC, rhoC*nuC);
            return 24.0*s.gasFraction()*Law::evaluate(s).F;
        };

    tmp<volScalarField> tCdRe
    (
        denseFoamModels::cellwise
        (
            typeName,
            "CdRe",
            dimless,
            op,
            pair_.dispersed(),
            pair_.magUr()(),
            pair_.dispersed().d()(),
            pair_.continuous().rho(),
            pair_.continuous().nu()()
        )
    );

    limiter_.add(nLimited);

    return tCdRe;
}


// ************************************************************************* //
