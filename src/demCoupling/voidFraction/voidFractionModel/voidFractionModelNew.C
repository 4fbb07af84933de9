/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "voidFractionModel.H"

Foam::autoPtr<Foam::lsfb::voidFractionModel> Foam::lsfb::voidFractionModel::New
(
    const dictionary& dict
)
{
    if (!dict.found("model"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'model' in voidFraction" << nl
            << "Valid void fraction models are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word modelType(dict.get<word>("model"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown void fraction model " << modelType << " (entry 'model')"
            << nl << nl
            << "Valid void fraction models are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict);
}
