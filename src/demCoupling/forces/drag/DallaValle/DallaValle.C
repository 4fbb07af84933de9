/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "DallaValle.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{
    defineTypeNameAndDebug(DallaValle, 0);
    addToRunTimeSelectionTable(dragModel, DallaValle, dictionary);
}
}
}


Foam::lsfb::dragModels::DallaValle::DallaValle(const dictionary& dict)
:
    dragModel(dict)
{}



Foam::scalar Foam::lsfb::dragModels::DallaValle::beta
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
    return 0.5*CdDallaValleTimesUr(1, d, magUr, rho, mu)*area*rho;
}


void Foam::lsfb::dragModels::DallaValle::writeCoeffs(Ostream& os) const
{
    os  << "beta = 0.5 C_D0 (pi d^2/4) rho |u-v|,"
        << " C_D0 = (0.63 + 4.8/sqrt(Re))^2, Re = rho |u-v| d/mu (eq. 26)";
}
