/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
-------------------------------------------------------------------------------
Namespace
    Foam::denseFoamModels

Description
    What every denseBed wrapper shares: evaluate a closures kernel on every
    cell and every boundary face value of its argument fields, translate a
    denseBed::ClosureError into an OpenFOAM FatalError that names the model,
    the field location and the closure's own message, and count the values a
    wrapper had to bring into the closure's range (convention 6 of
    docs/foam-models.md: a limiter that fires is counted and logged; never
    clipped silently).

    The wrappers hold no correlation constants: they convert OpenFOAM's
    fields and conventions into the closure's state struct and back.

SourceFiles
    closureFields.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef denseFoamModels_closureFields_H
#define denseFoamModels_closureFields_H

#include "volFields.H"
#include "error.H"
#include "PstreamReduceOps.H"

#include "denseBed/closures/core/ClosureError.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace denseFoamModels
{

/*---------------------------------------------------------------------------*\
                       Class closureLimiter Declaration
\*---------------------------------------------------------------------------*/

//- Counts the values one model brought into its closure's range.
//  The first time it fires it warns (with the reason); the destructor
//  reports the total, so the log says how often it fired in the run.
class closureLimiter
{
    // Private data

        //- Model name, e.g. "denseBed::MaAhmadi"
        word model_;

        //- What is limited, e.g. "alpha >= alphaMax: evaluated at 0.999 alphaMax"
        string reason_;

        //- Values limited so far (all processors)
        mutable label total_;


public:

    // Constructors

        closureLimiter(const word& model, const string& reason)
        :
            model_(model),
            reason_(reason),
            total_(0)
        {}

        closureLimiter(const closureLimiter&) = delete;
        void operator=(const closureLimiter&) = delete;


    //- Destructor: the total in the log
    ~closureLimiter()
    {
        if (total_ > 0)
        {
            Info<< model_ << ": " << reason_.c_str() << ": " << total_
                << " values limited in all" << endl;
        }
    }


    // Member Functions

        //- Add the count of one evaluation (collective: call on every rank)
        void add(label n) const
        {
            reduce(n, sumOp<label>());
            if (n > 0 && total_ == 0)
            {
                WarningInFunction
                    << model_ << ": " << reason_.c_str() << " for " << n
                    << " values (reported once; the total is printed at"
                    << " the end of the run)" << endl;
            }
            total_ += n;
        }

        //- Values limited so far
        label total() const
        {
            return total_;
        }
};


// * * * * * * * * * * * * * * Global Functions * * * * * * * * * * * * * * //

//- Evaluate op(f0, fs...) for every cell and every boundary face value
//  of the argument fields, into a calculated field of dimensions dims.
//  A ClosureError thrown by op becomes a FatalError naming the model and
//  the cell (or patch face).
template<class Op, class... Fields>
tmp<volScalarField> cellwise
(
    const word& model,
    const word& resultName,
    const dimensionSet& dims,
    const Op& op,
    const volScalarField& f0,
    const Fields&... fs
)
{
    tmp<volScalarField> tresult
    (
        volScalarField::New
        (
            IOobject::groupName(resultName, f0.group()),
            f0.mesh(),
            dims
        )
    );
    volScalarField& result = tresult.ref();

    label patchi = -1;
    label i = 0;
    try
    {
        scalarField& ri = result.primitiveFieldRef();
        for (i = 0; i < ri.size(); ++i)
        {
            ri[i] = op(f0[i], fs[i]...);
        }

        volScalarField::Boundary& rb = result.boundaryFieldRef();
        for (patchi = 0; patchi < rb.size(); ++patchi)
        {
            fvPatchScalarField& rp = rb[patchi];
            const fvPatchScalarField& p0 = f0.boundaryField()[patchi];
            for (i = 0; i < rp.size(); ++i)
            {
                rp[i] = op(p0[i], fs.boundaryField()[patchi][i]...);
            }
        }
    }
    catch (const ::denseBed::ClosureError& err)
    {
        FatalErrorInFunction
            << model << ": the closure rejected the state at "
            << (patchi < 0 ? "cell " : "face ") << i;
        if (patchi >= 0)
        {
            FatalError
                << " of patch " << f0.mesh().boundary()[patchi].name();
        }
        FatalError
            << nl << "    " << err.what() << exit(FatalError);
    }

    return tresult;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace denseFoamModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
