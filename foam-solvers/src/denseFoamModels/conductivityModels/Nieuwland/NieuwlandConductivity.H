/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
-------------------------------------------------------------------------------
Class
    Foam::kineticTheoryModels::conductivityModels::Nieuwland

Description
    twoPhaseEulerFoam kineticTheory conductivityModel "denseBed::Nieuwland":
    the granular conductivity of the thesis (Nieuwland/Kuipers KTGF;
    denseBed::closures::kineticTheory::granularConductivity, Conductivity.h,
    Chapman-Cowling factor c_kappa = 1.02513 on the kinetic part)
    \verbatim
        kappa_s = c_kappa (75/384) pi rho d sqrt(theta/pi)
                  [1 + (6/5)(1 + e) alpha g0]^2/(((1 + e)/2) g0)
                + 2 alpha^2 rho d g0 (1 + e) sqrt(theta/pi)          [kg/m/s]
    \endverbatim
    in the closures' mixture-volume convention (q = -kappa grad(theta)).
    kineticTheoryModel solves 1.5 ddt(alpha rho Theta) + ... -
    laplacian(kappa, Theta), i.e. the same convention and units (the stock
    Gidaspow kappa has rho and the alpha^2 collisional part), so kappa is
    passed through unchanged.

SourceFiles
    NieuwlandConductivity.C

\*---------------------------------------------------------------------------*/

#ifndef NieuwlandConductivity_H
#define NieuwlandConductivity_H

#include "conductivityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{

/*---------------------------------------------------------------------------*\
                          Class Nieuwland Declaration
\*---------------------------------------------------------------------------*/

class Nieuwland
:
    public conductivityModel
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

        //- Granular conductivity kappa_s [kg/m/s]
        tmp<volScalarField> kappa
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

} // End namespace conductivityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
