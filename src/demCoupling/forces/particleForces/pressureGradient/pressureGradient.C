/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "pressureGradient.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lsfb
{
namespace particleForces
{
    defineTypeNameAndDebug(pressureGradient, 0);
    addToRunTimeSelectionTable(particleForce, pressureGradient, dictionary);
}
}
}


Foam::lsfb::particleForces::pressureGradient::pressureGradient(const dictionary& dict)
:
    particleForce(dict)
{}


Foam::lsfb::forceSuSp Foam::lsfb::particleForces::pressureGradient::calc
(
    const particleState& p,
    const fluidData& fluid
) const
{
    const vector& gradP = fluidData::get(fluid.gradP, "grad(p)")[p.celli];
    return forceSuSp(-p.Vp*fluid.rho*gradP, 0);
}


void Foam::lsfb::particleForces::pressureGradient::writeCoeffs
(
    Ostream& os
) const
{
    os  << "f = -Vp rho grad(p), p kinematic without hydrostatics (eq. 17)";
}
