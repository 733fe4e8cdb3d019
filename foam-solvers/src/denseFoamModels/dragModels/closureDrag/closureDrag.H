/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
-------------------------------------------------------------------------------
Class
    Foam::dragModels::closureDrag

Description
    twoPhaseEulerFoam dragModel that evaluates the denseBed drag law Law
    (coupling/closures/include/denseBed/closures/drag/DragLaws.h) per cell.
    Every law of AllDragLaws is registered as "denseBed::<Law::name>"
    (closureDragModels.C).

    Conversion (docs/foam-models.md): the closure gets the state
    \verbatim
        phi  = alpha_d                      (dispersed phase fraction)
        slip = |U_d - U_c|                  (pair.magUr())
        d    = d_d                          (dispersed diameterModel)
        rhoG = rho_c,  muG = rho_c*nu_c     (continuous phase thermo)
    \endverbatim
    and computes its own porosity-weighted Re = (1 - phi) rhoG slip d/muG and
    F. v1912's dragModel (dragModel.C) turns CdRe into
    \verbatim
        Ki = 0.75 CdRe rho_c nu_c/d^2,   K = max(alpha_d, residualAlpha_d) Ki
    \endverbatim
    so CdRe = 24 (1 - phi) F gives K = 18 mu_g eps_g eps_s F/d^2 = beta of
    the closure (DragState.h, Eq. 2.7) wherever alpha_d >= residualAlpha_d.

    phi outside [0, 1 - residualAlpha_c] is brought to the nearest bound
    before the closure is called; such values are counted and logged
    (closureLimiter), never clipped silently.

Usage
    \verbatim
    // controlDict
    libs ("libdenseFoamModels.so");

    // phaseProperties
    drag
    (
        (particles in air)
        {
            type            denseBed::ErgunWenYu;
            swarmCorrection { type none; }
        }
    );
    \endverbatim

SourceFiles
    closureDrag.C
    closureDragModels.C

\*---------------------------------------------------------------------------*/

#ifndef closureDrag_H
#define closureDrag_H

#include "dragModel.H"
#include "closureFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                         Class closureDrag Declaration
\*---------------------------------------------------------------------------*/

template<class Law>
class closureDrag
:
    public dragModel
{
    // Private data

        //- Values of alpha_d brought into the closure's range
        denseFoamModels::closureLimiter limiter_;


public:

    //- The dictionary word of this model: "denseBed::" + Law::name
    static const word typeName;

    //- Runtime type information (the registered name)
    virtual const word& type() const
    {
        return typeName;
    }


    // Constructors

        //- Construct from a dictionary and a phase pair
        closureDrag
        (
            const dictionary& dict,
            const phasePair& pair,
            const bool registerObject
        );


    //- Destructor
    virtual ~closureDrag() = default;


    // Member Functions

        //- Drag coefficient CdRe = 24 (1 - alpha_d) F(closure)
        virtual tmp<volScalarField> CdRe() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "closureDrag.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
