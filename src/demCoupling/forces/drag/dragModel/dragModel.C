/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "dragModel.H"

namespace Foam
{
namespace lsfb
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}
}


Foam::lsfb::dragModel::dragModel(const dictionary& dict)
:
    particleForce(dict)
{}


Foam::word Foam::lsfb::dragModel::modelName() const
{
    return "drag(" + type() + ")";
}


Foam::lsfb::forceSuSp Foam::lsfb::dragModel::calc
(
    const particleState& p,
    const fluidData& fluid
) const
{
    return forceSuSp
    (
        Zero,
        beta(p.eps, p.Re, p.d, p.magUr, fluid.rho, fluid.mu)
    );
}


Foam::scalar Foam::lsfb::dragModel::CdDallaValleTimesUr
(
    const scalar eps,
    const scalar d,
    const scalar magUr,
    const scalar rho,
    const scalar mu
)
{
    // C_D0 = (0.63 + 4.8/sqrt(Re))^2, Re = eps rho |ur| d/mu, so
    // C_D0 |ur| = (0.63 sqrt|ur| + 4.8 sqrt(|ur|/Re))^2
    const scalar a = 0.63*Foam::sqrt(magUr) + 4.8*Foam::sqrt(mu/(eps*rho*d));
    return a*a;
}


Foam::scalar Foam::lsfb::dragModel::CdSchillerNaumannTimesUr
(
    const scalar eps,
    const scalar Re,
    const scalar d,
    const scalar magUr,
    const scalar rho,
    const scalar mu
)
{
    if (Re < 1000)
    {
        // 24/Re |ur| = 24 mu/(eps rho d)
        return 24*mu/(eps*rho*d)*(1 + 0.15*Foam::pow(Re, 0.687));
    }
    return 0.44*magUr;
}
