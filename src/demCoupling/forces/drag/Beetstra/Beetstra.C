/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "Beetstra.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{
    defineTypeNameAndDebug(Beetstra, 0);
    addToRunTimeSelectionTable(dragModel, Beetstra, dictionary);
}
}
}


Foam::lsfb::dragModels::Beetstra::Beetstra(const dictionary& dict)
:
    dragModel(dict)
{}



Foam::scalar Foam::lsfb::dragModels::Beetstra::beta
(
    const scalar eps,
    const scalar Re,
    const scalar d,
    const scalar magUr,
    const scalar rho,
    const scalar mu
) const
{
    const scalar phi = 1 - eps;
    const scalar R = max(Re, ReSmall);
    const scalar eps2 = sqr(eps);

    const scalar F0 = 10*phi/eps2 + eps2*(1 + 1.5*Foam::sqrt(max(phi, 0)));
    const scalar F1 =
        0.413*R/(24*eps2)
       *(1/eps + 3*eps*phi + 8.4*Foam::pow(R, -0.343))
       /(1 + Foam::pow(10.0, 3*phi)*Foam::pow(R, -0.5*(1 + 4*phi)));

    // Beetstra et al. (2007) normalise the drag by the Stokes drag of the
    // superficial slip: F = f_d/(3 pi mu d eps |u - v|), so beta = 3 pi mu d eps F
    return 3*constant::mathematical::pi*mu*d*eps*(F0 + F1);
}


void Foam::lsfb::dragModels::Beetstra::writeCoeffs(Ostream& os) const
{
    os  << "beta = 3 pi mu d eps F, F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))"
        << " + 0.413 Re/(24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343)"
        << "/(1 + 10^(3 phi) Re^(-(1+4 phi)/2)), phi = 1 - eps (eqs. 29-30)";
}
