/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Description
    The wall types of demProperties (walls/<name>/type):

    plane     point, normal (into the particles' side), halfExtent (optional:
              a square of that half width about point, default unbounded)
    cylinder  vertical, the particles inside; centre (x y z), radius, zMin,
              zMax all default to the mesh bounds (radius = half the x/y
              span, which must then be round)
    box       the four vertical planes of the mesh bounding box (walls
              <name>_x0, _x1, _y0, _y1)
    stl       file "constant/triSurface/x.stl" (ASCII or binary, relative to
              the case)

\*---------------------------------------------------------------------------*/

#include "demWall.H"
#include "addToRunTimeSelectionTable.H"
#include "error.H"
#include "IOstreams.H"
#include "demCloudVectors.H"

namespace Foam
{
namespace lsfb
{
namespace walls
{

class plane : public demWall
{
    vector point_, normal_;
    scalar halfExtent_;

public:

    TypeName("plane");

    plane(const word& name, const dictionary& dict, const boundBox&, const fileName&)
    :
        demWall(name),
        point_(dict.get<vector>("point")),
        normal_(dict.get<vector>("normal")),
        halfExtent_(dict.getOrDefault<scalar>("halfExtent", 0))
    {
        if (mag(normal_) < VSMALL)
        {
            FatalIOErrorInFunction(dict)
                << "Wall " << name << ": zero 'normal'" << exit(FatalIOError);
        }
        normal_ /= mag(normal_);
        if (halfExtent_ < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Wall " << name << ": halfExtent must be >= 0 (0:"
                << " unbounded), got " << halfExtent_ << exit(FatalIOError);
        }
    }

    wordList keywords() const
    {
        return wordList({"point", "normal", "halfExtent"});
    }

    void add(dem::System& sys, const int material) const
    {
        sys.addPlaneWall
        (
            toDem(point_), toDem(normal_), material, halfExtent_, name_
        );
    }
};


class cylinder : public demWall
{
    vector centre_;
    scalar radius_, zMin_, zMax_;

public:

    TypeName("cylinder");

    cylinder(const word& name, const dictionary& dict, const boundBox& bb, const fileName&)
    :
        demWall(name),
        centre_(dict.getOrDefault<vector>("centre", bb.centre())),
        radius_(0),
        zMin_(dict.getOrDefault<scalar>("zMin", bb.min().z())),
        zMax_(dict.getOrDefault<scalar>("zMax", bb.max().z()))
    {
        if (!dict.readIfPresent("radius", radius_))
        {
            const vector span(bb.span());
            if (mag(span.x() - span.y()) > 0.01*span.x())
            {
                FatalIOErrorInFunction(dict)
                    << "Wall " << name << ": the mesh bounds are not round"
                    << " (span " << span << "); give 'radius'"
                    << exit(FatalIOError);
            }
            radius_ = 0.25*(span.x() + span.y());
        }
    }

    wordList keywords() const
    {
        return wordList({"centre", "radius", "zMin", "zMax"});
    }

    void add(dem::System& sys, const int material) const
    {
        sys.addCylinderWall
        (
            centre_.x(), centre_.y(), radius_, zMin_, zMax_, material, name_
        );
        Info<< "    wall " << name_ << ": cylinder centre (" << centre_.x()
            << ' ' << centre_.y() << ") radius " << radius_ << " z " << zMin_
            << " .. " << zMax_ << nl;
    }
};


class box : public demWall
{
    point lo_, hi_;

public:

    TypeName("box");

    box(const word& name, const dictionary&, const boundBox& bb, const fileName&)
    :
        demWall(name),
        lo_(bb.min()),
        hi_(bb.max())
    {}

    wordList keywords() const
    {
        return wordList();
    }

    void add(dem::System& sys, const int material) const
    {
        sys.addPlaneWall(toDem(lo_), dem::Vec3(1, 0, 0), material, 0, name_ + "_x0");
        sys.addPlaneWall(toDem(hi_), dem::Vec3(-1, 0, 0), material, 0, name_ + "_x1");
        sys.addPlaneWall(toDem(lo_), dem::Vec3(0, 1, 0), material, 0, name_ + "_y0");
        sys.addPlaneWall(toDem(hi_), dem::Vec3(0, -1, 0), material, 0, name_ + "_y1");
        Info<< "    wall " << name_ << ": box sides " << lo_ << " " << hi_ << nl;
    }
};


class stl : public demWall
{
    fileName file_;

public:

    TypeName("stl");

    stl(const word& name, const dictionary& dict, const boundBox&, const fileName& casePath)
    :
        demWall(name),
        file_(dict.get<fileName>("file"))
    {
        file_.expand();
        if (!file_.isAbsolute())
        {
            file_ = casePath/file_;
        }
    }

    wordList keywords() const
    {
        return wordList({"file"});
    }

    void add(dem::System& sys, const int material) const
    {
        sys.addStlWall(file_, material, name_);
    }
};


defineTypeNameAndDebug(plane, 0);
addToRunTimeSelectionTable(demWall, plane, dictionary);
defineTypeNameAndDebug(cylinder, 0);
addToRunTimeSelectionTable(demWall, cylinder, dictionary);
defineTypeNameAndDebug(box, 0);
addToRunTimeSelectionTable(demWall, box, dictionary);
defineTypeNameAndDebug(stl, 0);
addToRunTimeSelectionTable(demWall, stl, dictionary);

} // End namespace walls
} // End namespace lsfb
} // End namespace Foam


// ************************************************************************* //
