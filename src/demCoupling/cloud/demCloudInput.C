/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
    demCloud: The input of a fresh bed: materials, pairs, walls, insertion, the keyword check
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
#include <unordered_map>

// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::lsfb::demCloud::readMaterials(const dictionary& dict)
{
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry " << e.keyword() << " of materials is not a"
                << " sub-dictionary" << exit(FatalIOError);
        }
        const dictionary& md = e.dict();

        dem::Material m;
        m.name = e.keyword();
        m.density = md.get<scalar>("density");
        m.youngsModulus = md.get<scalar>("youngsModulus");
        m.poissonRatio = md.get<scalar>("poissonRatio");
        m.restitution = md.get<scalar>("restitution");
        m.slidingFriction = md.get<scalar>("slidingFriction");
        m.rollingFriction = md.get<scalar>("rollingFriction");

        try
        {
            system_->addMaterial(m);
        }
        catch (const dem::Error& err)
        {
            // (libdem's message names the material and the entry)
            FatalIOErrorInFunction(md) << err.what() << exit(FatalIOError);
        }
    }
}


void Foam::lsfb::demCloud::checkInput(const dictionary& dict)
{
    checkKeywords
    (
        dict,
        {
            "timeStep", "frozen", "bedBase", "settings", "materials", "pairs",
            "walls", "particles"
        }
    );
    // each sub-dictionary of a list of named sub-dictionaries
    auto each = [](const dictionary* d, const wordList& valid)
    {
        if (!d)
        {
            return;
        }
        for (const entry& e : *d)
        {
            if (e.isDict())
            {
                checkKeywords(e.dict(), valid);
            }
        }
    };
    const dictionary* sd = dict.findDict("settings");
    if (sd)
    {
        checkKeywords
        (
            *sd,
            {
                "threads", "rayleighFraction", "skinFraction", "reorderEvery",
                "contactModel", "rollingModel"
            }
        );
    }
    each
    (
        dict.findDict("materials"),
        wordList
        ({
            "density", "youngsModulus", "poissonRatio", "restitution",
            "slidingFriction", "rollingFriction"
        })
    );
    each
    (
        dict.findDict("pairs"),
        wordList
        ({
            "materials", "restitution", "slidingFriction", "rollingFriction"
        })
    );
    each
    (
        dict.findDict("walls"),
        {
            "type", "material", "point", "normal", "halfExtent", "centre",
            "radius", "zMin", "zMax", "file"
        }
    );
    const dictionary* pd = dict.findDict("particles");
    if (pd)
    {
        checkKeywords(*pd, {"source", "file", "insertion"});
        const dictionary* id = pd->findDict("insertion");
        if (id)
        {
            checkKeywords
            (
                *id,
                {
                    "number", "diameter", "material", "seed", "velocity",
                    "region", "settle", "writePackedBed"
                }
            );
            const dictionary* rd = id->findDict("region");
            if (rd)
            {
                checkKeywords
                (
                    *rd, {"type", "min", "max", "centre", "radius", "zMin", "zMax"}
                );
            }
            const dictionary* st = id->findDict("settle");
            if (st)
            {
                checkKeywords
                (
                    *st, {"timeStep", "maxTime", "checkInterval", "dampingTime"}
                );
            }
        }
    }
}


void Foam::lsfb::demCloud::readPairs(const dictionary& dict)
{
    for (const entry& e : dict)
    {
        const dictionary& pd = e.dict();
        const wordList mats(pd.get<wordList>("materials"));
        if (mats.size() != 2)
        {
            FatalIOErrorInFunction(pd)
                << "Entry 'materials' of pair " << e.keyword()
                << " must name two materials, got " << mats
                << exit(FatalIOError);
        }
        try
        {
            system_->setPairProperties
            (
                system_->materialIndex(mats[0]),
                system_->materialIndex(mats[1]),
                pd.get<scalar>("restitution"),
                pd.get<scalar>("slidingFriction"),
                pd.get<scalar>("rollingFriction")
            );
        }
        catch (const dem::Error& err)
        {
            FatalIOErrorInFunction(pd)
                << "Pair " << e.keyword() << ": " << err.what()
                << exit(FatalIOError);
        }
    }
}


void Foam::lsfb::demCloud::readWalls(const dictionary& dict)
{
    const boundBox& bb = mesh_.bounds();

    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry " << e.keyword() << " of walls is not a"
                << " sub-dictionary" << exit(FatalIOError);
        }
        const dictionary& wd = e.dict();
        const word name(e.keyword());
        const word type(wd.get<word>("type"));

        try
        {
            const int mat =
                system_->materialIndex(wd.get<word>("material"));

            if (type == "plane")
            {
                const vector point(wd.get<vector>("point"));
                vector normal(wd.get<vector>("normal"));
                if (mag(normal) < VSMALL)
                {
                    FatalIOErrorInFunction(wd)
                        << "Wall " << name << ": zero 'normal'"
                        << exit(FatalIOError);
                }
                normal /= mag(normal);
                const scalar halfExtent =
                    wd.getOrDefault<scalar>("halfExtent", 0);
                system_->addPlaneWall
                (
                    toDem(point), toDem(normal), mat, halfExtent, name
                );
            }
            else if (type == "cylinder")
            {
                // Centre, radius and extent default to the mesh bounds
                const vector c(wd.getOrDefault<vector>("centre", bb.centre()));
                scalar radius = 0;
                if (!wd.readIfPresent("radius", radius))
                {
                    const vector span(bb.span());
                    if (mag(span.x() - span.y()) > 0.01*span.x())
                    {
                        FatalIOErrorInFunction(wd)
                            << "Wall " << name << ": the mesh bounds are"
                            << " not round (span " << span << "); give"
                            << " 'radius'" << exit(FatalIOError);
                    }
                    radius = 0.25*(span.x() + span.y());
                }
                const scalar zMin =
                    wd.getOrDefault<scalar>("zMin", bb.min().z());
                const scalar zMax =
                    wd.getOrDefault<scalar>("zMax", bb.max().z());
                system_->addCylinderWall
                (
                    c.x(), c.y(), radius, zMin, zMax, mat, name
                );
                Info<< "    wall " << name << ": cylinder centre ("
                    << c.x() << ' ' << c.y() << ") radius " << radius
                    << " z " << zMin << " .. " << zMax << nl;
            }
            else if (type == "box")
            {
                // The four vertical planes of the mesh bounding box
                const point& lo = bb.min();
                const point& hi = bb.max();
                system_->addPlaneWall
                (
                    toDem(lo), dem::Vec3(1, 0, 0), mat, 0, name + "_x0"
                );
                system_->addPlaneWall
                (
                    toDem(hi), dem::Vec3(-1, 0, 0), mat, 0, name + "_x1"
                );
                system_->addPlaneWall
                (
                    toDem(lo), dem::Vec3(0, 1, 0), mat, 0, name + "_y0"
                );
                system_->addPlaneWall
                (
                    toDem(hi), dem::Vec3(0, -1, 0), mat, 0, name + "_y1"
                );
                Info<< "    wall " << name << ": box sides " << lo << " "
                    << hi << nl;
            }
            else if (type == "stl")
            {
                fileName f(wd.get<fileName>("file"));
                f.expand();
                if (!f.isAbsolute())
                {
                    f = mesh_.time().path()/f;
                }
                system_->addStlWall(f, mat, name);
            }
            else
            {
                FatalIOErrorInFunction(wd)
                    << "Wall " << name << ": unknown type " << type << nl
                    << "Valid wall types are: (box cylinder plane stl)"
                    << exit(FatalIOError);
            }
        }
        catch (const dem::Error& err)
        {
            FatalIOErrorInFunction(wd)
                << "Wall " << name << ": " << err.what()
                << exit(FatalIOError);
        }
    }
}


void Foam::lsfb::demCloud::insert(const dictionary& dict)
{
    const label n = dict.get<label>("number");
    const scalar d = dict.get<scalar>("diameter");
    if (n <= 0 || !(d > 0))
    {
        FatalIOErrorInFunction(dict)
            << (n <= 0 ? "number" : "diameter") << " must be > 0, got "
            << (n <= 0 ? scalar(n) : d) << (n <= 0 ? "" : " m")
            << exit(FatalIOError);
    }
    const word matName(dict.get<word>("material"));
    const label seed = dict.get<label>("seed");
    const vector v0(dict.getOrDefault<vector>("velocity", Zero));
    const dictionary& rd = dict.subDict("region");
    const word rtype(rd.get<word>("type"));

    // The region must lie inside the mesh (checked before anything is
    // inserted or settled: a particle outside it has no fluid cell)
    const auto checkInsideMesh = [&](const point& lo, const point& hi)
    {
        const boundBox& bb = mesh_.bounds();
        const scalar tol = 1e-9*mag(bb.span());
        if
        (
            lo.x() < bb.min().x() - tol || lo.y() < bb.min().y() - tol
         || lo.z() < bb.min().z() - tol || hi.x() > bb.max().x() + tol
         || hi.y() > bb.max().y() + tol || hi.z() > bb.max().z() + tol
        )
        {
            FatalIOErrorInFunction(rd)
                << "The insertion region (" << rtype << ", extent " << lo
                << " to " << hi << ") is not inside the mesh (bounds "
                << bb.min() << " to " << bb.max() << "): its particles would"
                << " have no fluid cell" << exit(FatalIOError);
        }
    };

    try
    {
        const int mat = system_->materialIndex(matName);

        if (rtype == "box")
        {
            dem::BoxRegion r;
            r.min = toDem(rd.get<vector>("min"));
            r.max = toDem(rd.get<vector>("max"));
            checkInsideMesh(rd.get<vector>("min"), rd.get<vector>("max"));
            dem::insertParticles
            (
                *system_, r, n, 0.5*d, mat, std::uint64_t(seed), toDem(v0)
            );
        }
        else if (rtype == "cylinder")
        {
            const boundBox& bb = mesh_.bounds();
            dem::CylinderRegion r;
            const vector c(rd.getOrDefault<vector>("centre", bb.centre()));
            r.cx = c.x();
            r.cy = c.y();
            r.radius = rd.get<scalar>("radius");
            r.zMin = rd.get<scalar>("zMin");
            r.zMax = rd.get<scalar>("zMax");
            checkInsideMesh
            (
                point(r.cx - r.radius, r.cy - r.radius, r.zMin),
                point(r.cx + r.radius, r.cy + r.radius, r.zMax)
            );
            dem::insertParticles
            (
                *system_, r, n, 0.5*d, mat, std::uint64_t(seed), toDem(v0)
            );
        }
        else
        {
            FatalIOErrorInFunction(rd)
                << "Unknown region type " << rtype << nl
                << "Valid region types are: (box cylinder)"
                << exit(FatalIOError);
        }
    }
    catch (const dem::Error& err)
    {
        FatalIOErrorInFunction(dict)
            << "Insertion: " << err.what() << exit(FatalIOError);
    }
    Info<< "    inserted " << n << " particles, d = " << d << " m, "
        << matName << nl;

    const dictionary* sdPtr = dict.findDict("settle");
    if (sdPtr)
    {
        const dictionary& sd = *sdPtr;
        dem::SettleOptions opts;
        const scalar dtSettle = sd.get<scalar>("timeStep");
        opts.maxTime = sd.get<scalar>("maxTime");
        sd.readIfPresent("checkInterval", opts.checkInterval);
        sd.readIfPresent("dampingTime", opts.dampingTime);
        sd.readIfPresent
        (
            "kineticEnergyPerParticle", opts.kineticEnergyPerParticle
        );

        try
        {
            system_->setTimeStep(dtSettle);
            const auto t0 = mesh_.time().elapsedClockTime();
            const double ts = dem::settle(*system_, opts);
            Info<< "    settled for " << ts << " s (dt " << dtSettle
                << " s) in " << mesh_.time().elapsedClockTime() - t0
                << " s wall; kinetic energy " << system_->kineticEnergy()
                << " J" << nl;
        }
        catch (const dem::Error& err)
        {
            FatalIOErrorInFunction(sd)
                << "Settling: " << err.what() << exit(FatalIOError);
        }
    }

    fileName out;
    if (dict.readIfPresent("writePackedBed", out))
    {
        out.expand();
        if (!out.isAbsolute())
        {
            out = mesh_.time().path()/out;
        }
        system_->writeRestart(out);
        Info<< "    packed bed written to " << out << nl;
    }
}


void Foam::lsfb::demCloud::buildFromDict(const vector& g)
{
    dem::Settings s;
    s.timeStep = timeStep_;
    s.gravity = toDem(g);

    const dictionary* sdPtr = dict_.findDict("settings");
    if (sdPtr)
    {
        const dictionary& sd = *sdPtr;
        sd.readIfPresent("rayleighFraction", s.rayleighFraction);
        sd.readIfPresent("skinFraction", s.skinFraction);
        label reorder = s.reorderEvery;
        sd.readIfPresent("reorderEvery", reorder);
        s.reorderEvery = int(reorder);
        label threads = s.threads;
        sd.readIfPresent("threads", threads);
        s.threads = int(threads);
        word w;
        if (sd.readIfPresent("contactModel", w))
        {
            s.contactModel = w;
        }
        if (sd.readIfPresent("rollingModel", w))
        {
            s.rollingModel = w;
        }
    }

    try
    {
        system_.reset(new dem::System(s));
    }
    catch (const dem::Error& err)
    {
        FatalIOErrorInFunction(dict_)
            << "settings: " << err.what() << exit(FatalIOError);
    }

    readMaterials(dict_.subDict("materials"));
    const dictionary* pairs = dict_.findDict("pairs");
    if (pairs)
    {
        readPairs(*pairs);
    }
    readWalls(dict_.subDict("walls"));
    insert(dict_.subDict("particles").subDict("insertion"));
}


// ************************************************************************* //
