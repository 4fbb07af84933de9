/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "virtualMass.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lsfb
{
namespace particleForces
{
    defineTypeNameAndDebug(virtualMass, 0);
    addToRunTimeSelectionTable(particleForce, virtualMass, dictionary);
}
}
}


Foam::lsfb::particleForces::virtualMass::virtualMass(const dictionary& dict)
:
    particleForce(dict),
    Cvm_(dict.getOrDefault<scalar>("Cvm", 0.5))
{}


Foam::lsfb::forceSuSp Foam::lsfb::particleForces::virtualMass::calc
(
    const particleState& p,
    const fluidData& fluid
) const
{
    const vector& DUDt = fluidData::get(fluid.DUDt, "DU/Dt")[p.celli];
    const vector dvdt = (p.v - p.vOld)/fluid.deltaT;
    return forceSuSp(Cvm_*fluid.rho*p.Vp*(DUDt - dvdt), 0);
}


void Foam::lsfb::particleForces::virtualMass::writeCoeffs(Ostream& os) const
{
    os  << "f = Cvm rho Vp (Du/Dt - dv/dt), Cvm = " << Cvm_;
}
