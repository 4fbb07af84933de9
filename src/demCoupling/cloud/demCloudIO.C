/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
    demCloud: Output: the time folders' particles and restart, the VTK series, the report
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

Foam::fileName Foam::lsfb::demCloud::restartPath(const word& timeName) const
{
    return mesh_.time().path()/timeName/"dem"/"system.restart";
}


Foam::scalar Foam::lsfb::demCloud::writePvd() const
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

    return entries.empty() ? -GREAT : entries.last().first();
}


void Foam::lsfb::demCloud::readVtk()
{
    const dictionary* vd = dict_.findDict("vtk");
    if (vd)
    {
        vtkWrite_ = vd->getOrDefault<bool>("write", true);
        vd->readIfPresent("interval", vtkInterval_);
        if (vtkInterval_ < 0)
        {
            FatalIOErrorInFunction(*vd)
                << "vtk/interval " << vtkInterval_ << " is negative: give the"
                << " least simulated time between two VTK files [s]"
                << " (0: every write time)" << exit(FatalIOError);
        }
    }

    // A restart goes on with the series on disk: the interval counts from
    // its latest file up to now, and the .pvd lists only files up to now
    lastVtk_ = -GREAT;
    if
    (
        vtkWrite_ && Pstream::master()
     && isDir(mesh_.time().globalPath()/"VTK")
    )
    {
        lastVtk_ = writePvd();
    }
    Pstream::scatter(lastVtk_);
}


bool Foam::lsfb::demCloud::vtkDue() const
{
    if (!vtkWrite_)
    {
        return false;
    }
    const Time& runTime = mesh_.time();
    const scalar t = runTime.value();
    const scalar dt = runTime.deltaTValue();
    // The run's last time (endTime, the monitor's final write one step
    // after convergence, stopAt writeNow) always gets one: the state a run
    // ends in is the one looked at
    if (t + 0.75*dt > runTime.endTime().value())
    {
        return true;
    }
    return t > lastVtk_ + vtkInterval_ - 0.5*dt;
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
    if (!vtkDue())
    {
        return;
    }
    lastVtk_ = runTime.value();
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
