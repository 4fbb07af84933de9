// The run's statistics, one row per coupling step, for the tests and the
// post-processing to read (instead of the log text):
//   postProcessing/lsfbDemFoam/<startTime>/run.dat
// A restart opens a new folder named by its start time; a reader takes each
// folder's rows up to the next folder's start (bin/lsfbFoamIO.py,
// read_run_statistics).  Written by the master; parallel values are global
// (sums over the ranks; the memory: the largest rank and the sum; the heap
// in use, glibc's mallinfo2, and the DEM containers' capacity,
// dem::System::heldBytes, of the largest rank); the largest overlap over the
// diameter in the coupling step's contacts (every DEM step) and the particles'
// kinetic energy, translational and rotational: where a time step too large
// shows first; the DEM's neighbour-list rebuilds since the run's start (what
// the Verlet skin costs) and its particle-particle contacts (twice the
// contacts over the particles: the mean coordination number, which tells a
// bed resting in enduring contacts from a fluidized one).
autoPtr<OFstream> runStatsFile;
if (Pstream::master())
{
    const fileName dir
    (
        runTime.globalPath()/functionObject::outputPrefix/"lsfbDemFoam"
       /runTime.timeName()
    );
    mkDir(dir);
    runStatsFile.reset(new OFstream(dir/"run.dat"));
    runStatsFile()
        << "# lsfbDemFoam run statistics, one row per coupling step"
        << " (dt_CFD = " << runTime.deltaTValue() << " s), "
        << Pstream::nProcs() << " rank(s)" << nl
        << "# bed base " << coupling.cloud().bedBase() << " m (bed heights"
        << " are measured from it)" << nl
        << "# time particles particleMass(kg) bedHeight(m) epsMin epsMax"
        << " contErrLocal contErrCumulative wallDEM(s) wallCoupling(s)"
        << " wallCFD(s) ghosts migrated rssMaxRank(MB) rssTotal(MB)"
        << " heapInUseMaxRank(MB) demHeldMaxRank(MB) peakOverlapRatio"
        << " kineticEnergy(J) neighbourRebuilds contacts" << endl;
    runStatsFile().precision(12);
}
memInfo runMemory;
// the overlap over the diameter beyond which the solver warns (once)
const scalar overlapWarning = 0.05;
bool overlapWarned = false;
