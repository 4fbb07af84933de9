/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "dragModel.H"
#include "selectModel.H"

Foam::autoPtr<Foam::lsfb::dragModel> Foam::lsfb::dragModel::New
(
    const dictionary& dict
)
{
    return selectModel
    (
        *dictionaryConstructorTablePtr_, dict, "drag", "forces/drag"
    )(dict);
}
