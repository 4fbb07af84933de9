/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "implicitDiffusion.H"
#include "addToRunTimeSelectionTable.H"
#include "fvm.H"
#include "fvc.H"

namespace Foam
{
namespace lsfb
{
namespace smoothingModels
{
    defineTypeNameAndDebug(implicitDiffusion, 0);
    addToRunTimeSelectionTable(smoothingModel, implicitDiffusion, dictionary);
}
}
}


Foam::lsfb::smoothingModels::implicitDiffusion::implicitDiffusion
(
    const dictionary& dict
)
:
    smoothingModel(dict),
    L_(0)
{
    if (!dict.readIfPresent("length", L_))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'length' (smoothing length L [m]; the paper"
            << " uses 2 d_p)" << exit(FatalIOError);
    }
    if (L_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'length' must be >= 0, got " << L_
            << exit(FatalIOError);
    }
}


void Foam::lsfb::smoothingModels::implicitDiffusion::smooth
(
    volScalarField& eps
) const
{
    eps.correctBoundaryConditions();
    if (L_ <= 0)
    {
        return;
    }

    const volScalarField source("epsRaw", eps);
    const dimensionedScalar L2("L2", dimArea, sqr(L_));

    fvScalarMatrix smoothEqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, scalar(1)), eps)
      - fvm::laplacian(L2, eps)
     ==
        source
    );
    smoothEqn.solve();
}


void Foam::lsfb::smoothingModels::implicitDiffusion::writeCoeffs
(
    Ostream& os
) const
{
    os  << "alpha - div(L^2 grad alpha) = eps (eq. 40), L = " << L_
        << " m, L^2 = " << sqr(L_) << " m2";
}
