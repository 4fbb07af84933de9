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

        voidFraction
        {
            model   PCM;        // no further entries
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
