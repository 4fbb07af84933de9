/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "smoothingModel.H"
#include "selectModel.H"

Foam::autoPtr<Foam::lsfb::smoothingModel> Foam::lsfb::smoothingModel::New
(
    const dictionary& dict
)
{
    return selectModel
    (
        *dictionaryConstructorTablePtr_, dict, "smoothing", "voidFraction/smoothing"
    )(dict);
}
