/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Description
    The run-time selection shared by every model family of libdemCoupling
    (drag, lift, void fraction, smoothing): read the entry 'model' of dict
    and return its constructor from the family's table, or stop with a
    FatalIOError naming the dictionary, the entry and the sorted valid names.

Usage
    return Foam::lsfb::selectModel
    (
        *dictionaryConstructorTablePtr_, dict, "drag", "forces/drag"
    )(dict);

\*---------------------------------------------------------------------------*/

#ifndef lsfbSelectModel_H
#define lsfbSelectModel_H

#include "dictionary.H"
#include "error.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace lsfb
{

//- The constructor of the model named by dict's 'model' entry.
//  family: words for the messages ("drag", "void fraction");
//  where: the dictionary's place in its file ("forces/drag")
template<class ConstructorTable>
typename ConstructorTable::mapped_type selectModel
(
    const ConstructorTable& table,
    const dictionary& dict,
    const char* family,
    const char* where
)
{
    if (!dict.found("model"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'model' in " << where << nl
            << "Valid " << family << " models are:" << nl
            << table.sortedToc()
            << exit(FatalIOError);
    }

    const word modelType(dict.get<word>("model"));

    auto cstrIter = table.cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << family << " model " << modelType
            << " (entry 'model')" << nl << nl
            << "Valid " << family << " models are:" << nl
            << table.sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter();
}

} // End namespace lsfb
} // End namespace Foam

#endif

// ************************************************************************* //
