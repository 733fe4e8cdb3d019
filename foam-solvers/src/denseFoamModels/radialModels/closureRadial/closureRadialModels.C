/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
-------------------------------------------------------------------------------
Description
    Registers closureRadial<M> in twoPhaseEulerFoam's kineticTheory
    radialModel table for every model M of
    denseBed::closures::kineticTheory::AllRadialDistributions, under
    "denseBed::" + M::name (the same registrar pack as closureDragModels.C).

\*---------------------------------------------------------------------------*/

#include "closureRadial.H"

#include <tuple>

#include "denseBed/closures/kineticTheory/RadialDistributions.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

template<class ModelList>
struct closureRadialRegistrar;

template<class... Models>
struct closureRadialRegistrar
<
    ::denseBed::closures::kineticTheory::RadialDistributionList<Models...>
>
{
    std::tuple
    <
        radialModel::adddictionaryConstructorToTable<closureRadial<Models>>...
    > entries;

    closureRadialRegistrar()
    :
        entries(word(word("denseBed::") + Models::name)...)
    {}
};

// THE registration of every denseBed radial distribution function
static const closureRadialRegistrar
<
    ::denseBed::closures::kineticTheory::AllRadialDistributions
> addClosureRadialModelsToRadialModelTable_;

} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam


// ************************************************************************* //
