/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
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

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

inline Foam::vector toFoam(const dem::Vec3& v)
{
    return Foam::vector(v.x(), v.y(), v.z());
}

inline dem::Vec3 toDem(const Foam::vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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


Foam::fileName Foam::lsfb::demCloud::restartPath(const word& timeName) const
{
    return mesh_.time().path()/timeName/"dem"/"system.restart";
}


void Foam::lsfb::demCloud::updateDiameters()
{
    const std::vector<double>& r = system_->radii();
    dMax_ = 0;
    dMean_ = 0;
    for (label i = 0; i < size(); ++i)
    {
        dMax_ = max(dMax_, 2*r[i]);
        dMean_ += 2*r[i];
    }
    reduce(dMax_, maxOp<scalar>());
    reduce(dMean_, sumOp<scalar>());
    dMean_ /= max(scalar(returnReduce(size(), sumOp<label>())), scalar(1));
}


void Foam::lsfb::demCloud::writePvd() const
{
    const fileName dir(mesh_.time().globalPath()/"VTK");
    // The time value carries the round-off of its sum of steps (3000 steps
    // of 1e-3 s end at 2.9999999999996, written as "3"): up to now means up
    // to half a step from now
    const scalar tNow = mesh_.time().value() + 0.5*mesh_.time().deltaTValue();

    // (time, file) of every demCloud_<time>.vtp up to now
    List<Tuple2<scalar, word>> entries;
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        const fileName name(f.name());
        const std::string prefix("demCloud_");
        if (name.size() > prefix.size() + 4 && name.ext() == "vtp"
         && name.substr(0, prefix.size()) == prefix)
        {
            const std::string tName
            (
                name.substr(prefix.size(), name.size() - prefix.size() - 4)
            );
            scalar t = 0;
            if (readScalar(tName, t) && t <= tNow)
            {
                entries.append(Tuple2<scalar, word>(t, word(name)));
            }
        }
    }
    Foam::sort
    (
        entries,
        [](const Tuple2<scalar, word>& a, const Tuple2<scalar, word>& b)
        {
            return a.first() < b.first();
        }
    );

    OFstream os(dir/"demCloud.pvd");
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\""
        << " byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const auto& e : entries)
    {
        os  << "  <DataSet timestep=\"" << e.first()
            << "\" group=\"\" part=\"0\" file=\"" << e.second()
            << "\"/>\n";
    }
    os  << "</Collection>\n</VTKFile>\n";
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lsfb::demCloud::demCloud(const fvMesh& mesh, const vector& g)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "demProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    system_(),
    timeStep_(0),
    frozen_(dict_.getOrDefault<bool>("frozen", false)),
    nParticles0_(0),
    cells_(),
    ids_(),
    bedBase_(mesh.bounds().min().z()),
    bedBaseSource_(),
    nSnapped_(0),
    dMax_(0),
    dMean_(0)
{
    checkInput(dict_);

    if (!dict_.readIfPresent("timeStep", timeStep_) || timeStep_ <= 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Missing or non-positive entry 'timeStep' (dt_DEM [s])"
            << exit(FatalIOError);
    }

    fileName rst(restartPath(mesh.time().timeName()));

    Info<< "demCloud: reading " << dict_.objectPath() << nl;

    // -parallel from a time written by a serial run (decomposePar leaves
    // the DEM restart in the case): every rank reads it, keeps its own
    const fileName serialRst
    (
        mesh.time().globalPath()/mesh.time().timeName()/"dem"/"system.restart"
    );
    if (Pstream::parRun() && !isFile(rst) && isFile(serialRst))
    {
        rst = serialRst;
    }

    if (isFile(rst))
    {
        Info<< "    restart from " << rst << nl;
        try
        {
            system_.reset(new dem::System(dem::System::readRestart(rst)));
        }
        catch (const dem::Error& err)
        {
            FatalErrorInFunction
                << "Cannot read DEM restart " << rst << ": " << err.what()
                << exit(FatalError);
        }
    }
    else
    {
        // A later time without its restart is an interrupted write (or a
        // folder of fluid fields only): inserting fresh particles there
        // would silently lose the bed
        scalar tFirst = GREAT;
        for (const instant& t : Time::findTimes(mesh.time().path(), "constant"))
        {
            if (t.name() != "constant")
            {
                tFirst = min(tFirst, t.value());
            }
        }
        if (mesh.time().value() > tFirst + 0.5*mesh.time().deltaTValue())
        {
            FatalErrorInFunction
                << "The run starts at t = " << mesh.time().timeName()
                << " but " << rst << " does not exist: that write was"
                << " interrupted, or the folder holds fluid fields only."
                << nl << "    Remove the folder to start from the previous"
                << " write, or give startFrom latestTime (incomplete times are"
                << " then set aside)." << exit(FatalError);
        }

        const dictionary& pd = dict_.subDict("particles");
        const word source(pd.get<word>("source"));

        if (source == "packedBed")
        {
            fileName f(pd.get<fileName>("file"));
            f.expand();
            if (!f.isAbsolute())
            {
                // relative to the case (its root in a -parallel run)
                f = mesh.time().globalPath()/f;
            }
            if (!isFile(f))
            {
                FatalIOErrorInFunction(pd)
                    << "Packed-bed file " << f << " (entry 'file') not found"
                    << exit(FatalIOError);
            }
            Info<< "    packed bed from " << f
                << " (particles, materials and walls of the file)" << nl;
            try
            {
                system_.reset(new dem::System(dem::System::readRestart(f)));
            }
            catch (const dem::Error& err)
            {
                FatalIOErrorInFunction(pd)
                    << "Cannot read packed bed " << f << ": " << err.what()
                    << exit(FatalIOError);
            }
        }
        else if (source == "insertion")
        {
            buildFromDict(g);
        }
        else
        {
            FatalIOErrorInFunction(pd)
                << "Unknown particles source " << source << nl
                << "Valid sources are: (insertion packedBed)"
                << exit(FatalIOError);
        }
    }

    // OpenMP threads: settings/threads applies to every source (a restart
    // or packed-bed file otherwise keeps the count it was written with)
    {
        const dictionary* sdPtr = dict_.findDict("settings");
        label threads = 0;
        if (sdPtr && sdPtr->readIfPresent("threads", threads) && threads > 0
         && system_->threads() != threads)
        {
            system_->setThreads(int(threads));
        }
    }

    setBedBase();

    // -parallel: the DEM follows the mesh decomposition (a rank keeps the
    // particles of its cells, with ghosts of its neighbours' near them)
    if (Pstream::parRun())
    {
        scalar rMax = 0;
        for (const double ri : system_->radii())
        {
            rMax = max(rMax, ri);
        }
        reduce(rMax, maxOp<scalar>());
        const scalar reach = 2*rMax*(1 + system_->settings().skinFraction);
        decomposition_ = std::make_shared<foamDecomposition>(mesh, reach);
        // until the particles are located: a particle outside the polygonal
        // wall lies at most about a radius outside its cell's box
        decomposition_->setMargin(rMax);
        try
        {
            system_->setDecomposition(decomposition_);
        }
        catch (const dem::Error& err)
        {
            FatalErrorInFunction
                << "DEM domain decomposition: " << err.what()
                << exit(FatalError);
        }
        Info<< "    DEM decomposed like the mesh: " << Pstream::nProcs()
            << " ranks, bins of " << decomposition_->binSize() << " m ("
            << decomposition_->nBins() << "); rank 0: " << size()
            << " particles, " << nGhosts() << " ghosts, "
            << decomposition_->neighbours().size() << " neighbour ranks"
            << nl;
    }

    try
    {
        // Leave an exact restart untouched when nothing changes
        const dem::Vec3 gDem(toDem(g));
        if ((system_->settings().gravity - gDem).norm() > 0)
        {
            system_->setGravity(gDem);
        }
        if (system_->timeStep() != timeStep_)
        {
            system_->setTimeStep(timeStep_);
        }
        system_->checkSetUp();
    }
    catch (const dem::Error& err)
    {
        FatalIOErrorInFunction(dict_)
            << "timeStep " << timeStep_ << ": " << err.what()
            << exit(FatalIOError);
    }

    // Frozen particles are held at rest where they are (a packed bed just
    // settled still carries small velocities, which the drag would see)
    if (frozen_)
    {
        for (dem::Vec3& v : system_->mutableVelocities())
        {
            v.setZero();
        }
        for (dem::Vec3& w : system_->mutableAngularVelocities())
        {
            w.setZero();
        }
    }

    nParticles0_ = globalSize();
    updateDiameters();

    ids_.assign(system_->ids().begin(), system_->ids().begin() + size());
    cells_.setSize(size(), -1);

    locate(true);

    Info<< "    " << nParticles0_ << " particles, all inside the mesh" << nl;
}


Foam::lsfb::demCloud::~demCloud()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::lsfb::demCloud::checkCouplingStep
(
    const scalar dtCFD,
    const dictionary& controlDict
) const
{
    const scalar n = dtCFD/timeStep_;
    if (n < 1 - 1e-9 || mag(n - std::round(n)) > 1e-9*n)
    {
        FatalIOErrorInFunction(controlDict)
            << "deltaT = " << dtCFD << " s (dt_CFD, the coupling interval)"
            << " is not an integer multiple of demProperties/timeStep = "
            << timeStep_ << " s (dt_DEM): ratio " << n
            << exit(FatalIOError);
    }
}


void Foam::lsfb::demCloud::advance(const scalar dtCFD)
{
    if (!frozen_)
    {
        try
        {
            system_->advance(dtCFD);
        }
        catch (const dem::Error& err)
        {
            FatalErrorInFunction
                << "DEM advance at t = " << mesh_.time().value() << ": "
                << err.what() << exit(FatalError);
        }
    }

    const label nNow = Pstream::parRun() ? globalSize() : size();
    if (nNow != nParticles0_)
    {
        FatalErrorInFunction
            << "Particle count changed from " << nParticles0_ << " to "
            << nNow << " at t = " << mesh_.time().value()
            << exit(FatalError);
    }

    // Storage slots may have been re-ordered (and, -parallel, particles
    // come and gone): carry each particle's cell along by id, the start of
    // its next location.  (The coupling's per-particle record travels with
    // the particle in the DEM itself: dem::System::memory.)
    const std::vector<std::int64_t>& ids = system_->ids();
    const std::size_t n = size();
    if (ids_.size() == n && std::equal(ids_.begin(), ids_.end(), ids.begin()))
    {
        return;
    }
    std::unordered_map<std::int64_t, label> slotOfId;
    slotOfId.reserve(ids_.size());
    for (std::size_t i = 0; i < ids_.size(); ++i)
    {
        slotOfId[ids_[i]] = label(i);
    }
    labelList newCells(n, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto it = slotOfId.find(ids[i]);
        if (it != slotOfId.end())
        {
            newCells[i] = cells_[it->second];
        }
        else if (!decomposition_)
        {
            FatalErrorInFunction
                << "Particle id " << ids[i] << " appeared during the"
                << " DEM advance" << exit(FatalError);
        }
        // else: arrived from another rank; located from scratch
    }
    cells_.transfer(newCells);
    ids_.assign(ids.begin(), ids.begin() + n);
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

    nSnapped_ = 0;
    label firstSnapped = -1;
    label lastCell = -1;
    scalar outside = 0;     // largest distance of a snapped particle from its cell's box

    for (label i = 0; i < n; ++i)
    {
        const point p(toFoam(pos[i]));
        // Start from the particle's last cell, else from the previous
        // particle's (storage is spatially sorted)
        const label start = (cells_[i] >= 0) ? cells_[i] : lastCell;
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

    ids_.assign(ids.begin(), ids.begin() + n);
}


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


void Foam::lsfb::demCloud::write() const
{
    const Time& runTime = mesh_.time();
    const word tName(runTime.timeName());
    const label n = size();

    const std::vector<dem::Vec3>& pos = system_->positions();
    const std::vector<dem::Vec3>& vel = system_->velocities();
    const std::vector<dem::Vec3>& omg = system_->angularVelocities();
    const std::vector<double>& r = system_->radii();
    const std::vector<std::int64_t>& ids = system_->ids();

    // 1. OpenFOAM cloud: <time>/lagrangian/demCloud
    {
        passiveParticleCloud cloud(mesh_, "demCloud", IDLList<passiveParticle>());
        for (label i = 0; i < n; ++i)
        {
            cloud.addParticle
            (
                new passiveParticle(mesh_, toFoam(pos[i]), cells_[i])
            );
        }

        IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), n);
        IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), n);
        IOField<vector> omega
        (
            cloud.fieldIOobject("omega", IOobject::NO_READ), n
        );
        IOField<label> origId
        (
            cloud.fieldIOobject("origId", IOobject::NO_READ), n
        );
        // Cloud order equals slot order (particles appended in order)
        for (label i = 0; i < n; ++i)
        {
            d[i] = 2*r[i];
            U[i] = toFoam(vel[i]);
            omega[i] = toFoam(omg[i]);
            origId[i] = label(ids[i]);
        }
        cloud.write();
        d.write();
        U.write();
        omega.write();
        origId.write();
    }

    // 2. Exact DEM restart
    const fileName rst(restartPath(tName));
    mkDir(rst.path());
    system_->writeRestart(rst);

    // 3. VTK + pvd (of the case: -parallel, the master writes every rank's)
    const fileName vtkDir(runTime.globalPath()/"VTK");
    const fileName vtp(vtkDir/("demCloud_" + tName + ".vtp"));
    if (Pstream::parRun())
    {
        writeGatheredVtp(vtp);
    }
    else
    {
        mkDir(vtkDir);
        system_->writeVtp(vtp);
    }
    if (Pstream::master())
    {
        writePvd();
    }
}


void Foam::lsfb::demCloud::writeGatheredVtp(const fileName& path) const
{
    const label n = size();
    const dem::System& s = *system_;
    // one list per column, gathered on the master in rank order
    List<List<label>> id(Pstream::nProcs()), cc(Pstream::nProcs()),
        mat(Pstream::nProcs());
    List<scalarList> r(Pstream::nProcs());
    List<List<vector>> x(Pstream::nProcs()), v(Pstream::nProcs()),
        w(Pstream::nProcs()), f(Pstream::nProcs());
    const label me = Pstream::myProcNo();
    id[me].setSize(n);
    cc[me].setSize(n);
    mat[me].setSize(n);
    r[me].setSize(n);
    x[me].setSize(n);
    v[me].setSize(n);
    w[me].setSize(n);
    f[me].setSize(n);
    for (label i = 0; i < n; ++i)
    {
        id[me][i] = label(s.ids()[i]);
        cc[me][i] = s.contactCounts()[i];
        mat[me][i] = s.materials()[i];
        r[me][i] = s.radii()[i];
        x[me][i] = toFoam(s.positions()[i]);
        v[me][i] = toFoam(s.velocities()[i]);
        w[me][i] = toFoam(s.angularVelocities()[i]);
        f[me][i] = toFoam(s.forces()[i]);
    }
    Pstream::gatherList(id);
    Pstream::gatherList(cc);
    Pstream::gatherList(mat);
    Pstream::gatherList(r);
    Pstream::gatherList(x);
    Pstream::gatherList(v);
    Pstream::gatherList(w);
    Pstream::gatherList(f);
    if (!Pstream::master())
    {
        return;
    }
    dem::ParticleTable t;
    forAll(id, k)
    {
        forAll(id[k], i)
        {
            t.id.push_back(id[k][i]);
            t.contactCount.push_back(int(cc[k][i]));
            t.material.push_back(int(mat[k][i]));
            t.r.push_back(r[k][i]);
            t.x.push_back(toDem(x[k][i]));
            t.v.push_back(toDem(v[k][i]));
            t.w.push_back(toDem(w[k][i]));
            t.f.push_back(toDem(f[k][i]));
            t.density.push_back(system_->material(int(mat[k][i])).density);
        }
    }
    mkDir(path.path());
    dem::writeVtp(path, t);
}


void Foam::lsfb::demCloud::report(Ostream& os) const
{
    const scalar tR = system_->rayleighTime();
    os  << "DEM: " << globalSize() << " particles, d_mean " << dMean_ << " m, d_max "
        << dMax_ << " m, " << system_->wallCount() << " walls, "
        << system_->materialCount() << " materials, " << system_->threads()
        << " thread(s)" << nl
        << "    dt_DEM " << timeStep_ << " s, Rayleigh time " << tR
        << " s, dt_DEM/t_R " << timeStep_/tR << nl
        << "    bed base z = " << bedBase_ << " m (" << bedBaseSource_.c_str() << ")"
        << (frozen_ ? ", particles FROZEN (no DEM advance)" : "") << nl;

    // S_c/d_p (eq. 39): V_c^(1/3)/d_p over the cells
    const scalarField& V = mesh_.V();
    scalar sMin = GREAT, sMax = 0, sSum = 0;
    forAll(V, c)
    {
        const scalar s = Foam::cbrt(V[c])/dMean_;
        sMin = min(sMin, s);
        sMax = max(sMax, s);
        sSum += s;
    }
    reduce(sMin, minOp<scalar>());
    reduce(sMax, maxOp<scalar>());
    reduce(sSum, sumOp<scalar>());
    const label nCells = returnReduce(V.size(), sumOp<label>());
    os  << "    S_c/d_p = V_c^(1/3)/d_p (eq. 39): min " << sMin << " mean "
        << sSum/max(nCells, 1) << " max " << sMax << nl;
}


// ************************************************************************* //
