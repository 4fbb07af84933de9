/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
    demCloud: The input of a fresh bed: materials, pairs, walls, insertion, the keyword check
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "demCloudVectors.H"
#include "demWall.H"
#include "insertionRegion.H"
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


void Foam::lsfb::demCloud::checkInput
(
    const dictionary& dict,
    const fvMesh& mesh
)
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
    // each wall and the insertion region are built once here, so their
    // types check their own entries (and values) before any work
    const dictionary* wallsDict = dict.findDict("walls");
    if (wallsDict)
    {
        for (const entry& e : *wallsDict)
        {
            if (e.isDict())
            {
                demWall::New
                (
                    e.keyword(), e.dict(), mesh.bounds(), mesh.time().path()
                );
            }
        }
    }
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
                insertionRegion::New(*rd, mesh.bounds());
            }
            const dictionary* st = id->findDict("settle");
            if (st)
            {
                checkKeywords
                (
                    *st,
                    {
                        "timeStep", "maxTime", "checkInterval", "dampingTime",
                        "kineticEnergyPerParticle"
                    }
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
        // the wall type (demWall family, walls/demWalls.C) reads its entries
        const autoPtr<demWall> wall
        (
            demWall::New(name, wd, mesh_.bounds(), mesh_.time().path())
        );
        try
        {
            wall->add(*system_, system_->materialIndex(wd.get<word>("material")));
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
    if (n <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "number must be > 0, got " << n << exit(FatalIOError);
    }
    if (!(d > 0))
    {
        FatalIOErrorInFunction(dict)
            << "diameter must be > 0, got " << d << " m" << exit(FatalIOError);
    }
    const word matName(dict.get<word>("material"));
    const label seed = dict.get<label>("seed");
    const vector v0(dict.getOrDefault<vector>("velocity", Zero));
    const dictionary& rd = dict.subDict("region");

    try
    {
        const int mat = system_->materialIndex(matName);
        // the region type (insertionRegion family, insertion/
        // insertionRegions.C) checks its entries and that it lies inside
        // the mesh
        insertionRegion::New(rd, mesh_.bounds())->insert
        (
            *system_, n, 0.5*d, mat, std::uint64_t(seed), v0
        );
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
