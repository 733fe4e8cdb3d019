/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
-------------------------------------------------------------------------------
Class
    Foam::kineticTheoryModels::viscosityModels::Nieuwland

Description
    twoPhaseEulerFoam kineticTheory viscosityModel "denseBed::Nieuwland": the
    solids shear viscosity of the thesis (Nieuwland/Kuipers KTGF;
    denseBed::closures::kineticTheory::solidsShearViscosity, Viscosity.h,
    Chapman-Cowling factor c_mu = 1.016 on the kinetic part)
    \verbatim
        mu_s = c_mu (5/96) pi rho d sqrt(theta/pi) [1 + (4/5)(1 + e) alpha g0]^2
               /(((1 + e)/2) g0)
             + (4/5) alpha^2 rho d g0 (1 + e) sqrt(theta/pi)            [Pa s]
    \endverbatim
    in the closures' mixture-volume convention. kineticTheoryModel applies
    rho*nut as that same mixture-volume viscosity (the stock Gidaspow nu has
    the alpha^2 collisional part), so nu = mu_s/rho [m^2/s].

    The bulk viscosity lambda = (4/3) alpha^2 d g0 (1 + e) sqrt(Theta/pi) is
    fixed inside v1912's kineticTheoryModel; it equals the closure's
    solidsBulkViscosity/rho (checked by the test suite).

SourceFiles
    NieuwlandViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef NieuwlandViscosity_H
#define NieuwlandViscosity_H

#include "viscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                          Class Nieuwland Declaration
\*---------------------------------------------------------------------------*/

class Nieuwland
:
    public viscosityModel
{
public:

    //- Runtime type information
    TypeName("denseBed::Nieuwland");


    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        Nieuwland(const dictionary& dict);


    //- Destructor
    virtual ~Nieuwland() = default;


    // Member Functions

        //- Kinematic solids shear viscosity mu_s/rho [m^2/s]
        tmp<volScalarField> nu
        (
            const volScalarField& alpha1,
            const volScalarField& Theta,
            const volScalarField& g0,
            const volScalarField& rho1,
            const volScalarField& da,
            const dimensionedScalar& e
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
