/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "particleForce.H"

namespace Foam
{
namespace lsfb
{
    defineTypeNameAndDebug(particleForce, 0);
    defineRunTimeSelectionTable(particleForce, dictionary);
}
}


Foam::lsfb::particleForce::particleForce(const dictionary& dict)
:
    dict_(dict)
{}


void Foam::lsfb::particleForce::writeCoeffs(Ostream& os) const
{
    os  << "(no coefficients)";
}
