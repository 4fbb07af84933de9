/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "SaffmanMei.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lsfb
{
namespace liftModels
{
    defineTypeNameAndDebug(SaffmanMei, 0);
    addToRunTimeSelectionTable(liftModel, SaffmanMei, dictionary);
}
}
}


Foam::lsfb::liftModels::SaffmanMei::SaffmanMei(const dictionary& dict)
:
    liftModel(dict)
{}


Foam::scalar Foam::lsfb::liftModels::SaffmanMei::Cs
(
    const scalar alpha,
    const scalar Re
)
{
    if (Re <= 40)
    {
        const scalar sa = 0.3314*Foam::sqrt(alpha);
        return (1 - sa)*Foam::exp(-0.1*Re) + sa;
    }
    return 0.0524*Foam::sqrt(alpha*Re);
}


Foam::vector Foam::lsfb::liftModels::SaffmanMei::force
(
    const vector& ur,
    const vector& w,
    const scalar Re,
    const scalar d,
    const scalar rho,
    const scalar mu
)
{
    const scalar magW = mag(w);
    const scalar magUr = mag(ur);

    if (magW < VSMALL || magUr < VSMALL)
    {
        return Zero;
    }

    const scalar alpha = 0.5*d*magW/magUr;

    return
        saffmanConstant*Cs(alpha, Re)*d*d*Foam::sqrt(mu*rho)
       /Foam::sqrt(magW)*(ur ^ w);
}


Foam::lsfb::forceSuSp Foam::lsfb::liftModels::SaffmanMei::calc
(
    const particleState& p,
    const fluidData& fluid
) const
{
    const vector& w = p.vorticity;

    return forceSuSp(force(p.Ur, w, p.Re, p.d, fluid.rho, fluid.mu), 0);
}


void Foam::lsfb::liftModels::SaffmanMei::writeCoeffs(Ostream& os) const
{
    os  << "f = " << saffmanConstant << " C_s d^2 sqrt(mu rho) |w|^-0.5"
        << " ((u-v) x w), w = curl u, alpha = d|w|/(2|u-v|), C_s Mei (1992)"
        << " (eqs. 31-34; constant 1.615 = 6.46/4, Saffman 1965)";
}
