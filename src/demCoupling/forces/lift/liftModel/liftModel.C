/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "liftModel.H"

namespace Foam
{
namespace lsfb
{
    defineTypeNameAndDebug(liftModel, 0);
    defineRunTimeSelectionTable(liftModel, dictionary);
}
}


Foam::lsfb::liftModel::liftModel(const dictionary& dict)
:
    particleForce(dict)
{}


Foam::word Foam::lsfb::liftModel::modelName() const
{
    return "lift(" + type() + ")";
}
