/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "smoothingModel.H"

Foam::autoPtr<Foam::lsfb::smoothingModel> Foam::lsfb::smoothingModel::New
(
    const dictionary& dict
)
{
    if (!dict.found("model"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'model' in voidFraction/smoothing" << nl
            << "Valid smoothing models are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word modelType(dict.get<word>("model"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown smoothing model " << modelType << " (entry 'model')"
            << nl << nl
            << "Valid smoothing models are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict);
}
