/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::voidFractionModels::PCM

Description
    Particle centroid method (paper eq. 11): each particle's whole volume
    is given to the cell holding its centre,

        eps_f = 1 - sum_{i in cell} V_p,i / V_cell

    It can go below zero in cells smaller than a particle; smoothing
    (eq. 40) and/or bounding take care of that.

    Wall exclusion (optional, not in the paper): no particle centre comes
    closer to a wall than its radius r, so in a cell on a wall the centres
    sample only V_cell - A_wall r of the cell.  With

        eps_f = 1 - sum_{i in cell} V_p,i / (V_cell - A_wall r_i)

    a homogeneous suspension reads the same void fraction in the wall cells
    as inside (plain PCM reads 1 - (1 - eps)(1 - A_wall r/V_cell) there,
    e.g. 0.63 for a bulk 0.55 in 8.3 mm cells of 3.1 mm spheres: a coarse
    cell then spreads the particle-free layer of width r, whose flow the
    no-slip wall holds back in a real bed, into a fast channel r/w ~ 5x
    wider).  A_wall is the cell's face area on wall-type patches; the fluid
    sees the band as particle-filled, which puts ~A_wall r (1 - eps) of
    extra solid volume into the wall cells (not into the momentum source,
    which stays the sum of the particle forces).

        voidFraction
        {
            model         PCM;
            wallExclusion false;    // default; true: as above
        }

SourceFiles
    PCM.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_voidFractionModels_PCM_H
#define lsfb_voidFractionModels_PCM_H

#include "voidFractionModel.H"

namespace Foam
{
namespace lsfb
{
namespace voidFractionModels
{

class PCM
:
    public voidFractionModel
{
    //- Divide by the volume the centres can reach in wall cells
    const bool wallExclusion_;

    //- Face area of each cell on wall-type patches (built on first use)
    mutable autoPtr<scalarField> wallArea_;

public:

    //- Runtime type information
    TypeName("PCM");

    explicit PCM(const dictionary& dict);

    virtual ~PCM() = default;

    virtual void compute
    (
        const labelUList& cells,
        const UList<vector>& positions,
        const UList<scalar>& volumes,
        volScalarField& eps
    ) const;
};

} // End namespace voidFractionModels
} // End namespace lsfb
} // End namespace Foam

#endif
