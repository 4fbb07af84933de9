/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
    demCloud: Particle location: each particle's cell (a face walk from its last cell, else a search)
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "demCloudVectors.H"
#include "walkToCell.H"
#include "checkKeywords.H"
#include "dem/Insertion.hpp"
#include "Time.H"
#include "OSspecific.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OFstream.H"
#include "mathematicalConstants.H"
#include "Tuple2.H"

#include <algorithm>

// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::lsfb::demCloud::walk(const point& p, label c) const
{
    return walkToCell(mesh_, p, c);
}


Foam::label Foam::lsfb::demCloud::locateOne
(
    const point& p,
    const label start,
    const label,
    bool& snapped
) const
{
    snapped = false;
    if (start >= 0)
    {
        const label c = walk(p, start);
        if (c >= 0)
        {
            return c;
        }
    }

    const label c = mesh_.findCell(p);
    if (c >= 0)
    {
        return c;
    }

    // Outside every cell: attach to the nearest cell when within one
    // diameter of the mesh bounds (polygonal wall vs round DEM wall)
    boundBox bb(mesh_.bounds());
    bb.min() -= vector::one*dMax_;
    bb.max() += vector::one*dMax_;
    if (bb.contains(p))
    {
        snapped = true;
        return mesh_.findNearestCell(p);
    }
    return -1;
}


void Foam::lsfb::demCloud::locate(const bool fatalIO)
{
    const std::vector<dem::Vec3>& pos = system_->positions();
    const std::vector<std::int64_t>& ids = system_->ids();
    const label n = size();

    if (cells_.size() != n)
    {
        cells_.setSize(n, -1);
    }

    // The face walk from each particle's last cell needs only the mesh's
    // faces and cells: on the DEM's threads (the mesh's demand-driven face
    // centres and areas built first, on this one), the same cell on any
    // thread count.  The particles whose walk fails (-1), and new ones, go
    // through the full search below, in order.
    {
        const polyMesh& m = mesh_;
        (void)m.faceCentres();
        (void)m.faceAreas();
        (void)m.cells();
        const int nThreads = system_->threads();
        #pragma omp parallel for schedule(static) num_threads(nThreads) if(n > 2000)
        for (label i = 0; i < n; ++i)
        {
            if (cells_[i] >= 0)
            {
                cells_[i] = walk(toFoam(pos[i]), cells_[i]);
            }
        }
    }

    nSnapped_ = 0;
    label firstSnapped = -1;
    label lastCell = -1;
    scalar outside = 0;     // largest distance of a snapped particle from its cell's box

    for (label i = 0; i < n; ++i)
    {
        const point p(toFoam(pos[i]));
        // Not found by the walk from its own last cell (a new particle, or
        // one that left it through the boundary): start from the previous
        // particle's cell (storage is spatially sorted), else search
        if (cells_[i] >= 0)
        {
            // found by the walk above
            lastCell = cells_[i];
            continue;
        }
        const label start = lastCell;
        bool snapped = false;
        const label c = locateOne(p, start, i, snapped);

        if (c < 0)
        {
            if (fatalIO)
            {
                FatalIOErrorInFunction(dict_)
                    << "Particle id " << ids[i] << " at " << p
                    << " is outside the mesh (bounds " << mesh_.bounds()
                    << "): check particles/insertion/region or the packed"
                    << " bed file against the mesh" << exit(FatalIOError);
            }
            FatalErrorInFunction
                << "Particle id " << ids[i] << " at " << p
                << " left the mesh (bounds " << mesh_.bounds()
                << ") at t = " << mesh_.time().value()
                << ": check the DEM walls against the mesh"
                << exit(FatalError);
        }
        if (snapped)
        {
            if (firstSnapped < 0)
            {
                firstSnapped = i;
            }
            ++nSnapped_;
            if (decomposition_)
            {
                const boundBox cb
                (
                    mesh_.cells()[c].points(mesh_.faces(), mesh_.points()),
                    false
                );
                outside = max(outside, mag(p - cb.nearest(p)));
            }
        }
        cells_[i] = c;
        lastCell = c;
    }

    if (decomposition_)
    {
        // -parallel: the ghost test measures distances to the ranks' cell
        // boxes; it must also reach the particles outside their cells (with
        // room for a coupling step's motion, ~0.1 mm in these beds)
        decomposition_->setMargin(outside + 0.25*dMax_);
    }

    if (nSnapped_)
    {
        WarningInFunction
            << nSnapped_ << " particle(s) outside every cell but within one"
            << " diameter of the mesh bounds, attached to the nearest cell;"
            << " first: id " << ids[firstSnapped] << " at "
            << toFoam(pos[firstSnapped]) << " -> cell " << cells_[firstSnapped]
            << endl;
    }

}


// ************************************************************************* //
