/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "voidFractionModel.H"
#include "selectModel.H"

Foam::autoPtr<Foam::lsfb::voidFractionModel> Foam::lsfb::voidFractionModel::New
(
    const dictionary& dict
)
{
    return selectModel
    (
        *dictionaryConstructorTablePtr_, dict, "void fraction", "voidFraction"
    )(dict);
}
