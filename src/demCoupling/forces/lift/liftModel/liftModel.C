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
    particleForce(dict),
    entryName_(dict.dictName()),
    reactionFactor_(dict.getOrDefault<scalar>("reactionFactor", 1))
{
    if (!(reactionFactor_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "reactionFactor " << reactionFactor_ << " must be >= 0"
            << " (1: the fluid takes the lift's reaction, Newton's third law)"
            << exit(FatalIOError);
    }
}


Foam::word Foam::lsfb::liftModel::modelName() const
{
    return entryName_ + "(" + type() + ")";
}
