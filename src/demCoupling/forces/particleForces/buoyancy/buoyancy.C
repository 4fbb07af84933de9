/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "buoyancy.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lsfb
{
namespace particleForces
{
    defineTypeNameAndDebug(buoyancy, 0);
    addToRunTimeSelectionTable(particleForce, buoyancy, dictionary);
}
}
}


Foam::lsfb::particleForces::buoyancy::buoyancy(const dictionary& dict)
:
    particleForce(dict)
{}


Foam::lsfb::forceSuSp Foam::lsfb::particleForces::buoyancy::calc
(
    const particleState& p,
    const fluidData& fluid
) const
{
    return forceSuSp(-p.Vp*fluid.rho*fluid.g, 0);
}


void Foam::lsfb::particleForces::buoyancy::writeCoeffs(Ostream& os) const
{
    os  << "f = -Vp rho g (eq. 18)";
}
