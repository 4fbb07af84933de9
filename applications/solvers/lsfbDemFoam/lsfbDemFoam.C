/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Application
    lsfbDemFoam

Description
    Unresolved CFD-DEM solver for liquid-solid fluidized beds: PIMPLE on the
    volume-averaged Navier-Stokes equations (VANS model A or B, Ferreira et
    al. 2023 eqs. 10-15) coupled to libdem through libdemCoupling.

    One time step = one coupling interval dt_CFD (controlDict deltaT):
      1. coupling: forces on the particles, DEM sub-steps of dt_DEM
         (advance(dt_CFD)), void fraction, particle -> fluid source;
      2. PIMPLE: momentum with the implicit drag, pressure with the void
         fraction in continuity (d(eps)/dt on by default, switchable in
         couplingProperties: ddtVoidFraction).
    Time scheme: Euler (BDF1) as in the paper.

    Pressure: p is kinematic [m2/s2] and excludes the hydrostatic part,
    p = (p_total - rho_f g.x)/rho_f; the buoyancy acts on the particles
    explicitly (eq. 18).  The total bed pressure drop rho_f (p_in - p_out)
    then equals M (rho_p - rho_f) g/(rho_p A) (eq. 35) in a fluidized bed.

    Writes at each write time U, p, phi, voidFraction, Fpf (force of the
    fluid on the particles per unit volume, N/m3), the particles as an
    OpenFOAM cloud (lagrangian/demCloud), an exact DEM restart
    (<time>/dem/system.restart) and VTK/demCloud_<time>.vtp + demCloud.pvd.
    Restarts from any write time (startFrom latestTime etc.).

    Log per step: time, particles, DEM/coupling/CFD wall time, continuity
    error, bed height, ETA; the same values as a table, with the particle
    mass and the memory, in postProcessing/lsfbDemFoam/<startTime>/run.dat.

Usage
    lsfbDemFoam [-case dir]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "demCoupling.H"
#include "gravityMeshObject.H"
#include "fvOptions.H"
#include "IFstream.H"
#include "OFstream.H"
#include "memInfo.H"

#include <malloc.h>

#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

std::string hms(const double s)
{
    const long t = long(s + 0.5);
    char buf[64];
    std::snprintf
    (
        buf, sizeof(buf), "%ld:%02ld:%02ld", t/3600, (t/60)%60, t%60
    );
    return std::string(buf);
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Unresolved CFD-DEM solver for liquid-solid fluidized beds"
        " (VANS model A/B + libdem)"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "setAsideIncompleteTimes.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"
    scalar sumLocalContErr = 0;

    // The coupling interval is deltaT: fixed, a multiple of dt_DEM
    if (runTime.controlDict().getOrDefault<bool>("adjustTimeStep", false))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "adjustTimeStep must be off: deltaT is the coupling interval"
            << " dt_CFD, a fixed multiple of dt_DEM"
            << exit(FatalIOError);
    }
    coupling.cloud().checkCouplingStep
    (
        runTime.deltaTValue(), runTime.controlDict()
    );

    const bool modelA = (coupling.model() == lsfb::vansModel::A);

    coupling.report(Info);
    #include "reportFlowRates.H"
    Info<< "Coupling interval dt_CFD = " << runTime.deltaTValue() << " s = "
        << label(std::round(runTime.deltaTValue()/coupling.cloud().timeStep()))
        << " DEM steps" << nl
        << "Pressure p: kinematic, without hydrostatics;"
        << " Pa = rho_f * p (rho_f = " << rhoFluid.value() << ")" << nl
        << endl;

    using clock = std::chrono::steady_clock;
    const auto tStart = clock::now();
    const scalar simStart = runTime.value();
    scalar sumDEM = 0, sumCoupling = 0, sumCFD = 0;
    // the DEM's counters and clocks before the time loop (the restart file
    // carries the rebuilds on; a packing or settling at set-up is not this
    // loop's): the summary gives the loop's share
    const std::uint64_t rebuildsStart =
        coupling.cloud().system().stats().neighbourRebuilds;
    const dem::Timings timingsStart = coupling.cloud().system().timings();
    #include "runStatistics.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl;

        // Exact restarts: an inletOutlet outlet keeps its inflow/outflow
        // switch (valueFraction) from its last update, which a restart
        // does not store, and the explicit terms (grad U in the forces and
        // the viscous stress) see it through the patch gradient.  Update
        // the conditions from the current flux first, so a step depends
        // only on the written state.
        U.boundaryFieldRef().updateCoeffs();
        U.correctBoundaryConditions();

        // 1. Coupling: forces, DEM, void fraction, momentum source
        coupling.evolve(U, p);

        epsf = fvc::interpolate(eps);
        alphaPhi = epsf*phi;

        // 2. PIMPLE
        const auto tCFD0 = clock::now();
        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }

        #include "vansContinuityErrs.H"
        const scalar wallCFD =
            std::chrono::duration<double>(clock::now() - tCFD0).count();

        // The last step is always written (fluid, particles, DEM restart):
        // an end time off the write grid would otherwise lose the state the
        // run ends in (up to a write interval of work)
        const bool lastStep =
            runTime.value()
          > runTime.endTime().value() - 0.5*runTime.deltaTValue();
        if (lastStep && !runTime.writeTime())
        {
            runTime.writeNow();
        }
        else
        {
            runTime.write();
        }
        if (runTime.writeTime())
        {
            coupling.write();
        }

        // 3. Log
        const scalar wDEM = coupling.wallDEM();
        const scalar wCpl = coupling.wallCoupling();
        sumDEM += wDEM;
        sumCoupling += wCpl;
        sumCFD += wallCFD;
        const scalar wStep = wDEM + wCpl + wallCFD;
        const double elapsed =
            std::chrono::duration<double>(clock::now() - tStart).count();
        const scalar done = runTime.value() - simStart;
        const scalar left = runTime.endTime().value() - runTime.value();
        const double eta = (done > 0) ? elapsed*left/done : 0;

        Info<< "    particles " << coupling.cloud().globalSize()
            << "  wall DEM " << wDEM << " s, coupling " << wCpl
            << " s, CFD " << wallCFD << " s ("
            << label(100*wDEM/max(wStep, SMALL)) << "/"
            << label(100*wCpl/max(wStep, SMALL)) << "/"
            << label(100*wallCFD/max(wStep, SMALL)) << " %)" << nl;
        if (Pstream::parRun())
        {
            Info<< "    ranks " << Pstream::nProcs() << ": ghosts "
                << returnReduce(coupling.cloud().nGhosts(), sumOp<label>())
                << ", migrated "
                << returnReduce
                   (
                       label(coupling.cloud().system().stats().migrated),
                       sumOp<label>()
                   )
                << " since the start" << nl;
        }
        const scalar height = coupling.cloud().bedHeight();
        {
            // the row of run.dat (global values; collective on every rank)
            const label nGlobal = coupling.cloud().globalSize();
            const scalar mass = coupling.cloud().totalMass();
            const scalar epsMin = gMin(eps.primitiveField());
            const scalar epsMax = gMax(eps.primitiveField());
            const label ghosts =
                returnReduce(coupling.cloud().nGhosts(), sumOp<label>());
            const label migrated = returnReduce
            (
                label(coupling.cloud().system().stats().migrated),
                sumOp<label>()
            );
            const scalar rss = runMemory.update().rss()/1024.0;
            const scalar rssMax = returnReduce(rss, maxOp<scalar>());
            const scalar rssSum = returnReduce(rss, sumOp<scalar>());
            // what the program holds on the heap (glibc's count over all
            // arenas: in use, plus mmapped blocks), and of it the DEM's
            // containers by capacity: a climb of the first that the second
            // does not explain is a leak, the resident set also moving with
            // the allocator's free pages
            const struct mallinfo2 heap = mallinfo2();
            const scalar heapMax = returnReduce
            (
                scalar(heap.uordblks + heap.hblkhd)/1048576.0, maxOp<scalar>()
            );
            const scalar demHeldMax = returnReduce
            (
                scalar(coupling.cloud().system().heldBytes())/1048576.0,
                maxOp<scalar>()
            );
            const scalar peakOverlap = coupling.cloud().peakOverlapRatio();
            const scalar kinetic = coupling.cloud().kineticEnergy();
            // the DEM's own counts: its neighbour-list rebuilds since this
            // run's start (the largest rank's: a rebuild is collective) and
            // the particle-particle contacts now (summed over the ranks: a
            // pair across two ranks counts on both)
            const dem::Stats& demStats = coupling.cloud().system().stats();
            const label rebuilds = returnReduce
            (
                label(demStats.neighbourRebuilds), maxOp<label>()
            );
            const label contacts =
                returnReduce(label(demStats.contacts), sumOp<label>());
            if (runStatsFile.valid())
            {
                runStatsFile()
                    << runTime.timeName() << ' ' << nGlobal << ' ' << mass
                    << ' ' << height << ' ' << epsMin << ' ' << epsMax
                    << ' ' << sumLocalContErr << ' ' << cumulativeContErr
                    << ' ' << wDEM << ' ' << wCpl << ' ' << wallCFD
                    << ' ' << ghosts << ' ' << migrated << ' ' << rssMax
                    << ' ' << rssSum << ' ' << heapMax << ' ' << demHeldMax
                    << ' ' << peakOverlap << ' ' << kinetic
                    << ' ' << rebuilds << ' ' << contacts << endl;
            }
            // Hertz's law is a small-strain law; a contact this deep means a
            // time step that lets particles run into each other between
            // steps (or a bed squeezed far beyond its weight): said once
            if (peakOverlap > overlapWarning && !overlapWarned)
            {
                overlapWarned = true;
                WarningInFunction
                    << "a contact overlaps by " << peakOverlap
                    << " of the particle diameter at t = " << runTime.timeName()
                    << " s (more than " << overlapWarning << "): dt_DEM = "
                    << coupling.cloud().timeStep() << " s may be too large"
                    << " for the contacts (constant/demProperties timeStep);"
                    << " run.dat column peakOverlapRatio has it every step"
                    << endl;
            }
        }
        Info
            << "    bed height " << height << " m"
            << "  eps [" << gMin(eps.primitiveField()) << ", "
            << gMax(eps.primitiveField()) << "]"
            << "  elapsed " << hms(elapsed).c_str() << "  ETA " << hms(eta).c_str()
            << nl << endl;
    }

    const double elapsed =
        std::chrono::duration<double>(clock::now() - tStart).count();
    const scalar simulated = runTime.value() - simStart;
    const scalar tot = max(sumDEM + sumCoupling + sumCFD, SMALL);
    const label n = coupling.cloud().globalSize();
    const scalar nSub = simulated/coupling.cloud().timeStep();

    Info<< "Summary: simulated " << simulated << " s in " << elapsed
        << " s wall = " << elapsed/max(simulated, SMALL)
        << " s wall per simulated second" << nl
        << "    split DEM " << sumDEM << " s (" << 100*sumDEM/tot
        << " %), coupling " << sumCoupling << " s ("
        << 100*sumCoupling/tot << " %), CFD " << sumCFD << " s ("
        << 100*sumCFD/tot << " %)" << nl
        << "    DEM particle-steps per second "
        << (sumDEM > 0 ? n*nSub/sumDEM : 0) << nl;
    {
        // where the DEM's time goes (the slowest rank's share of each part):
        // a bed whose particles move fast rebuilds its neighbour lists often,
        // a dense one has many contacts
        const dem::System& sys = coupling.cloud().system();
        dem::Timings tm = sys.timings();
        tm.pairs -= timingsStart.pairs;
        tm.walls -= timingsStart.walls;
        tm.neighbour -= timingsStart.neighbour;
        tm.integrate -= timingsStart.integrate;
        const std::uint64_t rebuilds =
            sys.stats().neighbourRebuilds - rebuildsStart;
        // contact pairs, each touching two particles (summed over the ranks,
        // as run.dat's: a pair across two ranks counts on both)
        const scalar contacts =
            returnReduce(scalar(sys.stats().contacts), sumOp<scalar>());
        Info<< "    DEM parts: contact pairs "
            << returnReduce(tm.pairs, maxOp<scalar>()) << " s, walls "
            << returnReduce(tm.walls, maxOp<scalar>()) << " s, neighbour lists "
            << returnReduce(tm.neighbour, maxOp<scalar>()) << " s ("
            << label(rebuilds) << " rebuilds, one every "
            << (rebuilds > 0 ? nSub/scalar(rebuilds) : nSub) << " steps),"
            << " integration " << returnReduce(tm.integrate, maxOp<scalar>())
            << " s; contacts per particle at the end "
            << 2*contacts/max(scalar(n), scalar(1)) << nl;
    }
    if (Pstream::parRun())
    {
        // the halo: ghost refreshes, migrations, ghost selection, and the
        // waits for the neighbours in them (load imbalance shows here)
        const dem::System& sys = coupling.cloud().system();
        const scalar halo = sys.timings().halo;
        const label nOwn = coupling.cloud().size();
        const label nGh = coupling.cloud().nGhosts();
        Info<< "    ranks " << Pstream::nProcs() << ": DEM halo (ghosts,"
            << " migration, waits) " << returnReduce(halo, minOp<scalar>())
            << " - " << returnReduce(halo, maxOp<scalar>()) << " s per rank"
            << " (" << 100*returnReduce(halo, maxOp<scalar>())/max(sumDEM, SMALL)
            << " % of the DEM at most); particles per rank "
            << returnReduce(nOwn, minOp<label>()) << " - "
            << returnReduce(nOwn, maxOp<label>()) << ", ghosts per rank "
            << returnReduce(nGh, minOp<label>()) << " - "
            << returnReduce(nGh, maxOp<label>()) << nl;
    }
    Info<< endl;

    Info<< "End\n" << endl;

    return 0;
}
