/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "liftModel.H"

Foam::autoPtr<Foam::lsfb::liftModel> Foam::lsfb::liftModel::New
(
    const dictionary& dict
)
{
    if (!dict.found("model"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'model' in forces/lift" << nl
            << "Valid lift models are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word modelType(dict.get<word>("model"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown lift model " << modelType << " (entry 'model')"
            << nl << nl
            << "Valid lift models are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict);
}
