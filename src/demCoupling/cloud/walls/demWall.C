/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "demWall.H"
#include "checkKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace lsfb
{
    defineTypeNameAndDebug(demWall, 0);
    defineRunTimeSelectionTable(demWall, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lsfb::demWall::demWall(const word& name)
:
    name_(name)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::lsfb::demWall> Foam::lsfb::demWall::New
(
    const word& name,
    const dictionary& dict,
    const boundBox& meshBounds,
    const fileName& casePath
)
{
    const word type(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name << ": unknown type " << type << nl
            << "Valid wall types are: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    autoPtr<demWall> w(cstrIter()(name, dict, meshBounds, casePath));
    wordList valid(w->keywords());
    valid.append(word("type"));
    valid.append(word("material"));
    checkKeywords(dict, valid);
    return w;
}


// ************************************************************************* //
