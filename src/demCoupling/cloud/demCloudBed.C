/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
    demCloud: Measures of the bed: its base, top (percentiles of z + r), mass and volume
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

Foam::scalar Foam::lsfb::demCloud::bedTop(const scalar percentile) const
{
    const std::vector<dem::Vec3>& pos = system_->positions();
    const std::vector<double>& r = system_->radii();
    std::vector<double> top(size());
    for (std::size_t i = 0; i < top.size(); ++i)
    {
        top[i] = pos[i].z() + r[i];
    }
    if (Pstream::parRun())
    {
        // The same order statistics without gathering every particle: a
        // global histogram finds the bins of the k-th and (k+1)-th smallest
        // top, and only the tops in those bins go to the master
        const label nTotal = returnReduce(label(top.size()), sumOp<label>());
        if (nTotal == 0)
        {
            return bedBase_;
        }
        scalar lo = GREAT, hi = -GREAT;
        for (const double t : top)
        {
            lo = min(lo, t);
            hi = max(hi, t);
        }
        reduce(lo, minOp<scalar>());
        reduce(hi, maxOp<scalar>());
        const scalar q = 0.01*percentile*(nTotal - 1);
        const label k = min(nTotal - 1, label(q));
        const label k1 = min(nTotal - 1, k + 1);
        const label nBin = 1024;
        const scalar width = (hi - lo)/nBin;
        auto binOf = [&](const double t)
        {
            return width > 0 ? min(nBin - 1, label((t - lo)/width)) : label(0);
        };
        labelList count(nBin, 0);
        for (const double t : top)
        {
            ++count[binOf(t)];
        }
        Pstream::listCombineGather(count, plusEqOp<label>());
        Pstream::listCombineScatter(count);
        label first = 0, below = 0;     // the bin of the k-th, tops below it
        while (below + count[first] <= k)
        {
            below += count[first++];
        }
        label last = first, upTo = below + count[first];
        while (upTo <= k1)
        {
            upTo += count[++last];
        }
        List<scalarList> part(Pstream::nProcs());
        DynamicList<scalar> mine;
        for (const double t : top)
        {
            const label b = binOf(t);
            if (b == first || b == last)
            {
                mine.append(t);
            }
        }
        part[Pstream::myProcNo()].transfer(mine);
        Pstream::gatherList(part);
        scalar result = bedBase_;
        if (Pstream::master())
        {
            std::vector<double> v;
            for (const scalarList& l : part)
            {
                v.insert(v.end(), l.begin(), l.end());
            }
            std::sort(v.begin(), v.end());
            const double a = v[k - below], b = v[k1 - below];
            result = a + (q - k)*(b - a);
        }
        Pstream::scatter(result);
        return result;
    }
    return percentileOf(top, percentile);
}


Foam::scalar Foam::lsfb::demCloud::percentileOf
(
    std::vector<double>& top,
    const scalar percentile
) const
{
    if (top.empty())
    {
        return bedBase_;
    }
    // linear interpolation between order statistics (numpy's default)
    const double q = 0.01*percentile*(top.size() - 1);
    const std::size_t k = std::min(top.size() - 1, std::size_t(q));
    std::nth_element(top.begin(), top.begin() + k, top.end());
    const double lo = top[k];
    if (k + 1 >= top.size())
    {
        return lo;
    }
    const double hi = *std::min_element(top.begin() + k + 1, top.end());
    return lo + (q - k)*(hi - lo);
}


void Foam::lsfb::demCloud::setBedBase()
{
    // The surface the bed rests on, stated once: the plane wall named
    // 'floating' (demProperties walls, or the packed bed's walls, which
    // demPackBed names so), else the highest upward-facing plane wall,
    // else the bottom of the mesh.  demProperties' bedBase is for a case
    // without such a wall; where it contradicts the walls it is an error.
    scalar fromWalls = -GREAT;
    std::string source;
    for (const dem::System::PlaneWall& w : system_->planeWalls())
    {
        const bool up = w.normal[2] > 0.99;
        if (w.name == "floating")
        {
            if (!up)
            {
                FatalIOErrorInFunction(dict_)
                    << "The plane wall 'floating' (the surface the bed rests"
                    << " on) must face upwards; its normal is ("
                    << w.normal[0] << ' ' << w.normal[1] << ' ' << w.normal[2]
                    << ")" << exit(FatalIOError);
            }
            fromWalls = w.point[2];
            source = "the plane wall 'floating'";
            break;
        }
        if (up && w.point[2] > fromWalls)
        {
            fromWalls = w.point[2];
            source = "the highest upward plane wall '" + w.name + "'";
        }
    }
    scalar given = 0;
    if (dict_.readIfPresent("bedBase", given))
    {
        if (fromWalls > -GREAT && mag(given - fromWalls) > 1e-9)
        {
            FatalIOErrorInFunction(dict_)
                << "bedBase " << given << " contradicts " << source.c_str()
                << " at z = " << fromWalls << " m: the walls state the bed"
                << " base; remove the entry bedBase" << exit(FatalIOError);
        }
        bedBase_ = given;
        bedBaseSource_ = "demProperties bedBase";
    }
    else if (fromWalls > -GREAT)
    {
        bedBase_ = fromWalls;
        bedBaseSource_ = source;
    }
    else
    {
        bedBaseSource_ = "the bottom of the mesh";
    }
}


bool Foam::lsfb::demCloud::planeWall
(
    const word& name,
    vector& point,
    vector& normal
) const
{
    for (const dem::System::PlaneWall& w : system_->planeWalls())
    {
        if (w.name == name)
        {
            point = vector(w.point[0], w.point[1], w.point[2]);
            normal = vector(w.normal[0], w.normal[1], w.normal[2]);
            return true;
        }
    }
    return false;
}


Foam::scalar Foam::lsfb::demCloud::totalMass() const
{
    scalar M = 0;
    for (label i = 0; i < size(); ++i)
    {
        M += system_->masses()[i];
    }
    return returnReduce(M, sumOp<scalar>());
}


Foam::scalar Foam::lsfb::demCloud::kineticEnergy() const
{
    return returnReduce(scalar(system_->kineticEnergy()), sumOp<scalar>());
}


Foam::scalar Foam::lsfb::demCloud::totalVolume() const
{
    scalar V = 0;
    for (label i = 0; i < size(); ++i)
    {
        const double r = system_->radii()[i];
        V += 4.0/3.0*constant::mathematical::pi*r*r*r;
    }
    return returnReduce(V, sumOp<scalar>());
}


// ************************************************************************* //
