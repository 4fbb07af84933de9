/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "Magnus.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace lsfb
{
namespace liftModels
{
    defineTypeNameAndDebug(Magnus, 0);
    addToRunTimeSelectionTable(liftModel, Magnus, dictionary);
}
}
}


Foam::lsfb::liftModels::Magnus::Magnus(const dictionary& dict)
:
    liftModel(dict),
    CL_(dict.getOrDefault<scalar>("CL", 1))
{}


Foam::lsfb::forceSuSp Foam::lsfb::liftModels::Magnus::calc
(
    const particleState& p,
    const fluidData& fluid
) const
{
    const vector& w = p.vorticity;
    const vector W = 0.5*w - p.omega;

    return forceSuSp
    (
        CL_*constant::mathematical::pi/8*p.d*p.d*p.d*fluid.rho*(W ^ p.Ur),
        0
    );
}


void Foam::lsfb::liftModels::Magnus::writeCoeffs(Ostream& os) const
{
    os  << "f = CL (pi/8) d^3 rho ((curl(u)/2 - omega_p) x (u-v)), CL = "
        << CL_;
}
