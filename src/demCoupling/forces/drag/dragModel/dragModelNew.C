/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "dragModel.H"

Foam::autoPtr<Foam::lsfb::dragModel> Foam::lsfb::dragModel::New
(
    const dictionary& dict
)
{
    if (!dict.found("model"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'model' in forces/drag" << nl
            << "Valid drag models are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word modelType(dict.get<word>("model"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown drag model " << modelType << " (entry 'model')"
            << nl << nl
            << "Valid drag models are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict);
}
