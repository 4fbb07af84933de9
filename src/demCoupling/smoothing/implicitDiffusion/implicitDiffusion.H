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
            // optional: planes the smoothing does not cross (L = 0 on the
            // mesh faces lying on them), e.g. the particle-only floating
            // wall, so that no particle volume is spread into the calming
            // zone where no particle can be; default none
            barriers
            {
                floating { point (0 0 0.1); normal (0 0 1); }
            }
        }

    A barrier only acts where mesh faces lie on it (the floating wall on a
    layer of cell faces, as in the paper's mesh); the log gives the number
    of faces found.

SourceFiles
    implicitDiffusion.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_smoothingModels_implicitDiffusion_H
#define lsfb_smoothingModels_implicitDiffusion_H

#include "smoothingModel.H"
#include "surfaceFields.H"
#include "Pair.H"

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

    //- The barrier planes (point, unit normal)
    List<Pair<vector>> barriers_;

    //- L^2 on the faces (zero on the barriers), built on first use
    mutable autoPtr<surfaceScalarField> L2fPtr_;

    //- Internal faces on the barriers
    mutable labelList barrierFaces_;

    //- L^2 on the faces
    const surfaceScalarField& L2f(const fvMesh& mesh) const;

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

    //- Internal faces on the barrier planes
    virtual const labelList& barrierFaces(const fvMesh& mesh) const
    {
        L2f(mesh);
        return barrierFaces_;
    }

    virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace smoothingModels
} // End namespace lsfb
} // End namespace Foam

#endif
