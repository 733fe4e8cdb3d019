/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
-------------------------------------------------------------------------------
Class
    Foam::kineticTheoryModels::radialModels::closureRadial

Description
    twoPhaseEulerFoam kineticTheory radialModel that evaluates the denseBed
    radial distribution function Model
    (coupling/closures/include/denseBed/closures/kineticTheory/RadialDistributions.h)
    per cell: g0 = Model::g0(alpha, alphaMax), g0prime = Model::dg0(alpha,
    alphaMax). Every model of AllRadialDistributions is registered as
    "denseBed::<Model::name>" (closureRadialModels.C); the thesis default is
    denseBed::MaAhmadi with alphaMax 0.60 in kineticTheoryCoeffs.

    alphaMinFriction is not used (the stock SinclairJackson caps g0 at it;
    the closures cap the diverging models at 0.999 alphaMax instead).

    Range: the closures take 0 <= alpha < alphaMax. kineticTheoryModel passes
    the raw phase fraction to pPrime(), so alpha < 0 is evaluated at 0 and
    alpha >= alphaMax at the closure's own cap 0.999 alphaMax (where the
    diverging models already return their capped value); such values are
    counted and logged. The one fixed regularisation is that of the stock
    model: SinclairJackson's dg0 ~ alpha^(-2/3) is infinite at alpha = 0, so
    its g0prime is evaluated at max(alpha, 1e-3) (as the stock
    SinclairJackson g0prime), not counted.

SourceFiles
    closureRadial.C
    closureRadialModels.C

\*---------------------------------------------------------------------------*/

#ifndef closureRadial_H
#define closureRadial_H

#include "radialModel.H"
#include "closureFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

/*---------------------------------------------------------------------------*\
                        Class closureRadial Declaration
\*---------------------------------------------------------------------------*/

template<class Model>
class closureRadial
:
    public radialModel
{
    // Private data

        //- Values of alpha brought into the closure's range
        denseFoamModels::closureLimiter limiter_;


    // Private Member Functions

        //- Evaluate fn(alpha, alphaMax) per cell, alpha >= alphaMin
        template<class Fn>
        tmp<volScalarField> evaluate
        (
            const word& name,
            Fn fn,
            const volScalarField& alpha,
            const scalar alphaMax,
            const scalar alphaMin
        ) const;


public:

    //- The dictionary word of this model: "denseBed::" + Model::name
    static const word typeName;

    //- Runtime type information (the registered name)
    virtual const word& type() const
    {
        return typeName;
    }


    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        closureRadial(const dictionary& dict);


    //- Destructor
    virtual ~closureRadial() = default;


    // Member Functions

        //- Radial distribution function g0(alpha; alphaMax) [-]
        virtual tmp<volScalarField> g0
        (
            const volScalarField& alpha,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const;

        //- Derivative dg0/dalpha [-]
        virtual tmp<volScalarField> g0prime
        (
            const volScalarField& alpha,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "closureRadial.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
