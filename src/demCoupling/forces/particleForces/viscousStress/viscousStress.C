/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "viscousStress.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lsfb
{
namespace particleForces
{
    defineTypeNameAndDebug(viscousStress, 0);
    addToRunTimeSelectionTable(particleForce, viscousStress, dictionary);
}
}
}


Foam::lsfb::particleForces::viscousStress::viscousStress(const dictionary& dict)
:
    particleForce(dict)
{}


Foam::lsfb::forceSuSp Foam::lsfb::particleForces::viscousStress::calc
(
    const particleState& p,
    const fluidData& fluid
) const
{
    const vector& divTau =
        fluidData::get(fluid.divTau, "div(tau)")[p.celli];
    return forceSuSp(p.Vp*fluid.rho*divTau, 0);
}


void Foam::lsfb::particleForces::viscousStress::writeCoeffs
(
    Ostream& os
) const
{
    os  << "f = Vp div(tau) (eq. 19)";
}
