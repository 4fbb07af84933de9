/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "foamDecomposition.H"
#include "walkToCell.H"
#include "Pstream.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "PstreamReduceOps.H"
#include "ListOps.H"

#include <algorithm>
#include <cstdint>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::lsfb::foamDecomposition::binOf(const point& p) const
{
    const label i = label(std::floor((p.x() - origin_.x())/h_));
    const label j = label(std::floor((p.y() - origin_.y())/h_));
    const label k = label(std::floor((p.z() - origin_.z())/h_));
    if (i < 0 || j < 0 || k < 0 || i >= nx_ || j >= ny_ || k >= nz_)
    {
        return -1;
    }
    return (k*ny_ + j)*nx_ + i;
}


void Foam::lsfb::foamDecomposition::binRange
(
    const boundBox& bb,
    labelVector& lo,
    labelVector& hi
) const
{
    const labelVector n(nx_, ny_, nz_);
    for (direction d = 0; d < 3; ++d)
    {
        lo[d] = Foam::max
        (
            label(0), label(std::floor((bb.min()[d] - origin_[d])/h_))
        );
        hi[d] = Foam::min
        (
            n[d] - 1, label(std::floor((bb.max()[d] - origin_[d])/h_))
        );
    }
}


Foam::label Foam::lsfb::foamDecomposition::walk(const point& p, label c) const
{
    return walkToCell(mesh_, p, c);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lsfb::foamDecomposition::foamDecomposition
(
    const polyMesh& mesh,
    const scalar reach
)
:
    mesh_(mesh),
    rank_(Pstream::myProcNo()),
    neighbours_(),
    origin_(Zero),
    h_(0),
    nx_(0),
    ny_(0),
    nz_(0),
    binStart_(),
    binRanks_(),
    binBoxes_(),
    margin_(0),
    binCell_(),
    tag_(UPstream::msgType() + 17)
{
    // The mesh's tet decomposition is built on first use with a collective
    // exchange: build it here, on every rank, before a rank that holds
    // particles needs it alone (polyMesh::findCell, particle positions)
    (void)mesh.tetBasePtIs();

    // Bins half a cell wide, and at least the reach: a ghost query looks at
    // no more than 2 x 2 x 2 bins, and a ghost is sent to a rank whose cells
    // come within the reach plus at most one bin (half a cell): cell-wide
    // bins sent 3-4 times the ghosts needed on the half alumina bed
    const scalar meanCell =
        Foam::cbrt(returnReduce(Foam::sum(mesh.cellVolumes()), sumOp<scalar>())
       /returnReduce(mesh.nCells(), sumOp<label>()));
    h_ = Foam::max(0.5*meanCell, reach);

    boundBox global(mesh.points(), true);    // reduced over the ranks
    origin_ = global.min() - vector::one*h_;
    const vector span(global.max() + vector::one*h_ - origin_);
    nx_ = label(std::ceil(span.x()/h_)) + 1;
    ny_ = label(std::ceil(span.y()/h_)) + 1;
    nz_ = label(std::ceil(span.z()/h_)) + 1;
    const label nBin = nx_*ny_*nz_;

    // The bins this rank's cells overlap (cell bounding boxes), with one
    // cell each to start a walk from, and the box of this rank's cells
    // within each of them
    binCell_.setSize(nBin, -1);
    DynamicList<label> mine;
    DynamicList<boundBox> mineBoxes;
    labelList mineIndex(nBin, -1);
    {
        const pointField& pts = mesh.points();
        const faceList& faces = mesh.faces();
        const cellList& cells = mesh.cells();
        forAll(cells, c)
        {
            boundBox bb(cells[c].points(faces, pts), false);
            labelVector lo, hi;
            binRange(bb, lo, hi);
            for (label k = lo.z(); k <= hi.z(); ++k)
                for (label j = lo.y(); j <= hi.y(); ++j)
                    for (label i = lo.x(); i <= hi.x(); ++i)
                    {
                        const label b = (k*ny_ + j)*nx_ + i;
                        const point lo0
                        (
                            origin_.x() + i*h_, origin_.y() + j*h_,
                            origin_.z() + k*h_
                        );
                        const boundBox clipped
                        (
                            Foam::max(bb.min(), lo0),
                            Foam::min(bb.max(), lo0 + vector::one*h_)
                        );
                        if (binCell_[b] < 0)
                        {
                            binCell_[b] = c;
                            mineIndex[b] = mine.size();
                            mine.append(b);
                            mineBoxes.append(clipped);
                        }
                        else
                        {
                            mineBoxes[mineIndex[b]].add(clipped);
                        }
                    }
        }
    }

    // Every rank's bins and boxes to every rank (once, at start-up)
    List<labelList> all(Pstream::nProcs());
    all[rank_] = mine;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    List<List<boundBox>> allBoxes(Pstream::nProcs());
    allBoxes[rank_] = mineBoxes;
    Pstream::gatherList(allBoxes);
    Pstream::scatterList(allBoxes);

    labelList count(nBin + 1, 0);
    forAll(all, r)
    {
        for (const label b : all[r])
        {
            ++count[b + 1];
        }
    }
    for (label b = 0; b < nBin; ++b)
    {
        count[b + 1] += count[b];
    }
    binStart_ = count;
    binRanks_.setSize(binStart_[nBin]);
    binBoxes_.setSize(binStart_[nBin]);
    labelList fill(SubList<label>(binStart_, nBin));
    forAll(all, r)      // in rank order: each bin's list is sorted
    {
        forAll(all[r], e)
        {
            const label b = all[r][e];
            binBoxes_[fill[b]] = allBoxes[r][e];
            binRanks_[fill[b]++] = r;
        }
    }

    // Neighbours: ranks in the bins within `reach` (whole bins) of mine
    const label layers = label(std::ceil(reach/h_));
    labelHashSet nb;
    for (const label b : mine)
    {
        const label i0 = b % nx_, j0 = (b/nx_) % ny_, k0 = b/(nx_*ny_);
        for (label k = Foam::max(k0 - layers, 0); k <= Foam::min(k0 + layers, nz_ - 1); ++k)
            for (label j = Foam::max(j0 - layers, 0); j <= Foam::min(j0 + layers, ny_ - 1); ++j)
                for (label i = Foam::max(i0 - layers, 0); i <= Foam::min(i0 + layers, nx_ - 1); ++i)
                {
                    const label q = (k*ny_ + j)*nx_ + i;
                    for (label e = binStart_[q]; e < binStart_[q + 1]; ++e)
                    {
                        if (binRanks_[e] != rank_)
                        {
                            nb.insert(binRanks_[e]);
                        }
                    }
                }
    }
    labelList nbList(nb.sortedToc());
    neighbours_.assign(nbList.begin(), nbList.end());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::lsfb::foamDecomposition::owns(const dem::Vec3& x) const
{
    const point p(x[0], x[1], x[2]);
    const label b = binOf(p);
    if (b < 0)
    {
        return false;
    }
    bool listed = false;
    for (label e = binStart_[b]; e < binStart_[b + 1]; ++e)
    {
        listed = listed || binRanks_[e] == rank_;
    }
    if (!listed)
    {
        return false;
    }
    if (binStart_[b + 1] - binStart_[b] == 1)
    {
        // Only this rank's cells come near: its particle (one just outside
        // the polygonal wall is attached to the nearest cell, as in serial)
        return true;
    }
    if (walk(p, binCell_[b]) >= 0)
    {
        return true;
    }
    return mesh_.findCell(p) >= 0;
}


void Foam::lsfb::foamDecomposition::ranksNear
(
    const dem::Vec3& x,
    double range,
    std::vector<int>& ranks
) const
{
    // A rank needs the particle when its cells come within `range` (plus
    // the margin of particles outside their cells): the distance to the box
    // of its cells within each bin, not to the whole bin (that sent twice
    // the ghosts needed: validation/parallelScaling)
    const point p(x[0], x[1], x[2]);
    const scalar reach = range + margin_;
    const boundBox bb(p - vector::one*reach, p + vector::one*reach);
    labelVector lo, hi;
    binRange(bb, lo, hi);
    const std::size_t first = ranks.size();
    for (label k = lo.z(); k <= hi.z(); ++k)
        for (label j = lo.y(); j <= hi.y(); ++j)
            for (label i = lo.x(); i <= hi.x(); ++i)
            {
                const label q = (k*ny_ + j)*nx_ + i;
                for (label e = binStart_[q]; e < binStart_[q + 1]; ++e)
                {
                    const int r = int(binRanks_[e]);
                    if
                    (
                        r == rank_
                     || std::find(ranks.begin() + first, ranks.end(), r)
                     != ranks.end()
                    )
                    {
                        continue;
                    }
                    const boundBox& box = binBoxes_[e];
                    scalar d2 = 0;
                    for (direction d = 0; d < 3; ++d)
                    {
                        const scalar out = Foam::max
                        (
                            Foam::max(box.min()[d] - p[d], p[d] - box.max()[d]),
                            scalar(0)
                        );
                        d2 += out*out;
                    }
                    if (d2 <= reach*reach)
                    {
                        ranks.push_back(r);
                    }
                }
            }
}


void Foam::lsfb::foamDecomposition::setMargin(const scalar m)
{
    margin_ = returnReduce(m, maxOp<scalar>());
}


void Foam::lsfb::foamDecomposition::exchange
(
    const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv
)
{
    // Point-to-point with the neighbours only: first the sizes, then the
    // bytes (non-blocking, both directions at once)
    const label K = label(neighbours_.size());
    std::vector<std::uint64_t> sendSize(K), recvSize(K, 0);
    recv.resize(K);

    label start = UPstream::nRequests();
    for (label k = 0; k < K; ++k)
    {
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, neighbours_[k],
            reinterpret_cast<char*>(&recvSize[k]), sizeof(std::uint64_t), tag_
        );
    }
    for (label k = 0; k < K; ++k)
    {
        sendSize[k] = send[k].size();
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, neighbours_[k],
            reinterpret_cast<const char*>(&sendSize[k]), sizeof(std::uint64_t),
            tag_
        );
    }
    UPstream::waitRequests(start);

    start = UPstream::nRequests();
    for (label k = 0; k < K; ++k)
    {
        recv[k].resize(recvSize[k]);
        if (recvSize[k])
        {
            UIPstream::read
            (
                UPstream::commsTypes::nonBlocking, neighbours_[k],
                recv[k].data(), std::streamsize(recvSize[k]), tag_ + 1
            );
        }
    }
    for (label k = 0; k < K; ++k)
    {
        if (sendSize[k])
        {
            UOPstream::write
            (
                UPstream::commsTypes::nonBlocking, neighbours_[k],
                send[k].data(), std::streamsize(sendSize[k]), tag_ + 1
            );
        }
    }
    UPstream::waitRequests(start);
}


void Foam::lsfb::foamDecomposition::exchangeKnownSizes
(
    const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv
)
{
    // One round: the receive sizes are known (the ghost lists)
    const label K = label(neighbours_.size());
    const label start = UPstream::nRequests();
    for (label k = 0; k < K; ++k)
    {
        if (!recv[k].empty())
        {
            UIPstream::read
            (
                UPstream::commsTypes::nonBlocking, neighbours_[k],
                recv[k].data(), std::streamsize(recv[k].size()), tag_ + 2
            );
        }
    }
    for (label k = 0; k < K; ++k)
    {
        if (!send[k].empty())
        {
            UOPstream::write
            (
                UPstream::commsTypes::nonBlocking, neighbours_[k],
                send[k].data(), std::streamsize(send[k].size()), tag_ + 2
            );
        }
    }
    UPstream::waitRequests(start);
}


double Foam::lsfb::foamDecomposition::sum(double local)
{
    return returnReduce(scalar(local), sumOp<scalar>());
}


double Foam::lsfb::foamDecomposition::max(double local)
{
    return returnReduce(scalar(local), maxOp<scalar>());
}


// ************************************************************************* //
