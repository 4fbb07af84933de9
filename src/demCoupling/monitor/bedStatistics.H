/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::bedStatistics

Description
    A run that knows when it is done: every coupling step it records the
    bed's measures as Ferreira et al. (2023) post-processed their runs,

      - bed height H_b: the given percentile of the particles' top heights
        z + r above the floor (the floating wall),
      - porosity from the bed height, eq. (36): eps = 1 - M/(rho_p A H_b),
      - porosity from the pressure slope, eq. (37): p averaged on slices of
        dz from the floor up, the slope of the linear part (slices until p
        has fallen by 0.9 of the eq. 35 drop), eps = 1 - slope/((rho_p -
        rho_f) g),
      - the total pressure drop (slice below the floor minus the top slice)
        and eq. (35), M (rho_p - rho_f) g/(rho_p A);
      - the channelling measure of Fig. 4: the interstitial Uz of the cells
        within 0.4 R of the axis over that of the cells on the wall, both
        within one slice of the bed's middle height;
      - the part of the buoyant weight (eq. 35 times A) that the particles'
        contacts put on the floating wall (floorLoad) and on the other
        walls (wallLoad), averaged over the DEM sub-steps: a bed not fully
        fluidized rests partly on the floor, and floorLoad + wallLoad +
        dP/eq. 35 = 1 in the mean;
      - the one-sided plume of Figs. 5-6: the m = 1 azimuthal mode of the
        vz of the particles in the bed's body (heights 0.1-0.6 H above the
        floor), 2 |<vz (r/R) exp(i theta)>| (bin/lsfbBedProfiles' plume_m1,
        its body by height instead of by particle percentiles): a growing
        circulation up one side and down the other shows here first;

    detects pseudo-steady state (the onset is the end of the bed height's
    transient by the marginal standard error rule, MSER, or, where MSER's
    minimum lies at the boundary of its search, the middle of the series;
    the window from it on must have no significant trend: steadyStateStatistics.H states
    both; the trend tolerance is the height change that moves eq. 36 by the
    porosity tolerance; an accepted onset is kept while its window shows
    no significant trend, monitorTest), then averages from its onset, and stops the run
    (writing a last time) once every standard error is below its tolerance
    after a minimum averaging window, each from an estimate trusted by its
    own rule (steadyStateStatistics.H, steadyMean): batch means of B
    batches where every batch holds >= 5 integrated autocorrelation times
    and the batch means' lag-1 correlation is below 0.5 in magnitude; else
    the autocorrelation-time error SE^2 = 2 tau_u var/n once the window
    holds >= 10 tau_int (a bed with slow porosity fluctuations, tau_int
    ~ 0.8 s, converges in ~8 s instead of the 20 s that 5 batches of 5
    tau_int need); else its spread, SE = sd over the window, where the
    quantity drifts less than its tolerance across the window (the alumina
    bed's eq. 37 porosity drifts by 1e-4/s, its correlation time growing
    with the window); and batches of at least minBatch seconds (an
    oscillating bed fools tau_int alone); and no answer drifting: the
    straight-line change across the window of eqs. 36-37, dP and the bed
    height within their tolerances (the fitted change itself), and that of
    the plume measure within tolerances/plume times the superficial
    velocity (a growing circulation bends eq. 37 while the bed height
    stays: the standard errors alone called such beds converged).
    steady.dat names the method used and what held the answer back (holdsBack), and the log
    says it whenever that changes.  endTime
    still bounds it.  earliestOnset holds every window back to a given
    time: a bed that drifts more slowly than any window can show (the alginate
    bed at 4.5 L/min moved eq. 37 by 0.015 over 8-31 s while its 5-s window at
    2-7 s had no significant trend) is averaged where the paper averaged it;
    where the bed moves across that time (a turnover), the window starts at
    the transient's end that MSER finds in the series after it.
    A restarted run continues the series of the earlier
    output folders (every postProcessing/<name>/<time>/bed.dat, up to its
    start time).

    Writes postProcessing/<name>/<startTime>/bed.dat (the time series) and
    steady.dat (the answer: means, standard errors, 95 % half-widths, the
    window, the onset and the status: converged, not converged or not
    steady) and the straight-line change of the bed height, eqs. 36-37 and
    dP and the plume across the window (drift); steady.dat is rewritten after
    each test (every 50 samples) and at the end of the run.  A run that is still not steady (no
    onset) when it ends gets the means over its last finalWindow seconds
    instead (default 5 s, the paper's averaging, sec. 4: "the average among
    the last 5 seconds"): the status stays 'not steady', so no script
    mistakes it for a pseudo-steady answer.  The same measures as bin/lsfbBedAnalysis (which reads the
    written fields afterwards).

    In system/controlDict:

        functions
        {
            bedStatistics
            {
                type            bedStatistics;
                libs            (demCoupling);
                floor           0.1;    // default: the cloud's bed base
                sliceThickness  0.01;   // eq. 37 slices [m]
                percentile      99;     // bed top [%]
                minAverage      2;      // shortest averaging window [s]
                minBatch        1;      // shortest batch [s] (oscillating beds)
                earliestOnset   0;      // no window starts before it [s]
                                        // (the paper's comparisons start 5 s
                                        // after its pseudo-steady state, sec. 4:
                                        // alumina 9 s, alginate 15 s)
                finalWindow     5;      // a run ending not steady: the means
                                        // over its last 5 s [s]
                batches         10;     // batch means
                tolerances
                {
                    porosity        0.003;  // SE of eqs. 36 and 37
                    pressureDrop    0.005;  // SE(dP)/dP
                    plume           0.1;    // its change across the window
                                            // over the superficial velocity
                }
                stopAtConvergence true;
                p               p;      // kinematic or in Pa
            }
        }

SourceFiles
    bedStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedStatistics_H
#define functionObjects_bedStatistics_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"
#include "steadyStateStatistics.H"

#include <vector>

namespace Foam
{
namespace functionObjects
{

class bedStatistics
:
    public fvMeshFunctionObject
{
    // Settings

        scalar floor_;
        scalar dz_;
        scalar percentile_;
        scalar finalWindow_;
        //- batches, minAverage, minBatch and the tolerances (porosity,
        //  pressure drop, the plume's change over the superficial velocity)
        lsfb::steadyState::monitorSettings settings_;
        bool stopAtConvergence_;
        word pName_;


    // Geometry (built on the first execution)

        bool geometryDone_;
        scalar area_;
        label nSlices_;
        label firstSlice_;
        labelList sliceOfCell_;
        scalarField sliceV_;
        scalarField sliceZ_;
        boolList isWallCell_;
        boolList isCentreCell_;


    // Series

        std::vector<double> t_, H_, epsHeight_, epsSlope_, dP_, dP35_;
        std::vector<double> centreToWall_;
        //- the particles' vertical load on the floating wall and on the
        //  other walls (the column), over the buoyant weight (eq. 35 x A)
        std::vector<double> floorLoad_, wallLoad_;
        //- the one-sided plume: the m = 1 azimuthal mode of the body
        //  particles' vz [m/s] (one side rising, the other sinking)
        std::vector<double> plume_;
        scalar onset_;
        word status_;
        //- the inflow over the cross-section at the last sample [m/s]
        scalar superficialVelocity_;
        //- what held the answer back at the last test ("" converged), the
        //  reason logged last (up to its first number), the quantities
        //  whose drift could not be tested
        std::string why_, whyLogged_, untested_;
        bool stopping_;
        bool ended_;
        //- the tests done (one every 50 samples) and the one steady.dat
        //  holds: write() rewrites it only after a new test (its answer
        //  costs ~8 autocorrelation sums over the window: written every
        //  coupling step, it took ~half of an alginate run's wall time by
        //  ~35 s, the window being ~20 s of samples)
        label tests_;
        label testsWritten_;

        autoPtr<OFstream> bedFile_;


    // Private Member Functions

        void buildGeometry();

        //- Onset, drift and convergence after the newest sample (replay:
        //  rebuilding a restarted run's state, silent, never stops)
        void update(const bool replay);

        //- Load the series of the run this one continues (restart)
        void readPrevious();
        fileName outputDir() const;
        void writeSteady() const;
        void logState(Ostream& os) const;

        //- The first sample of the answer's window: the onset, or the
        //  last finalWindow seconds of a run that ended not steady; the
        //  series' size where there is no answer (yet)
        std::size_t answerStart() const;

        //- The monitor's answer for series x from sample i0 (steadyMean
        //  with the sample times and the quantity's tolerance)
        lsfb::steadyState::estimate answer
        (
            const std::vector<double>& x,
            const std::size_t i0
        ) const;

        //- The monitor's settings and series as ss::monitorTest takes them
        const lsfb::steadyState::monitorSettings& settings() const
        {
            return settings_;
        }
        lsfb::steadyState::bedSeries series() const;

public:

    //- Runtime type information
    TypeName("bedStatistics");

    bedStatistics
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~bedStatistics() = default;

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
    virtual bool end();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
