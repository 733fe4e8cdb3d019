/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
-------------------------------------------------------------------------------
Class
    Foam::kineticTheoryModels::granularPressureModels::Nieuwland

Description
    twoPhaseEulerFoam kineticTheory granularPressureModel
    "denseBed::Nieuwland": the solids pressure of the thesis (Nieuwland/Kuipers
    KTGF; denseBed::closures::kineticTheory::solidsPressure, SolidsPressure.h)
    \verbatim
        P_s = [1 + 2(1 + e) alpha g0] alpha rho theta                     [Pa]
    \endverbatim
    kineticTheoryModel uses P_s = granularPressureCoeff*Theta, so
    granularPressureCoeff = P_s(theta = 1 m^2/s^2) [kg/m^3] (P_s is linear in
    theta and has the same form in both the mixture-volume and the
    per-solids-fraction conventions).

    granularPressureCoeffPrime = d(granularPressureCoeff)/dalpha along
    g0(alpha), from the closure alone:
    \verbatim
        dP/dalpha = dP/dalpha|_g0 + dP/dg0|_alpha g0prime
    \endverbatim
    dP/dg0|_alpha by a difference with g0 -> 2 g0 and dP/dalpha|_g0 by a
    three-point difference with step 0.01: both exact (to rounding) because
    P_s is linear in g0 and quadratic in alpha. The test suite checks this
    against the analytic derivative to 1e-12.

    Range: alpha < 0 (kineticTheoryModel passes the raw phase fraction to
    pPrime) is evaluated at 0; such values are counted and logged.

SourceFiles
    NieuwlandPressure.C

\*---------------------------------------------------------------------------*/

#ifndef NieuwlandPressure_H
#define NieuwlandPressure_H

#include "granularPressureModel.H"
#include "closureFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{

/*---------------------------------------------------------------------------*\
                          Class Nieuwland Declaration
\*---------------------------------------------------------------------------*/

class Nieuwland
:
    public granularPressureModel
{
    // Private data

        //- Values of alpha brought into the closure's range
        denseFoamModels::closureLimiter limiter_;


public:

    //- Runtime type information
    TypeName("denseBed::Nieuwland");


    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        Nieuwland(const dictionary& dict);


    //- Destructor
    virtual ~Nieuwland() = default;


    // Member Functions

        //- P_s/Theta [kg/m^3]
        tmp<volScalarField> granularPressureCoeff
        (
            const volScalarField& alpha1,
            const volScalarField& g0,
            const volScalarField& rho1,
            const dimensionedScalar& e
        ) const;

        //- d(P_s/Theta)/dalpha [kg/m^3]
        tmp<volScalarField> granularPressureCoeffPrime
        (
            const volScalarField& alpha1,
            const volScalarField& g0,
            const volScalarField& g0prime,
            const volScalarField& rho1,
            const dimensionedScalar& e
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularPressureModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
