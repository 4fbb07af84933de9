/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "implicitDiffusion.H"
#include "addToRunTimeSelectionTable.H"
#include "fvm.H"
#include "fvc.H"
#include "zeroGradientFvPatchFields.H"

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
    smoothEqn.solve(eps.mesh().solver("voidFraction"));
}


void Foam::lsfb::smoothingModels::implicitDiffusion::smooth
(
    volVectorField& f
) const
{
    if (L_ <= 0)
    {
        return;
    }

    // Solve on a copy with zero-gradient patches (f itself may have fixed
    // patches), then copy the internal values back
    volVectorField fs
    (
        IOobject
        (
            "smoothSource",
            f.mesh().time().timeName(),
            f.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        f.mesh(),
        dimensioned<vector>("zero", f.dimensions(), Zero),
        zeroGradientFvPatchVectorField::typeName
    );
    fs.primitiveFieldRef() = f.primitiveField();
    fs.correctBoundaryConditions();

    const volVectorField source("smoothSourceRaw", fs);
    const dimensionedScalar L2("L2", dimArea, sqr(L_));

    fvVectorMatrix smoothEqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, scalar(1)), fs)
      - fvm::laplacian(L2, fs)
     ==
        source
    );
    smoothEqn.solve(f.mesh().solver("voidFraction"));

    f.primitiveFieldRef() = fs.primitiveField();
}


void Foam::lsfb::smoothingModels::implicitDiffusion::writeCoeffs
(
    Ostream& os
) const
{
    os  << "alpha - div(L^2 grad alpha) = eps (eq. 40), L = " << L_
        << " m, L^2 = " << sqr(L_) << " m2";
}
