/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "SchillerNaumann.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{
    defineTypeNameAndDebug(SchillerNaumann, 0);
    addToRunTimeSelectionTable(dragModel, SchillerNaumann, dictionary);
}
}
}


Foam::lsfb::dragModels::SchillerNaumann::SchillerNaumann(const dictionary& dict)
:
    dragModel(dict)
{}



Foam::scalar Foam::lsfb::dragModels::SchillerNaumann::beta
(
    const scalar,
    const scalar,
    const scalar d,
    const scalar magUr,
    const scalar rho,
    const scalar mu
) const
{
    const scalar area = 0.25*constant::mathematical::pi*d*d;
    const scalar Re = rho*magUr*d/mu;
    return 0.5*CdSchillerNaumannTimesUr(1, Re, d, magUr, rho, mu)*area*rho;
}


void Foam::lsfb::dragModels::SchillerNaumann::writeCoeffs(Ostream& os) const
{
    os  << "beta = 0.5 C_D (pi d^2/4) rho |u-v|, C_D = 24/Re (1 + 0.15"
        << " Re^0.687) (Re < 1000), 0.44 (Re >= 1000), Re = rho |u-v| d/mu"
        << " (eq. 22)";
}
