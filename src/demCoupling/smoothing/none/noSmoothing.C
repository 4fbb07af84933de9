/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "noSmoothing.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lsfb
{
namespace smoothingModels
{
    defineTypeNameAndDebug(noSmoothing, 0);
    addToRunTimeSelectionTable(smoothingModel, noSmoothing, dictionary);
}
}
}


Foam::lsfb::smoothingModels::noSmoothing::noSmoothing(const dictionary& dict)
:
    smoothingModel(dict)
{}


void Foam::lsfb::smoothingModels::noSmoothing::smooth(volScalarField& eps)
const
{
    eps.correctBoundaryConditions();
}


void Foam::lsfb::smoothingModels::noSmoothing::writeCoeffs(Ostream& os) const
{
    os  << "none";
}
