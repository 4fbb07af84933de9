/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::smoothingModels::implicitDiffusion

Description
    Finite-volume form of the paper's smoothed L2 projection (eq. 40):

        alpha - div(L^2 grad alpha) = eps_f

    solved implicitly for alpha on the cells, zero normal gradient on every
    patch (the volume integral of eps_f is conserved).  The solver settings
    come from fvSolution/solvers/voidFraction and the Laplacian scheme from
    fvSchemes (laplacianSchemes, e.g. default Gauss linear corrected).

    The particle -> fluid momentum source is smoothed with the same
    operator (couplingProperties/voidFraction/smoothSources, default yes;
    same solver settings, fvSolution/solvers/voidFraction): the fluid sees
    the particle volume and the particle forces spread alike, which keeps
    eps + (solid fraction) = 1 where the pressure gradient acts.  Without
    it the bed's pressure drop falls short by about L/H (H the bed height),
    because the smoothed eps exceeds 1 - solid fraction inside the bed's
    top and bottom layers.

        smoothing
        {
            model   implicitDiffusion;
            length  5.33e-3;    // L [m], required; the paper: 2 d_p
        }

SourceFiles
    implicitDiffusion.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_smoothingModels_implicitDiffusion_H
#define lsfb_smoothingModels_implicitDiffusion_H

#include "smoothingModel.H"

namespace Foam
{
namespace lsfb
{
namespace smoothingModels
{

class implicitDiffusion
:
    public smoothingModel
{
    //- Smoothing length L [m]
    scalar L_;

public:

    //- Runtime type information
    TypeName("implicitDiffusion");

    explicit implicitDiffusion(const dictionary& dict);

    virtual ~implicitDiffusion() = default;

    virtual void smooth(volScalarField& eps) const;

    virtual void smooth(volVectorField& f) const;

    virtual bool active() const
    {
        return L_ > 0;
    }

    virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace smoothingModels
} // End namespace lsfb
} // End namespace Foam

#endif
