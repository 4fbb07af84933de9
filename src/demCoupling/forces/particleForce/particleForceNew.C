/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "particleForce.H"

Foam::autoPtr<Foam::lsfb::particleForce> Foam::lsfb::particleForce::New
(
    const word& forceType,
    const dictionary& dict
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(forceType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown force " << forceType << " in forces" << nl << nl
            << "Valid entries of forces are: drag, lift (and more lifts,"
            << " each under a name ending in Lift) and" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict);
}
