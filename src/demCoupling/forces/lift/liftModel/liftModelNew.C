/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "liftModel.H"
#include "selectModel.H"

Foam::autoPtr<Foam::lsfb::liftModel> Foam::lsfb::liftModel::New
(
    const dictionary& dict
)
{
    return selectModel
    (
        *dictionaryConstructorTablePtr_, dict, "lift", "forces/lift"
    )(dict);
}
