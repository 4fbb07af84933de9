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
#include "dem/Distribution.hpp"
#include "Time.H"
#include "OSspecific.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OFstream.H"
#include "mathematicalConstants.H"
#include "Tuple2.H"

#include <algorithm>
#include <utility>

// * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The diameters of particles/insertion: 'diameter' (one size) or a
//  'diameterDistribution' dictionary (exactly one of them), checked, with
//  each distribution type's own entries only:
//      type constant;   mean
//      type normal;     mean, standardDeviation, min, max (truncation,
//      type logNormal;  default mean -+ 3 standardDeviation)
//      type discrete;   values (diameters), fractions (number fractions)
dem::DiameterDistribution readDiameters(const Foam::dictionary& dict)
{
    using namespace Foam;
    using Shape = dem::DiameterDistribution::Shape;
    const bool one = dict.found("diameter");
    const dictionary* dd = dict.findDict("diameterDistribution");
    if (one == bool(dd))
    {
        FatalIOErrorInFunction(dict)
            << "Give the particles' size as either 'diameter' (one size) or"
            << " a 'diameterDistribution' dictionary, not "
            << (one ? "both" : "neither") << exit(FatalIOError);
    }
    dem::DiameterDistribution g;
    if (one)
    {
        g.mean = dict.get<scalar>("diameter");
        if (!(g.mean > 0))
        {
            FatalIOErrorInFunction(dict)
                << "diameter must be > 0, got " << g.mean << " m"
                << exit(FatalIOError);
        }
        return g;
    }
    const word type(dd->get<word>("type"));
    try
    {
        g.shape = dem::diameterShape(type);
    }
    catch (const dem::Error& err)
    {
        FatalIOErrorInFunction(*dd)
            << "type: " << err.what() << exit(FatalIOError);
    }
    switch (g.shape)
    {
        case Shape::constant:
            lsfb::checkKeywords(*dd, {"type", "mean"});
            break;
        case Shape::discrete:
            lsfb::checkKeywords(*dd, {"type", "values", "fractions"});
            break;
        default:
            lsfb::checkKeywords
            (
                *dd, {"type", "mean", "standardDeviation", "min", "max"}
            );
    }
    if (g.shape == Shape::discrete)
    {
        for (const scalar v : dd->get<scalarList>("values"))
        {
            g.values.push_back(v);
        }
        for (const scalar f : dd->get<scalarList>("fractions"))
        {
            g.fractions.push_back(f);
        }
    }
    else
    {
        g.mean = dd->get<scalar>("mean");
        if (g.shape != Shape::constant)
        {
            g.stdDev = dd->get<scalar>("standardDeviation");
            dd->readIfPresent("min", g.min);
            dd->readIfPresent("max", g.max);
            if (dd->found("min") != dd->found("max"))
            {
                FatalIOErrorInFunction(*dd)
                    << "Give both min and max (the truncation) or neither"
                    << " (mean -+ 3 standardDeviation)" << exit(FatalIOError);
            }
        }
    }
    try
    {
        g.check();
    }
    catch (const dem::Error& err)
    {
        FatalIOErrorInFunction(*dd) << err.what() << exit(FatalIOError);
    }
    return g;
}

} // End anonymous namespace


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


namespace
{
    // The entries of demProperties changeMaterials and the libdem material
    // members they set (not the density: the particles' masses hold it)
    const std::pair<const char*, double ::dem::Material::*>
        changeableEntries[] =
    {
        {"youngsModulus", &::dem::Material::youngsModulus},
        {"poissonRatio", &::dem::Material::poissonRatio},
        {"restitution", &::dem::Material::restitution},
        {"slidingFriction", &::dem::Material::slidingFriction},
        {"rollingFriction", &::dem::Material::rollingFriction}
    };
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
            "timeStep", "frozen", "bedBase", "settings", "vtk", "materials",
            "pairs", "walls", "particles", "changeMaterials"
        }
    );
    const dictionary* vd = dict.findDict("vtk");
    if (vd)
    {
        checkKeywords(*vd, {"write", "interval"});
    }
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
    // changeMaterials: each entry's keywords now (its materials are those
    // of the state read, checked when it is); the density never changes
    const dictionary* cm = dict.findDict("changeMaterials");
    if (cm)
    {
        for (const entry& e : *cm)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(*cm)
                    << "Entry " << e.keyword() << " of changeMaterials is not"
                    << " a dictionary: give { youngsModulus ...; } etc. per"
                    << " material" << exit(FatalIOError);
            }
            if (e.dict().found("density"))
            {
                FatalIOErrorInFunction(e.dict())
                    << "changeMaterials/" << e.keyword() << "/density: the"
                    << " density cannot change on particles that exist (their"
                    << " masses hold it); pack the bed again with the new"
                    << " density" << exit(FatalIOError);
            }
            wordList valid;
            for (const auto& c : changeableEntries)
            {
                valid.append(c.first);
            }
            checkKeywords(e.dict(), valid);
        }
    }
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
                    "number", "mass", "diameter", "diameterDistribution",
                    "material", "seed", "velocity", "region", "settle",
                    "writePackedBed"
                }
            );
            readDiameters(*id);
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
    const dem::DiameterDistribution diameters = readDiameters(dict);
    if (dict.found("number") == dict.found("mass"))
    {
        FatalIOErrorInFunction(dict)
            << "Give either number (of particles) or mass (kg, the diameters"
            << " are drawn until the particles have it), not "
            << (dict.found("number") ? "both" : "neither")
            << exit(FatalIOError);
    }
    const label n = dict.getOrDefault<label>("number", 0);
    const scalar mass = dict.getOrDefault<scalar>("mass", 0);
    if (dict.found("number") && n <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "number must be > 0, got " << n << exit(FatalIOError);
    }
    if (dict.found("mass") && !(mass > 0))
    {
        FatalIOErrorInFunction(dict)
            << "mass must be > 0, got " << mass << " kg" << exit(FatalIOError);
    }
    const word matName(dict.get<word>("material"));
    const label seed = dict.get<label>("seed");
    const vector v0(dict.getOrDefault<vector>("velocity", Zero));
    const dictionary& rd = dict.subDict("region");

    std::vector<double> radii;
    try
    {
        const int mat = system_->materialIndex(matName);
        const std::vector<double> d =
            n > 0
          ? dem::drawDiameters(diameters, n, std::uint64_t(seed))
          : dem::drawDiametersForMass
            (
                diameters, mass, system_->material(mat).density,
                std::uint64_t(seed)
            );
        for (const double x : d)
        {
            radii.push_back(0.5*x);
        }
        // the region type (insertionRegion family, insertion/
        // insertionRegions.C) checks its entries and that it lies inside
        // the mesh
        insertionRegion::New(rd, mesh_.bounds())->insert
        (
            *system_, radii, mat, std::uint64_t(seed), v0
        );
    }
    catch (const dem::Error& err)
    {
        FatalIOErrorInFunction(dict)
            << "Insertion: " << err.what() << exit(FatalIOError);
    }
    scalar inserted = 0;    // the particles' mass
    for (const double r : radii)
    {
        inserted += 4.0/3.0*constant::mathematical::pi*r*r*r;
    }
    inserted *= system_->material(system_->materialIndex(matName)).density;
    Info<< "    inserted " << label(radii.size()) << " particles ("
        << inserted << " kg), diameter " << diameters.describe().c_str()
        << ", " << matName << nl;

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


void Foam::lsfb::demCloud::changeMaterials()
{
    // demProperties changeMaterials: a packed bed or restart keeps the
    // materials it was written with; these entries change them (the pair
    // constants follow, libdem System::setMaterialProperties).  Each change
    // is logged; a restart that already holds the value changes nothing.
    const dictionary* cmPtr = dict_.findDict("changeMaterials");
    if (!cmPtr)
    {
        return;
    }
    for (const entry& e : *cmPtr)
    {
        // (its keywords and the density: checkInput)
        const dictionary& md = e.dict();
        try
        {
            const int k = system_->materialIndex(e.keyword());
            const dem::Material was = system_->material(k);
            dem::Material m = was;
            for (const auto& c : changeableEntries)
            {
                md.readIfPresent(c.first, m.*c.second);
            }
            system_->setMaterialProperties(k, m);
            for (const auto& c : changeableEntries)
            {
                if (md.found(c.first))
                {
                    const double a = was.*c.second, b = m.*c.second;
                    Info<< "    changeMaterials: " << e.keyword() << ' '
                        << c.first << ' ' << a << " -> " << b
                        << (a == b ? " (the state read holds it already)" : "")
                        << nl;
                }
            }
        }
        catch (const dem::Error& err)
        {
            FatalIOErrorInFunction(md)
                << "changeMaterials/" << e.keyword() << ": " << err.what()
                << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //

