/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/
/*
Class
    Foam::lsfb::foamDecomposition

Description
    The DEM's domain decomposition (dem::Decomposition) taken from OpenFOAM's
    mesh decomposition: a particle belongs to the rank whose sub-domain holds
    the cell of its centre, and ranks exchange particles over MPI (Pstream's
    point-to-point messages) with their neighbours only.

    Where the sub-domains are is told by a coarse map of bins (about one cell
    wide) over the whole mesh: each bin lists the ranks whose cells' bounding
    boxes overlap it, gathered once at start-up.  It answers "which ranks may
    lie within r of this point" (the ranks that need a ghost, and where a
    particle that has left may be) conservatively, and "is this point mine"
    at once for the bins that only this rank touches; in the bins shared with
    other ranks the point is located in the cells (a face walk from a cell of
    the bin, else polyMesh::findCell).

    Neighbour ranks: those with a cell within `reach` (the DEM's contact range
    plus skin) of one of this rank's, through the bins; the relation is
    symmetric.  Cost: the map holds one entry per bin and rank, about the
    number of cells (the whole mesh, on every rank).

SourceFiles
    foamDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_foamDecomposition_H
#define lsfb_foamDecomposition_H

#include "dem/System.hpp"
#include "polyMesh.H"
#include "labelList.H"
#include "labelVector.H"

namespace Foam
{
namespace lsfb
{

class foamDecomposition
:
    public dem::Decomposition
{
    // Private data

        const polyMesh& mesh_;
        int rank_;
        std::vector<int> neighbours_;

        //- Bin grid: origin, bin size, bins per direction
        point origin_;
        scalar h_;
        label nx_, ny_, nz_;

        //- CSR: the ranks whose cells overlap each bin
        labelList binStart_;
        labelList binRanks_;

        //- Per CSR entry: the box of that rank's cells within the bin (the
        //  union of their bounding boxes clipped to it), for the distance
        //  test of ranksNear
        List<boundBox> binBoxes_;

        //- How far an owned particle may lie outside its cell's box (one
        //  outside the polygonal wall, attached to the nearest cell) [m]
        scalar margin_;

        //- A local cell overlapping each bin (-1: none): start of the walk
        labelList binCell_;

        //- MPI tag of the exchanges
        int tag_;


    // Private Member Functions

        //- Bin of a point, -1 outside the grid
        label binOf(const point& p) const;

        //- Bin index range [lo, hi] per direction of a box
        void binRange(const boundBox& bb, labelVector& lo, labelVector& hi)
            const;

        //- The cell holding p by a face walk from cell c (-1: left through
        //  a boundary or processor face)
        label walk(const point& p, label c) const;


public:

    //- Build the bin map (collective).  reach: the largest distance at which
    //  a ghost is needed (2 r_max (1 + skin fraction)) [m]
    foamDecomposition(const polyMesh& mesh, const scalar reach);

    virtual ~foamDecomposition() = default;


    // dem::Decomposition

        virtual int rank() const { return rank_; }
        virtual const std::vector<int>& neighbours() const
        {
            return neighbours_;
        }
        virtual bool owns(const dem::Vec3& x) const;
        virtual void ranksNear
        (
            const dem::Vec3& x,
            double range,
            std::vector<int>& ranks
        ) const;
        virtual void exchange
        (
            const std::vector<std::vector<char>>& send,
            std::vector<std::vector<char>>& recv
        );
        virtual void exchangeKnownSizes
        (
            const std::vector<std::vector<char>>& send,
            std::vector<std::vector<char>>& recv
        );
        virtual double sum(double local);
        virtual double max(double local);


    // Access

        //- The largest distance of an owned particle from its cell's
        //  bounding box, over every rank (collective; the ghost test adds it)
        void setMargin(const scalar m);
        scalar margin() const { return margin_; }

        //- Bin size [m] and the number of bins
        scalar binSize() const { return h_; }
        label nBins() const { return nx_*ny_*nz_; }
};


} // End namespace lsfb
} // End namespace Foam

#endif
