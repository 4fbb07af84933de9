/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "voidFractionModel.H"

namespace Foam
{
namespace lsfb
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}
}


Foam::lsfb::voidFractionModel::voidFractionModel(const dictionary& dict)
:
    dict_(dict)
{}
