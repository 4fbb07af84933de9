/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::demCloud

Description
    The particles: reads constant/demProperties, owns the dem::System
    (libdem), knows each particle's cell and writes the particles.

    Start-up, in this order of precedence:
      1. <startTime>/dem/system.restart exists: exact DEM restart written by
         an earlier run (fluid and particles restart together);
      2. particles/source packedBed: the dem restart file named by
         particles/file (written by demPackBed) holds particles, materials
         and walls;
      3. particles/source insertion: materials and walls from demProperties,
         random insertion in a region, then settling (dem::settle) with its
         own time step, before the CFD-DEM run.
    The DEM time step is then set to timeStep (dt_DEM) and gravity to
    constant/g.  changeMaterials (optional) changes the mechanical entries
    of named materials of the state read (e.g. a softer particle for a
    packed bed or restart, which otherwise keep their own materials):

        changeMaterials
        {
            alumina { youngsModulus 5e6; }  // youngsModulus, poissonRatio,
        }                                   // restitution, slidingFriction,
                                            // rollingFriction; not density

    Location: every coupling step each particle's cell is found by walking
    from its last cell across the face it lies beyond (convex cells); if the
    walk fails, polyMesh::findCell.  A particle outside every cell but
    within one diameter of the mesh bounding box (e.g. between a polygonal
    mesh wall and the round DEM wall) is attached to its nearest cell and
    counted and reported by id and position; one farther out is a
    FatalError naming its id and position.  The particle count is checked
    each step: none is ever dropped.

    Output at write times:
      <time>/lagrangian/demCloud/  positions (OpenFOAM cloud) + d, U, omega,
                                   origId: readable by foamToVTK, paraFoam
      <time>/dem/system.restart    exact binary DEM restart
      VTK/demCloud_<time>.vtp      VTK PolyData, listed in VTK/demCloud.pvd
                                   (demProperties vtk: off, or at most one
                                   file per vtk/interval simulated seconds;
                                   the run's final write always has one)

    The annotated dictionary is etc/caseDicts/demProperties.

SourceFiles
    demCloud.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_demCloud_H
#define lsfb_demCloud_H

#include "fvMesh.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "dem/System.hpp"
#include "foamDecomposition.H"

#include <memory>
#include <vector>

namespace Foam
{
namespace lsfb
{

class demCloud
{
    // Private data

        //- The mesh
        const fvMesh& mesh_;

        //- constant/demProperties
        IOdictionary dict_;

        //- The DEM system
        std::unique_ptr<dem::System> system_;

        //- The DEM's share of OpenFOAM's decomposition (-parallel only)
        std::shared_ptr<foamDecomposition> decomposition_;

        //- dt_DEM [s]
        scalar timeStep_;

        //- Hold the particles fixed (no DEM advance): packed-bed tests
        bool frozen_;

        //- Number of particles at start-up (conserved)
        label nParticles0_;

        //- Cell of each storage slot
        labelList cells_;

        //- Height of the upward-facing plane wall the bed rests on [m]
        scalar bedBase_;

        //- Where bedBase_ came from (for the log)
        string bedBaseSource_;

        //- Particles attached to their nearest cell in the last locate()
        label nSnapped_;

        //- The DEM walls' names and the mean force of the particles on each
        //  over the last advance (summed over the ranks)
        wordList wallNames_;
        List<vector> wallLoads_;

        //- The largest overlap / diameter of the last advance (over its
        //  DEM steps and the ranks)
        scalar peakOverlap_ = 0;

        //- Write the VTK series (demProperties vtk/write)
        bool vtkWrite_;

        //- Least simulated time between two VTK files [s] (vtk/interval)
        scalar vtkInterval_;

        //- Time of the latest VTK file, on disk or written (-GREAT: none)
        mutable scalar lastVtk_;

        //- Largest particle diameter [m]
        scalar dMax_;

        //- Mean particle diameter [m]
        scalar dMean_;


    // Private Member Functions

        //- Build a fresh system from demProperties (insertion)
        void buildFromDict(const vector& g);

        //- The bed base from the walls (the plane named 'floating') or
        //  demProperties' bedBase, checked against each other
        void setBedBase();

        //- Read materials; returns the material indices by name
        void readMaterials(const dictionary& dict);

        //- demProperties changeMaterials: change entries of the materials
        //  of the DEM state read (a packed bed or restart holds its own)
        void changeMaterials();

        //- Every entry of demProperties known (before any work)
        static void checkInput(const dictionary& dict, const fvMesh& mesh);

        //- Read pair properties (optional)
        void readPairs(const dictionary& dict);

        //- Read walls
        void readWalls(const dictionary& dict);

        //- The percentile of a list of heights (numpy's linear
        //  interpolation between order statistics); reorders the list
        scalar percentileOf(std::vector<double>& top, const scalar percentile)
            const;

        //- -parallel: every rank's particles into one VTK file (master)
        void writeGatheredVtp(const fileName& path) const;

        //- Insertion and settling
        void insert(const dictionary& dict);

        //- Walk from cell c towards p; -1 if the walk leaves the mesh
        label walk(const point& p, label c) const;

        //- Locate one particle; sets snapped if attached to nearest cell
        label locateOne
        (
            const point& p,
            const label start,
            const label i,
            bool& snapped
        ) const;

        //- Path of the DEM restart file of a time
        fileName restartPath(const word& timeName) const;

        //- Rewrite VTK/demCloud.pvd from the .vtp files on disk up to now;
        //  returns the latest of their times (-GREAT: none)
        scalar writePvd() const;

        //- Read demProperties' vtk sub-dictionary (write, interval)
        void readVtk();

        //- Does this write time get a VTK file?
        bool vtkDue() const;

        //- Diameter statistics
        void updateDiameters();


public:

    // Constructors

        //- Read demProperties and set up (or restart) the DEM system
        demCloud(const fvMesh& mesh, const vector& g);

        //- No copy
        demCloud(const demCloud&) = delete;
        void operator=(const demCloud&) = delete;


    //- Destructor
    ~demCloud();


    // Member Functions

        //- The DEM system
        dem::System& system()
        {
            return *system_;
        }

        const dem::System& system() const
        {
            return *system_;
        }

        //- demProperties
        const IOdictionary& dict() const
        {
            return dict_;
        }

        //- Number of particles (of this rank, -parallel)
        label size() const
        {
            return label(system_->size());
        }

        //- Number of particles of all ranks
        label globalSize() const
        {
            return returnReduce(size(), sumOp<label>());
        }

        //- Ghost particles held (-parallel)
        label nGhosts() const
        {
            return label(system_->ghostCount());
        }

        //- dt_DEM [s]
        scalar timeStep() const
        {
            return timeStep_;
        }

        //- Are the particles held fixed?
        bool frozen() const
        {
            return frozen_;
        }

        //- Cell of each slot (valid after locate())
        const labelList& cells() const
        {
            return cells_;
        }

        //- Particles attached to their nearest cell in the last locate()
        label nSnapped() const
        {
            return nSnapped_;
        }

        //- Largest and mean particle diameter [m]
        scalar dMax() const
        {
            return dMax_;
        }

        scalar dMean() const
        {
            return dMean_;
        }

        //- Height of the bed base (floating wall or bottom) [m]
        scalar bedBase() const
        {
            return bedBase_;
        }

        //- Check that dtCFD is a multiple of dt_DEM; FatalIOError if not
        void checkCouplingStep(const scalar dtCFD, const dictionary&) const;

        //- Advance the DEM by dtCFD (sub-steps of dt_DEM) and update the
        //  particles' cells by id (slots re-ordered, migrated); nothing
        //  moves if frozen
        void advance(const scalar dtCFD);

        //- Locate every particle (walk from the last cell)
        //  \param fatalIO  report a particle outside the mesh as a
        //                  FatalIOError of demProperties (start-up)
        void locate(const bool fatalIO = false);

        //- Bed top: the given percentile of the particles' top heights
        //  z + r [m] (the definition of bin/lsfbBedAnalysis)
        scalar bedTop(const scalar percentile = 99) const;

        //- Bed height H_b: bedTop(99) minus the bed base [m]
        scalar bedHeight() const
        {
            return bedTop(99) - bedBase_;
        }

        //- A DEM plane wall by name (false: none), e.g. the floating wall
        //  that the smoothing barriers refer to
        bool planeWall(const word& name, vector& point, vector& normal) const;

        //- The mean force of the particles on each DEM wall over the last
        //  advance() (the sum of the contact reactions, over the ranks),
        //  walls in the order of the DEM; empty before the first advance
        const wordList& wallNames() const
        {
            return wallNames_;
        }
        const List<vector>& wallLoads() const
        {
            return wallLoads_;
        }

        //- The largest overlap over the particle diameter in the contacts
        //  of the last advance(), every DEM step and rank (how well dt_DEM
        //  resolves the hardest contact); 0 before the first advance
        scalar peakOverlapRatio() const
        {
            return peakOverlap_;
        }

        //- Kinetic energy of the particles, translational and rotational
        //  [J], summed over the ranks
        scalar kineticEnergy() const;

        //- Total particle mass [kg] and solid volume [m3]
        scalar totalMass() const;
        scalar totalVolume() const;

        //- Write particles (cloud, restart, VTK) for the current time
        void write() const;

        //- Start-up report (Rayleigh time etc.)
        void report(Ostream& os) const;
};

} // End namespace lsfb
} // End namespace Foam

#endif
