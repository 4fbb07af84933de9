/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "insertionRegion.H"
#include "checkKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace lsfb
{
    defineTypeNameAndDebug(insertionRegion, 0);
    defineRunTimeSelectionTable(insertionRegion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::lsfb::insertionRegion> Foam::lsfb::insertionRegion::New
(
    const dictionary& dict,
    const boundBox& bb
)
{
    const word type(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown region type " << type << nl
            << "Valid region types are: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    autoPtr<insertionRegion> r(cstrIter()(dict, bb));
    wordList valid(r->keywords());
    valid.append(word("type"));
    checkKeywords(dict, valid);

    const boundBox ext(r->extent());
    const scalar tol = 1e-9*mag(bb.span());
    const point& lo = ext.min();
    const point& hi = ext.max();
    if
    (
        lo.x() < bb.min().x() - tol || lo.y() < bb.min().y() - tol
     || lo.z() < bb.min().z() - tol || hi.x() > bb.max().x() + tol
     || hi.y() > bb.max().y() + tol || hi.z() > bb.max().z() + tol
    )
    {
        FatalIOErrorInFunction(dict)
            << "The insertion region (" << type << ", extent " << lo
            << " to " << hi << ") is not inside the mesh (bounds "
            << bb.min() << " to " << bb.max() << "): its particles would"
            << " have no fluid cell" << exit(FatalIOError);
    }
    return r;
}


// ************************************************************************* //
