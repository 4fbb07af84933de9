/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "DiFelice.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{
    defineTypeNameAndDebug(DiFelice, 0);
    addToRunTimeSelectionTable(dragModel, DiFelice, dictionary);
}
}
}


Foam::lsfb::dragModels::DiFelice::DiFelice(const dictionary& dict)
:
    dragModel(dict)
{}



Foam::scalar Foam::lsfb::dragModels::DiFelice::beta
(
    const scalar eps,
    const scalar Re,
    const scalar d,
    const scalar magUr,
    const scalar rho,
    const scalar mu
) const
{
    const scalar lRe = Foam::log10(max(Re, ReSmall));
    const scalar chi = 3.7 - 0.65*Foam::exp(-0.5*sqr(1.5 - lRe));
    const scalar area = 0.25*constant::mathematical::pi*d*d;

    return 0.5*CdDallaValleTimesUr(eps, d, magUr, rho, mu)*area*rho
        *Foam::pow(eps, 2 - chi);
}


void Foam::lsfb::dragModels::DiFelice::writeCoeffs(Ostream& os) const
{
    os  << "beta = 0.5 C_D0 (pi d^2/4) rho |u-v| eps^(2-chi),"
        << " chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2),"
        << " C_D0 = (0.63 + 4.8/sqrt(Re))^2 (eqs. 25-27)";
}
