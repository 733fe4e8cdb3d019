/*---------------------------------------------------------------------------*\
    denseBed: libdenseFoamModels
-------------------------------------------------------------------------------
Description
    Registers closureDrag<L> in twoPhaseEulerFoam's dragModel table for every
    law L of denseBed::closures::drag::AllDragLaws, under "denseBed::" +
    L::name. The type list is iterated: a law added to DragLaws.h is
    selectable here after a rebuild, with no edit to this file.

    This does by template what addNamedToRunTimeSelectionTable does by macro
    (addToRunTimeSelectionTable.H): one object of the table's nested class
    adddictionaryConstructorToTable<closureDrag<L>>, constructed in place
    with the lookup word (the class is explicit and non-copyable).

\*---------------------------------------------------------------------------*/

#include "closureDrag.H"

#include <tuple>

#include "denseBed/closures/drag/DragLaws.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

template<class LawList>
struct closureDragRegistrar;

template<class... Laws>
struct closureDragRegistrar
<
    ::denseBed::closures::drag::DragLawList<Laws...>
>
{
    std::tuple
    <
        dragModel::adddictionaryConstructorToTable<closureDrag<Laws>>...
    > entries;

    closureDragRegistrar()
    :
        entries(word(word("denseBed::") + Laws::name)...)
    {}
};

// THE registration of every denseBed drag law
static const closureDragRegistrar
<
    ::denseBed::closures::drag::AllDragLaws
> addClosureDragModelsToDragModelTable_;

} // End namespace dragModels
} // End namespace Foam


// ************************************************************************* //
