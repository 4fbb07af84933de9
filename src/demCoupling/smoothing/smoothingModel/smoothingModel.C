/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "smoothingModel.H"

namespace Foam
{
namespace lsfb
{
    defineTypeNameAndDebug(smoothingModel, 0);
    defineRunTimeSelectionTable(smoothingModel, dictionary);
}
}


Foam::lsfb::smoothingModel::smoothingModel(const dictionary& dict)
:
    dict_(dict)
{}
