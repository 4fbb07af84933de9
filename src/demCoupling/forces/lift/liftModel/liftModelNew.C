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
    // forces/lift, or another lift under a key ending in 'Lift'
    const std::string where("forces/" + dict.dictName());
    return selectModel
    (
        *dictionaryConstructorTablePtr_, dict, "lift", where.c_str()
    )(dict);
}
