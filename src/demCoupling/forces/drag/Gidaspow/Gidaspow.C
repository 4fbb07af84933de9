/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "Gidaspow.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{
    defineTypeNameAndDebug(Gidaspow, 0);
    addToRunTimeSelectionTable(dragModel, Gidaspow, dictionary);
}
}
}


Foam::lsfb::dragModels::Gidaspow::Gidaspow(const dictionary& dict)
:
    dragModel(dict),
    form_(form::textbook)
{
    if (!dict.found("form"))
    {
        FatalIOErrorInFunction(dict)
            << "Gidaspow drag needs the entry 'form' (textbook | paper):"
            << " textbook = Gidaspow (1994), beta = B V_p/(1-eps);"
            << " paper = the form behind Ferreira et al.'s results,"
            << " beta = B V_p/((1-eps) eps)" << exit(FatalIOError);
    }
    const word f(dict.get<word>("form"));
    if (f == "textbook")
    {
        form_ = form::textbook;
    }
    else if (f == "paper")
    {
        form_ = form::paper;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Unknown Gidaspow form " << f << nl
            << "Valid form entries are: (textbook paper)"
            << exit(FatalIOError);
    }
}



Foam::scalar Foam::lsfb::dragModels::Gidaspow::beta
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
    const scalar Vp = constant::mathematical::pi*d*d*d/6;

    // The paper's form is the textbook one over eps (both branches)
    const scalar scale = (form_ == form::paper) ? 1/eps : 1;

    if (eps < 0.8)
    {
        // B/phi: the per-particle coefficient without the 0/0 at phi = 0
        const scalar Bbyphi = 150*phi*mu/(eps*d*d) + 1.75*rho*magUr/d;
        return scale*Bbyphi*Vp;
    }

    const scalar CdUr =
        CdSchillerNaumannTimesUr(eps, Re, d, magUr, rho, mu);
    return scale*0.75*CdUr*eps*rho*Foam::pow(eps, -2.65)/d*Vp;
}


void Foam::lsfb::dragModels::Gidaspow::writeCoeffs(Ostream& os) const
{
    os  << (form_ == form::paper
            ? "form paper: beta = B Vp/((1-eps) eps)"
            : "form textbook: beta = B Vp/(1-eps)")
        << "; eps<0.8: B = 150 (1-eps)^2 mu/(eps d^2)"
        << " + 1.75 (1-eps) rho |u-v|/d; eps>=0.8: B = 0.75 C_D eps (1-eps)"
        << " rho |u-v| eps^-2.65/d, C_D Schiller-Naumann (eqs. 21-23)";
}
