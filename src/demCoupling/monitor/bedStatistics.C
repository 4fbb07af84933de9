/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "bedStatistics.H"
#include "demCoupling.H"
#include "checkKeywords.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

#include "IFstream.H"
#include "wallPolyPatch.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <utility>

namespace
{
    inline double NaN()
    {
        return std::numeric_limits<double>::quiet_NaN();
    }
}

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bedStatistics, 0);
    addToRunTimeSelectionTable(functionObject, bedStatistics, dictionary);
}
}


// * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bedStatistics::bedStatistics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    floor_(-GREAT),
    dz_(0.01),
    percentile_(99),
    finalWindow_(5),
    stopAtConvergence_(true),
    pName_("p"),
    geometryDone_(false),
    area_(0),
    nSlices_(0),
    firstSlice_(0),
    onset_(-1),
    status_("not steady"),
    superficialVelocity_(0),
    stopping_(false),
    ended_(false),
    tests_(0),
    testsWritten_(-1)
{
    read(dict);
}


// * * * * * * * * * * * * * * Member Functions * * * * * * * * * * * * * * //

bool Foam::functionObjects::bedStatistics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);

    lsfb::checkKeywords
    (
        dict,
        {
            // functionObject controls
            "type", "libs", "enabled", "log", "region", "timeStart",
            "timeEnd", "executeControl", "executeInterval", "writeControl",
            "writeInterval",
            // bedStatistics
            "floor", "sliceThickness", "percentile", "minAverage",
            "minBatch", "finalWindow", "batches", "tolerances", "earliestOnset",
            "stopAtConvergence", "p"
        }
    );

    floor_ = dict.getOrDefault<scalar>("floor", -GREAT);
    dz_ = dict.getOrDefault<scalar>("sliceThickness", 0.01);
    percentile_ = dict.getOrDefault<scalar>("percentile", 99);
    settings_.minAverage = dict.getOrDefault<scalar>("minAverage", 2);
    settings_.minBatch = dict.getOrDefault<scalar>("minBatch", 1);
    finalWindow_ = dict.getOrDefault<scalar>("finalWindow", 5);
    settings_.earliestOnset = dict.getOrDefault<scalar>("earliestOnset", 0);
    settings_.batches = dict.getOrDefault<label>("batches", 10);
    stopAtConvergence_ = dict.getOrDefault<bool>("stopAtConvergence", true);
    pName_ = dict.getOrDefault<word>("p", "p");
    if (const dictionary* td = dict.findDict("tolerances"))
    {
        lsfb::checkKeywords(*td, {"porosity", "pressureDrop", "plume"});
        settings_.tolPorosity = td->getOrDefault<scalar>("porosity", 0.003);
        settings_.tolPressureDrop = td->getOrDefault<scalar>("pressureDrop", 0.005);
        settings_.tolPlume = td->getOrDefault<scalar>("plume", 0.1);
    }

    auto positive = [&](const char* key, const scalar v)
    {
        if (!(v > 0))
        {
            FatalIOErrorInFunction(dict)
                << "bedStatistics '" << name() << "': '" << key
                << "' must be > 0, got " << v << exit(FatalIOError);
        }
    };
    positive("sliceThickness", dz_);
    positive("minAverage", settings_.minAverage);
    positive("minBatch", settings_.minBatch);
    positive("finalWindow", finalWindow_);
    positive("tolerances/porosity", settings_.tolPorosity);
    positive("tolerances/pressureDrop", settings_.tolPressureDrop);
    positive("tolerances/plume", settings_.tolPlume);
    if (!(settings_.earliestOnset >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "bedStatistics '" << name() << "': 'earliestOnset' must be"
            << " >= 0 [s], got " << settings_.earliestOnset
            << exit(FatalIOError);
    }
    if (percentile_ <= 0 || percentile_ > 100)
    {
        FatalIOErrorInFunction(dict)
            << "bedStatistics '" << name() << "': 'percentile' must be in"
            << " (0, 100], got " << percentile_ << exit(FatalIOError);
    }
    if (settings_.batches < 2 || settings_.batches > 30)
    {
        FatalIOErrorInFunction(dict)
            << "bedStatistics '" << name() << "': 'batches' must be in"
            << " [2, 30], got " << settings_.batches << exit(FatalIOError);
    }
    return true;
}


Foam::fileName Foam::functionObjects::bedStatistics::outputDir() const
{
    const Time& runTime = time_;
    return
        runTime.globalPath()/functionObject::outputPrefix/name()
       /runTime.timeName(runTime.startTime().value());
}


void Foam::functionObjects::bedStatistics::buildGeometry()
{
    const lsfb::demCoupling& c =
        mesh_.lookupObject<lsfb::demCouplingRef>("demCoupling").coupling();
    if (floor_ == -GREAT)
    {
        floor_ = c.cloud().bedBase();
    }

    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();
    const boundBox& bb = mesh_.bounds();
    const scalar height = bb.max().z() - bb.min().z();

    // Cross-section of a prismatic column: its volume over its height
    area_ = gSum(V)/height;

    // Slices of dz from the floor up to the top, and one below the floor
    // (the particle-free calming zone, where p is the bed's inlet pressure),
    // widened until it holds a cell centre (a coarse mesh's layers may be
    // taller than dz)
    scalar dzBelow = dz_;
    firstSlice_ = 1;
    if (floor_ - dz_ < bb.min().z() - SMALL)
    {
        firstSlice_ = 0;
    }
    else
    {
        for (;;)
        {
            scalar v = 0;
            forAll(C, i)
            {
                if (C[i].z() >= floor_ - dzBelow && C[i].z() < floor_) v += V[i];
            }
            reduce(v, sumOp<scalar>());
            if (v > 0 || floor_ - 2*dzBelow < bb.min().z() - SMALL) break;
            dzBelow *= 2;
        }
    }
    nSlices_ =
        firstSlice_ + label(std::floor((bb.max().z() - floor_)/dz_ + 1e-9));
    if (nSlices_ < firstSlice_ + 3)
    {
        FatalErrorInFunction
            << "bedStatistics '" << name() << "': the column above the"
            << " floor " << floor_ << " m holds fewer than 3 slices of "
            << dz_ << " m" << exit(FatalError);
    }
    sliceOfCell_.setSize(mesh_.nCells());
    sliceV_.setSize(nSlices_, Zero);
    sliceZ_.setSize(nSlices_, Zero);
    forAll(C, i)
    {
        const scalar z = C[i].z();
        const label s =
            z < floor_
          ? ((firstSlice_ == 1 && z >= floor_ - dzBelow) ? 0 : -1)
          : firstSlice_ + label(std::floor((z - floor_)/dz_));
        sliceOfCell_[i] = (s >= 0 && s < nSlices_) ? s : -1;
        if (sliceOfCell_[i] >= 0)
        {
            sliceV_[s] += V[i];
            sliceZ_[s] += V[i]*C[i].z();
        }
    }
    Pstream::listCombineGather(sliceV_, plusEqOp<scalar>());
    Pstream::listCombineScatter(sliceV_);
    Pstream::listCombineGather(sliceZ_, plusEqOp<scalar>());
    Pstream::listCombineScatter(sliceZ_);
    // On cells taller than the slices (a coarse mesh: 12.5 mm layers on
    // 1 cm slices) some slices hold no cell centre and so no pressure: they
    // are dropped, the others keeping their order, so that eq. (37) fits
    // and dP differences only slices that sample the field
    {
        labelList newIndex(nSlices_, -1);
        label nKept = 0, nBelow = 0;
        forAll(sliceV_, s)
        {
            if (sliceV_[s] > 0)
            {
                newIndex[s] = nKept++;
                if (s < firstSlice_) ++nBelow;
            }
        }
        if (nKept < nSlices_)
        {
            forAll(sliceOfCell_, i)
            {
                if (sliceOfCell_[i] >= 0)
                {
                    sliceOfCell_[i] = newIndex[sliceOfCell_[i]];
                }
            }
            scalarField keptV(nKept), keptZ(nKept);
            forAll(sliceV_, s)
            {
                if (newIndex[s] >= 0)
                {
                    keptV[newIndex[s]] = sliceV_[s];
                    keptZ[newIndex[s]] = sliceZ_[s];
                }
            }
            sliceV_.transfer(keptV);
            sliceZ_.transfer(keptZ);
            nSlices_ = nKept;
            firstSlice_ = nBelow;
            if (nSlices_ < firstSlice_ + 3)
            {
                FatalErrorInFunction
                    << "bedStatistics '" << name() << "': only " << nSlices_
                    << " slices of " << dz_ << " m hold a cell centre"
                    << exit(FatalError);
            }
        }
    }
    // Each slice's pressure sits at its cells' mean height (1 cm slices on
    // 8.33 mm cells hold one or two cell layers): fit against that (every
    // slice kept holds a cell)
    sliceZ_ /= sliceV_;

    // Fig. 4's channelling measure: cells within 0.4 R of the axis and the
    // cells on the wall patches (as bin/lsfbBedProfiles)
    isWallCell_.setSize(mesh_.nCells(), false);
    scalar R = 0;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (isA<wallPolyPatch>(pp))
        {
            for (const label c : pp.faceCells())
            {
                isWallCell_[c] = true;
            }
            for (const point& fc : pp.faceCentres())
            {
                R = max(R, std::hypot(fc.x(), fc.y()));
            }
        }
    }
    reduce(R, maxOp<scalar>());
    isCentreCell_.setSize(mesh_.nCells(), false);
    forAll(C, i)
    {
        isCentreCell_[i] = std::hypot(C[i].x(), C[i].y()) < 0.4*R;
    }

    readPrevious();

    if (Pstream::master())
    {
        mkDir(outputDir());
        bedFile_.reset(new OFstream(outputDir()/"bed.dat"));
        bedFile_()
            << "# bedStatistics: floor " << floor_ << " m, area " << area_
            << " m2, slices " << dz_ << " m, bed top: " << percentile_
            << "th percentile of z + r" << nl
            << "# centreToWall: Uz within 0.4 R over Uz of the wall cells, 1 cm"
            << " about mid-bed (Fig. 4); floorLoad: the particles' downward"
            << " force on the wall 'floating' over the buoyant weight (eq. 35"
            << " times the area); wallLoad: the same on the other walls (the"
            << " column's friction), both averaged over the DEM sub-steps;"
            << " plume: the m = 1 azimuthal mode of vz of the particles at"
            << " 0.1-0.6 H, 2 |<vz (r/R) exp(i theta)>| (m/s)" << nl
            << "# time bedHeight epsHeight(eq36) epsSlope(eq37) dP(Pa)"
            << " dPeq35(Pa) centreToWall floorLoad wallLoad plume(m/s)"
            << endl;
    }
    geometryDone_ = true;
}


void Foam::functionObjects::bedStatistics::readPrevious()
{
    // A restarted run continues the series of the run it continues: the
    // rows of postProcessing/<name>/*/bed.dat up to this run's start time
    const fileName dir(time_.globalPath()/functionObject::outputPrefix/name());
    const scalar tStart = time_.startTime().value();
    const scalar tol = 0.5*time_.deltaTValue();
    std::vector<std::array<double, 10>> rows;
    for (const fileName& sub : readDir(dir, fileName::DIRECTORY))
    {
        IFstream is(dir/sub/"bed.dat");
        if (!is.good())
        {
            continue;
        }
        string line;
        while (is.getLine(line))
        {
            if (line.empty() || line[0] == '#')
            {
                continue;
            }
            std::istringstream ls(line);
            std::array<double, 10> r;
            r[6] = r[7] = r[8] = r[9] = NaN();
            bool ok = true;
            for (std::size_t k = 0; k < r.size(); ++k)
            {
                std::string tok;
                if (!(ls >> tok))
                {
                    // files without the centre/wall, load or plume columns
                    ok = (k >= 6);
                    break;
                }
                r[k] = std::strtod(tok.c_str(), nullptr);
            }
            if (ok && r[0] < tStart + tol)
            {
                rows.push_back(r);
            }
        }
    }
    std::sort
    (
        rows.begin(), rows.end(),
        [](const std::array<double, 10>& a, const std::array<double, 10>& b)
        {
            return a[0] < b[0];
        }
    );
    for (const std::array<double, 10>& r : rows)
    {
        if (!t_.empty() && r[0] < t_.back() + tol)
        {
            continue;   // the same time in two folders
        }
        t_.push_back(r[0]);
        H_.push_back(r[1]);
        epsHeight_.push_back(r[2]);
        epsSlope_.push_back(r[3]);
        dP_.push_back(r[4]);
        dP35_.push_back(r[5]);
        centreToWall_.push_back(r[6]);
        floorLoad_.push_back(r[7]);
        wallLoad_.push_back(r[8]);
        plume_.push_back(r[9]);
        update(true);
    }

    // The series for the whole run, reserved now: the monitor's memory is
    // then flat (no capacity doubling part-way through a long run; 80 bytes
    // per coupling step), up to 500,000 steps beyond which they grow as usual
    {
        const scalar dt = time_.deltaTValue();
        const scalar steps =
            dt > 0 ? (time_.endTime().value() - time_.value())/dt + 2 : 0;
        const std::size_t n =
            t_.size() + std::size_t(std::min(std::max(steps, scalar(0)), scalar(5e5)));
        for
        (
            std::vector<double>* v :
            {
                &t_, &H_, &epsHeight_, &epsSlope_, &dP_, &dP35_,
                &centreToWall_, &floorLoad_, &wallLoad_, &plume_
            }
        )
        {
            v->reserve(n);
        }
    }
    if (!t_.empty())
    {
        Info<< type() << ' ' << name() << ": continues " << label(t_.size())
            << " samples up to t = " << t_.back() << " s";
        if (onset_ >= 0)
        {
            Info<< " (pseudo-steady from " << onset_ << " s)";
        }
        Info<< endl;
    }
}


void Foam::functionObjects::bedStatistics::update(const bool replay)
{
    // Tested every 50 samples (the batch of the onset rule)
    if (t_.size() % 50 != 0)
    {
        return;
    }
    ++tests_;
    namespace ss = lsfb::steadyState;
    const double t = t_.back();

    // The decision (ss::monitorTest, shared with test/bedStatistics/replay):
    // the onset, the end of the bed height's transient with no trend
    // since, then after minAverage convergence: every standard error below
    // its tolerance from a trusted estimate, no answer drifting beyond its
    // tolerance across the window, no one-sided plume growing by more than
    // tolerances/plume of the superficial velocity (Beetstra's alumina bed
    // at 60 L/min: a plume growing to 11 cm/s bent eq. 37 by 0.009 in a
    // window whose bed height was steady), batches of >= minBatch seconds
    const word before(status_);
    const ss::monitorState st = ss::monitorTest
    (
        series(), settings(), superficialVelocity_, time_.deltaTValue(),
        onset_ >= 0 ? ss::indexAt(t_, onset_) : std::size_t(-1)
    );
    if (!st.steady)
    {
        if (onset_ >= 0 && !replay)
        {
            Log << type() << ' ' << name() << ": the bed height is not"
                << " steady at t = " << t << " s (transient or drift);"
                << " the averaging waits" << endl;
        }
        onset_ = -1;
        status_ = "not steady";
        return;
    }
    const scalar onsetBefore = onset_;
    onset_ = t_[st.onset];
    if (status_ == "not steady")
    {
        status_ = "not converged";
    }
    if (!replay && (onsetBefore < 0 || before == "not steady"))
    {
        Log << type() << ' ' << name() << ": pseudo-steady from t = "
            << onset_ << " s (end of the bed height's transient, MSER;"
            << " no trend since)" << endl;
    }
    if (replay || stopping_ || !st.averaging)
    {
        return;
    }

    untested_ = st.v.untested;
    why_ = st.v.converged ? "" : st.v.why;
    // the log says what holds the answer back whenever that changes (the
    // reason up to its first number: not at every test)
    const std::string key(why_.substr(0, why_.find_first_of("0123456789")));
    if (!why_.empty() && key != whyLogged_)
    {
        Log << type() << ' ' << name() << ": not converged at t = " << t
            << " s: " << why_.c_str() << endl;
    }
    whyLogged_ = key;
    if (!why_.empty())
    {
        status_ = "not converged";
    }
    else
    {
        status_ = "converged";
        if (stopAtConvergence_)
        {
            stopping_ = true;
            if (log)
            {
                Info<< type() << ' ' << name() << ": converged at t = "
                    << t << " s; ";
                logState(Info);
                Info<< "    stopping the run (stopAtConvergence):"
                    << " one more step, then a final write" << endl;
            }
            // One more coupling step, written by the solver (fields and
            // particles together), then the loop ends
            Time& runTime = const_cast<Time&>(time_);
            runTime.setEndTime(t + 1.5*runTime.deltaTValue());
            runTime.writeOnce();
        }
    }
}


Foam::lsfb::steadyState::bedSeries
Foam::functionObjects::bedStatistics::series() const
{
    return {&t_, &H_, &epsHeight_, &epsSlope_, &dP_, &plume_};
}


bool Foam::functionObjects::bedStatistics::execute()
{
    if (!mesh_.foundObject<lsfb::demCouplingRef>("demCoupling"))
    {
        FatalErrorInFunction
            << "bedStatistics '" << name() << "' needs the particles of"
            << " lsfbDemFoam (no demCoupling in the mesh registry)"
            << exit(FatalError);
    }
    if (!geometryDone_)
    {
        buildGeometry();
    }
    const lsfb::demCoupling& c =
        mesh_.lookupObject<lsfb::demCouplingRef>("demCoupling").coupling();
    const lsfb::demCloud& cloud = c.cloud();

    // Particles: mass, solid volume, bed top
    const scalar M = cloud.totalMass();
    const scalar Vs = cloud.totalVolume();
    if (!(M > 0) || !(Vs > 0))
    {
        return true;
    }
    const scalar rhoP = M/Vs;
    const scalar rhoF = c.rho();
    const scalar g = mag(c.g());
    const scalar H = cloud.bedTop(percentile_) - floor_;

    // Pressure on the slices
    const volScalarField& p = mesh_.lookupObject<volScalarField>(pName_);
    const scalar pScale =
        (p.dimensions() == dimPressure/dimDensity) ? rhoF : 1;
    scalarField pz(nSlices_, Zero);
    const scalarField& V = mesh_.V();
    forAll(p, i)
    {
        const label s = sliceOfCell_[i];
        if (s >= 0)
        {
            pz[s] += V[i]*p[i];
        }
    }
    Pstream::listCombineGather(pz, plusEqOp<scalar>());
    Pstream::listCombineScatter(pz);
    forAll(pz, s)
    {
        pz[s] = pScale*pz[s]/sliceV_[s];
    }

    const scalar dP35 = M*(rhoP - rhoF)*g/(rhoP*area_);
    const scalar dP = pz[0] - pz[nSlices_ - 1];
    const scalar epsH = H > 0 ? 1 - M/(rhoP*area_*H) : NaN();

    // eq. (37): slope of the slices above the floor until p has fallen by
    // 0.9 of the eq. 35 drop (at least 3 slices)
    label k = 0;
    while
    (
        firstSlice_ + k < nSlices_
     && pz[0] - pz[firstSlice_ + k] <= 0.9*dP35
    )
    {
        ++k;
    }
    k = min(max(k, label(3)), nSlices_ - firstSlice_);
    scalar zm = 0, pm = 0;
    for (label j = 0; j < k; ++j)
    {
        zm += sliceZ_[firstSlice_ + j];
        pm += pz[firstSlice_ + j];
    }
    zm /= k;
    pm /= k;
    scalar Szz = 0, Szp = 0;
    for (label j = 0; j < k; ++j)
    {
        const scalar dzj = sliceZ_[firstSlice_ + j] - zm;
        Szz += dzj*dzj;
        Szp += dzj*(pz[firstSlice_ + j] - pm);
    }
    const scalar slope = Szz > 0 ? -Szp/Szz : 0;
    const scalar epsSlope = 1 - slope/((rhoP - rhoF)*g);

    // Centre-to-wall interstitial velocity at the middle of the bed (Fig. 4)
    scalar cw = NaN();
    if (mesh_.foundObject<volVectorField>("U"))
    {
        const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
        const scalar zMid = floor_ + 0.5*H;
        const vectorField& C = mesh_.C();
        scalar uc = 0, vc = 0, uw = 0, vw = 0;
        forAll(C, i)
        {
            if (mag(C[i].z() - zMid) <= dz_)
            {
                if (isCentreCell_[i])
                {
                    uc += V[i]*U[i].z();
                    vc += V[i];
                }
                else if (isWallCell_[i])
                {
                    uw += V[i]*U[i].z();
                    vw += V[i];
                }
            }
        }
        reduce(uc, sumOp<scalar>());
        reduce(vc, sumOp<scalar>());
        reduce(uw, sumOp<scalar>());
        reduce(vw, sumOp<scalar>());
        if (vc > 0 && vw > 0 && mag(uw) > SMALL)
        {
            cw = (uc/vc)/(uw/vw);
        }
    }

    // The walls' loads (the mean over the last DEM advance): the part of
    // the bed's buoyant weight that rests on the floor and the column
    // instead of the fluid (a bed not fully fluidized)
    scalar floorLoad = NaN(), wallLoad = 0;
    const scalar Wb = dP35*area_;
    forAll(cloud.wallLoads(), w)
    {
        const scalar down = -cloud.wallLoads()[w].z()/Wb;
        if (cloud.wallNames()[w] == "floating")
        {
            floorLoad = down;
        }
        else
        {
            wallLoad += down;
        }
    }
    if (cloud.wallLoads().empty())
    {
        wallLoad = NaN();
    }

    // The one-sided plume: 2 |<vz (r/R) exp(i theta)>| over the particles
    // at 0.1-0.6 H (r cos(theta) = x, r sin(theta) = y: no angle needed)
    scalar plume = NaN();
    {
        const std::vector<dem::Vec3>& pos = cloud.system().positions();
        const std::vector<dem::Vec3>& vel = cloud.system().velocities();
        const scalar z0 = floor_ + 0.1*H, z1 = floor_ + 0.6*H;
        scalar sc = 0, ss = 0;
        label n = 0;
        for (label i = 0; i < cloud.size(); ++i)
        {
            const scalar z = pos[i].z();
            if (z >= z0 && z < z1)
            {
                sc += vel[i].z()*pos[i].x();
                ss += vel[i].z()*pos[i].y();
                ++n;
            }
        }
        reduce(sc, sumOp<scalar>());
        reduce(ss, sumOp<scalar>());
        reduce(n, sumOp<label>());
        const scalar Rcol = std::sqrt(area_/constant::mathematical::pi);
        if (n > 0)
        {
            plume = 2*std::hypot(sc, ss)/(n*Rcol);
        }
    }

    // The superficial velocity: the inflow of eps_f U through the boundary
    // (alphaPhi) over the column's cross-section (the plume's tolerance)
    if (mesh_.foundObject<surfaceScalarField>("alphaPhi"))
    {
        const surfaceScalarField& alphaPhi =
            mesh_.lookupObject<surfaceScalarField>("alphaPhi");
        scalar inflow = 0;
        forAll(alphaPhi.boundaryField(), patchi)
        {
            for (const scalar f : alphaPhi.boundaryField()[patchi])
            {
                inflow -= min(f, scalar(0));
            }
        }
        reduce(inflow, sumOp<scalar>());
        superficialVelocity_ = inflow/area_;
    }

    const scalar t = time_.value();
    t_.push_back(t);
    centreToWall_.push_back(cw);
    floorLoad_.push_back(floorLoad);
    wallLoad_.push_back(wallLoad);
    plume_.push_back(plume);
    H_.push_back(H);
    epsHeight_.push_back(epsH);
    epsSlope_.push_back(epsSlope);
    dP_.push_back(dP);
    dP35_.push_back(dP35);

    if (Pstream::master())
    {
        bedFile_()
            << t << ' ' << H << ' ' << epsH << ' ' << epsSlope << ' '
            << dP << ' ' << dP35 << ' ' << cw << ' ' << floorLoad << ' '
            << wallLoad << ' ' << plume << endl;
    }

    update(false);
    return true;
}


std::size_t Foam::functionObjects::bedStatistics::answerStart() const
{
    namespace ss = lsfb::steadyState;
    if (t_.empty())
    {
        return 0;
    }
    if (onset_ >= 0)
    {
        return ss::indexAt(t_, onset_);
    }
    // a run that ended before the bed was steady: its last finalWindow
    // seconds, as the paper averaged its runs (sec. 4)
    if (ended_ && t_.back() - t_.front() >= finalWindow_*(1 - 1e-9))
    {
        return ss::indexAt(t_, t_.back() - finalWindow_*(1 - 1e-9));
    }
    return t_.size();
}


Foam::lsfb::steadyState::estimate
Foam::functionObjects::bedStatistics::answer
(
    const std::vector<double>& x,
    const std::size_t i0
) const
{
    namespace ss = lsfb::steadyState;
    // the quantity's tolerance as the convergence test has it
    // (ss::monitorQuantities); the other series (centre/wall, loads) have
    // none: never trusted by their spread, not part of the convergence
    double tol = 0;
    for
    (
        const ss::quantity& q
      : ss::monitorQuantities(series(), i0, settings(), superficialVelocity_)
    )
    {
        if (q.x == &x && q.tolSE >= 0)
        {
            tol = q.tolDrift;
        }
    }
    return ss::steadyMean(x, i0, settings_.batches, &t_, tol);
}


void Foam::functionObjects::bedStatistics::logState(Ostream& os) const
{
    namespace ss = lsfb::steadyState;
    const std::size_t i0 = answerStart();
    if (i0 >= t_.size())
    {
        if (t_.back() < settings_.earliestOnset)
        {
            os  << "not averaging yet (no window starts before"
                << " earliestOnset " << settings_.earliestOnset << " s)" << nl;
            return;
        }
        os  << "not steady yet (the bed height's transient is not over)"
            << nl;
        return;
    }
    const ss::estimate eS = answer(epsSlope_, i0);
    const ss::estimate eH = answer(epsHeight_, i0);
    const ss::estimate eP = answer(dP_, i0);
    if (onset_ < 0)
    {
        os  << "its last " << finalWindow_ << " s (finalWindow; the bed"
            << " height moved by "
            << ss::trend(t_, H_, i0, settings_.batches).b*(t_.back() - t_[i0])
            << " m across them)," << nl;
    }
    os  << "averaged over [" << t_[i0] << ", " << t_.back() << "] s:" << nl
        << "    eps eq. 37 " << eS.mean << " +- " << eS.se
        << ", eps eq. 36 " << eH.mean << " +- " << eH.se
        << ", dP " << eP.mean << " +- " << eP.se << " Pa (eq. 35 "
        << dP35_.back() << " Pa)" << nl;
}


void Foam::functionObjects::bedStatistics::writeSteady() const
{
    if (!Pstream::master() || !geometryDone_ || t_.empty())
    {
        return;
    }
    namespace ss = lsfb::steadyState;

    OFstream os(outputDir()/"steady.dat");
    os  << "# bedStatistics '" << name() << "': the pseudo-steady answer"
        << nl
        << "# onset: end of the bed height's transient by MSER (batch means"
        << " of 50 samples, White 1997), the window from it having no trend"
        << " (|b W| <= max(t SE(b) W, tol_H), t = t(0.975, B - 2), tol_H ="
        << " tol_eps H/(1 - eps))" << nl
        << "# means from the onset on; standard errors by " << settings_.batches
        << " batch means (halfWidth95 = t(0.975, B-1) SE) where every batch"
        << " holds >= 5 tau_int, else from the integrated autocorrelation"
        << " time over the window, SE^2 = 2 tau_u var/n with tau_u = tau_int"
        << " plus twice its error (Madras-Sokal), trusted once n >= 10 tau_int;"
        << " else the spread, SE = sd over the window, trusted where the"
        << " window has no trend beyond the tolerance (not a 95 % interval:"
        << " halfWidth95 = 1.96 SE)" << nl
        << "status      " << status_ << nl
        << "onset       " << onset_ << nl
        << "tEnd        " << t_.back() << nl;
    if (settings_.earliestOnset > 0)
    {
        os  << "# no window starts before earliestOnset [s]" << nl
            << "earliestOnset " << settings_.earliestOnset << nl;
    }
    os
        << "tolerances  porosity " << settings_.tolPorosity << " pressureDrop "
        << settings_.tolPressureDrop << " plume " << settings_.tolPlume << nl
        << "# superficial velocity [m/s] (the inflow over the column's"
        << " cross-section; the plume's drift tolerance is tolerances/plume"
        << " times it)" << nl
        << "superficialVelocity " << superficialVelocity_ << nl;
    if (!why_.empty() && status_ != "converged")
    {
        os  << "# what held the answer back at the last test" << nl
            << "holdsBack   " << why_.c_str() << nl;
    }
    if (!untested_.empty())
    {
        os  << "# drift not tested (values that are not finite in the"
            << " window: a column an older bed.dat lacks)" << nl
            << "driftUntested " << untested_.c_str() << nl;
    }
    const std::size_t i0 = answerStart();
    if (i0 >= t_.size())
    {
        return;
    }
    if (onset_ < 0)
    {
        os  << "# not steady when the run ended: the means below are over its"
            << " last " << finalWindow_ << " s (finalWindow; the paper's"
            << " averaging), not a pseudo-steady answer" << nl;
    }
    os  << "window      " << t_[i0] << ' ' << t_.back() << nl
        << "# quantity mean se halfWidth95 lag1(batch means) samples"
        << " batchSize tauInt(s) method trusted; drift: the straight-line"
        << " change of bedHeight, epsHeight, epsSlope and dP across the window"
        << nl;
    const double dt = time_.deltaTValue();
    auto row = [&](const char* key, const std::vector<double>& x)
    {
        const ss::estimate e = answer(x, i0);
        os  << key << ' ' << e.mean << ' ' << e.se << ' ' << e.halfWidth95
            << ' ' << e.lag1 << ' ' << label(e.samples) << ' '
            << label(e.batchSize) << ' ' << e.tau*dt << ' ' << e.method
            << ' ' << (e.trusted ? "yes" : "no") << nl;
    };
    row("bedHeight", H_);
    row("epsHeight", epsHeight_);
    row("epsSlope", epsSlope_);
    row("dP", dP_);
    row("centreToWall", centreToWall_);
    row("floorLoad", floorLoad_);
    row("wallLoad", wallLoad_);
    row("plume", plume_);
    os  << "dPeq35 " << dP35_.back() << nl;
    // how far each answer moved across its window (the straight-line fit's
    // change): a mean of a quantity that still drifts is only as good as
    // its drift, whatever its standard error
    {
        const double W = t_.back() - t_[i0];
        os  << "drift";
        for
        (
            const auto& q :
            {
                std::make_pair("bedHeight", &H_),
                std::make_pair("epsHeight", &epsHeight_),
                std::make_pair("epsSlope", &epsSlope_),
                std::make_pair("dP", &dP_),
                std::make_pair("plume", &plume_)
            }
        )
        {
            os  << ' ' << q.first << ' ' << ss::trend(t_, *q.second, i0, settings_.batches).b*W;
        }
        os  << nl;
    }
}


bool Foam::functionObjects::bedStatistics::write()
{
    // steady.dat changes with a test (every 50 samples); at the end of the
    // run, end() writes the final answer whatever the last test
    if (tests_ != testsWritten_)
    {
        writeSteady();
        testsWritten_ = tests_;
    }
    return true;
}


bool Foam::functionObjects::bedStatistics::end()
{
    const bool first = !ended_;
    ended_ = true;      // the final window's means, where the bed is not steady
    writeSteady();
    if (log && first)
    {
        Info<< type() << ' ' << name() << ": end of run at t = "
            << (t_.empty() ? time_.value() : t_.back()) << " s: "
            << status_;
        if (status_ != "converged")
        {
            Info<< " (the end time came first)";
        }
        Info<< "; ";
        logState(Info);
        Info<< endl;
    }
    return true;
}


// ************************************************************************* //
