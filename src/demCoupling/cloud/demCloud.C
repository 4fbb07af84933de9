/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
    demCloud: construction, the DEM advance and the slot bookkeeping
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
    bedBase_(mesh.bounds().min().z()),
    bedBaseSource_(),
    nSnapped_(0),
    vtkWrite_(true),
    vtkInterval_(0),
    lastVtk_(-GREAT),
    dMax_(0),
    dMean_(0)
{
    checkInput(dict_, mesh);
    readVtk();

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

        // So do the time step's guard and the Verlet skin (they change no
        // state).  The others are the file's: the contact laws of a restart
        // or packed bed cannot change, so an entry that differs is an error,
        // not a setting silently ignored
        if (sdPtr)
        {
            const dictionary& sd = *sdPtr;
            const dem::Settings& now = system_->settings();
            try
            {
                scalar x = 0;
                if (sd.readIfPresent("rayleighFraction", x))
                {
                    system_->setRayleighFraction(x);
                }
                if (sd.readIfPresent("skinFraction", x) && x != now.skinFraction)
                {
                    system_->setNeighbourSkins(x, now.innerSkinFraction);
                }
            }
            catch (const dem::Error& err)
            {
                FatalIOErrorInFunction(sd)
                    << "settings: " << err.what() << exit(FatalIOError);
            }
            label reorder = 0;
            word w;
            auto fixed = [&](const word& key, const std::string& given,
                             const std::string& file)
            {
                if (given != file)
                {
                    FatalIOErrorInFunction(sd)
                        << "settings/" << key << " " << given.c_str()
                        << ": the DEM state read (a restart or packed-bed"
                        << " file) holds " << file.c_str() << ", and it"
                        << " cannot change here; remove the entry (or"
                        << " rebuild the bed)" << exit(FatalIOError);
                }
            };
            if (sd.readIfPresent("reorderEvery", reorder))
            {
                fixed
                (
                    "reorderEvery", std::to_string(reorder),
                    std::to_string(now.reorderEvery)
                );
            }
            if (sd.readIfPresent("contactModel", w))
            {
                fixed("contactModel", w, now.contactModel);
            }
            if (sd.readIfPresent("rollingModel", w))
            {
                fixed("rollingModel", w, now.rollingModel);
            }
        }
    }

    changeMaterials();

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

    cells_.setSize(size(), -1);

    locate(true);

    Info<< "    " << nParticles0_ << " particles, all inside the mesh" << nl;
}


Foam::lsfb::demCloud::~demCloud()
{}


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
            system_->wallLoads(true);
            system_->peakOverlapRatio(true);
            system_->advance(dtCFD);
        }
        catch (const dem::Error& err)
        {
            FatalErrorInFunction
                << "DEM advance at t = " << mesh_.time().value() << ": "
                << err.what() << exit(FatalError);
        }
        // the walls' loads over this advance (the same walls on every rank)
        const std::vector<dem::System::WallLoad> loads =
            system_->wallLoads(false);
        wallNames_.setSize(label(loads.size()));
        wallLoads_.setSize(label(loads.size()));
        forAll(wallLoads_, w)
        {
            wallNames_[w] = loads[w].name;
            wallLoads_[w] = vector
            (
                loads[w].force[0], loads[w].force[1], loads[w].force[2]
            );
        }
        Pstream::listCombineGather(wallLoads_, plusEqOp<vector>());
        Pstream::listCombineScatter(wallLoads_);
        peakOverlap_ =
            returnReduce(scalar(system_->peakOverlapRatio(false)), maxOp<scalar>());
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
    // come and gone): carry each particle's cell along, the start of its
    // next location, through the slots libdem reports it had before the
    // advance.  (The coupling's per-particle record travels with the
    // particle in the DEM itself: dem::System::memory.)
    if (frozen_)
    {
        return;     // nothing moved
    }
    const std::vector<int> prev(system_->previousSlots());
    const label n = size();
    labelList newCells(n, -1);
    for (label i = 0; i < n; ++i)
    {
        if (prev[i] >= 0)
        {
            newCells[i] = cells_[prev[i]];
        }
        else if (!decomposition_)
        {
            FatalErrorInFunction
                << "Particle id " << system_->ids()[i] << " appeared during"
                << " the DEM advance" << exit(FatalError);
        }
        // else: arrived from another rank; located from scratch
    }
    cells_.transfer(newCells);
}


// ************************************************************************* //
