/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::demCoupling

Description
    The coupling layer as the solver sees it: reads
    constant/couplingProperties, owns the particles (demCloud), the
    void-fraction scheme, the smoothing and the active forces, and does one
    coupling step (DESIGN.md, "Data flow"):

      1. forces on each particle from the fluid of its cell (only the listed
         models are built; only the fields they need are computed);
      2. DEM advance(dt_CFD): the explicit part as the external force, the
         implicit coefficient as the DEM's implicit drag;
      3. relocation, void fraction (PCM ...), smoothing (eq. 40), bounding;
      4. the particle -> fluid momentum source for VANS model A or B,
         split into an implicit coefficient Ksp [1/s] and an explicit part
         Fexp [m/s2] (both kinematic: divided by rho_f):

             fluid source = -Ksp U + Fexp
             Ksp  = sum Sp/(rho V),   Fexp = sum(-Su + Sp v)/(rho V)

         over the forces whose reaction enters that model (eqs. 13, 15).

    Pressure: p is kinematic and excludes the hydrostatic part (see
    vansModel.H); there is no gravity in the fluid momentum equation and
    the buoyancy force acts on the particles only.

    The annotated dictionary is etc/caseDicts/couplingProperties.

SourceFiles
    demCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_demCoupling_H
#define lsfb_demCoupling_H

#include "demCloud.H"
#include "vansModel.H"
#include "particleForce.H"
#include "voidFractionModel.H"
#include "smoothingModel.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"
#include "regIOobject.H"

namespace Foam
{
namespace lsfb
{

class demCoupling;
class dragModel;

/*---------------------------------------------------------------------------*\
    demCouplingRef: the coupling, found in the mesh registry as "demCoupling"
    by function objects (bedStatistics) that need the particles
\*---------------------------------------------------------------------------*/

class demCouplingRef
:
    public regIOobject
{
    const demCoupling& coupling_;

public:

    TypeName("demCouplingRef");

    demCouplingRef(const fvMesh& mesh, const demCoupling& c)
    :
        regIOobject
        (
            IOobject
            (
                "demCoupling",
                mesh.time().constant(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                true
            )
        ),
        coupling_(c)
    {}

    const demCoupling& coupling() const
    {
        return coupling_;
    }

    virtual bool writeData(Ostream&) const
    {
        return true;
    }
};


/*---------------------------------------------------------------------------*\
                       Struct couplingRecord
\*---------------------------------------------------------------------------*/

//- What the fluid's reaction to a particle's forces needs after the DEM
//  sub-steps, kept by the DEM with the particle (dem::ParticleMemory): it
//  follows the particle through re-ordering and, -parallel, to another rank
struct couplingRecord
{
    vector SuFluid = Zero;  //!< explicit force the fluid takes back [N]
    scalar SpFluid = 0;     //!< implicit coefficient the fluid takes [kg/s]
    vector SuAll = Zero;    //!< explicit force on the particle [N]
    scalar SpAll = 0;       //!< implicit drag coefficient [kg/s]
    vector Uf = Zero;       //!< fluid velocity the force saw [m/s]
    vector Ucell = Zero;    //!< velocity of the force's cell [m/s]
    scalar Re = 0;          //!< Re_p (eq. 23) the force saw
    scalar eps = 0;         //!< void fraction the force saw
    label cell = -1;        //!< the force's cell (on rank `rank`)
    label rank = -1;        //!< the rank that evaluated the force

    couplingRecord() = default;

    explicit couplingRecord(const dem::ParticleMemory& m)
    {
        const double* v = m.value;
        SuFluid = vector(v[0], v[1], v[2]);
        SpFluid = v[3];
        SuAll = vector(v[4], v[5], v[6]);
        SpAll = v[7];
        Uf = vector(v[8], v[9], v[10]);
        Ucell = vector(v[11], v[12], v[13]);
        Re = v[14];
        eps = v[15];
        cell = label(v[16]);
        rank = label(v[17]);
    }

    void store(dem::ParticleMemory& m) const
    {
        double* v = m.value;
        for (direction d = 0; d < 3; ++d)
        {
            v[d] = SuFluid[d];
            v[4 + d] = SuAll[d];
            v[8 + d] = Uf[d];
            v[11 + d] = Ucell[d];
        }
        v[3] = SpFluid;
        v[7] = SpAll;
        v[14] = Re;
        v[15] = eps;
        v[16] = double(cell);
        v[17] = double(rank);
    }
};


class demCoupling
{
    // Private data

        //- The mesh
        const fvMesh& mesh_;

        //- constant/couplingProperties
        IOdictionary dict_;

        //- Every entry of dict_ known (checked before the cloud is built,
        //  i.e. before any insertion or settling)
        bool inputChecked_;

        //- VANS model A or B
        vansModel model_;

        //- d(eps)/dt in the continuity equation
        bool ddtVoidFraction_;

        //- Two-way coupling (false: the fluid does not feel the particles)
        bool twoWay_;

        //- Fluid density [kg/m3]
        scalar rho_;

        //- Kinematic viscosity [m2/s]
        dimensionedScalar nu_;

        //- Gravity [m/s2]
        vector g_;

        //- The particles
        demCloud cloud_;

        //- Void-fraction scheme
        autoPtr<voidFractionModel> voidFractionModel_;

        //- Smoothing of the void fraction (eq. 40)
        autoPtr<smoothingModel> smoothing_;

        //- Smoothing of the momentum source: the void fraction's, or its
        //  own (voidFraction/sourceSmoothing, e.g. a wider kernel)
        autoPtr<smoothingModel> sourceSmoothing_;

        //- Bound the void fraction?
        bool bounded_;

        //- Smooth the momentum source with the void-fraction operator
        bool smoothSources_;

        //- Fluid velocity, void fraction and vorticity at the particle:
        //  interpolated to its centre (cellPoint) or its cell's (cell)
        bool interpolateToParticle_;

        //- The fluid velocity at the particle is its cell's value of U
        //  smoothed with the momentum source's kernel (interpolation
        //  smoothed): the drag on the particle and its reaction on the
        //  fluid are spread by the same symmetric operator
        bool smoothedFluidVelocity_;

        //- Bounds (if bounded)
        scalar epsMin_;
        scalar epsMax_;

        //- The active forces
        PtrList<particleForce> forces_;

        //- Which optional fields are needed
        bool needGradP_;
        bool needGradEps_;
        bool needVorticity_;
        bool needDivTau_;
        bool needDUDt_;

        //- A force needs the drag law's beta at the particle
        bool needDragBeta_;

        //- The drag law (one of forces_)
        const dragModel* drag_;

        //- Void fraction (smoothed, bounded)
        volScalarField eps_;

        //- Implicit momentum coefficient [1/s]
        volScalarField Ksp_;

        //- Explicit momentum source [m/s2]; zero on every patch so that
        //  its face flux is zero there
        volVectorField Fexp_;

        //- Force of the fluid on the particles per unit volume [N/m3]
        volVectorField Fpf_;

        //- Particle velocity at the last coupling step (virtual mass)
        List<vector> vOld_;

        //- momentumSource conservative: the fluid's source is assembled
        //  as -Ksp (U - U*) - f (smoothed Ksp and f); else (smoothedProduct)
        //  as -Ksp U + (Ksp U* - f) with both parts smoothed
        bool conservativeSource_;

        //- The fluid velocity the forces were evaluated with (U_c*), every
        //  cell: the implicit source -Ksp (U - U*) acts on the change of U
        //  alone, so smoothing Ksp cannot create or destroy momentum
        vectorField Ustar_;

        //- The particles' records (dem::System::memory) hold a force step
        bool recordsValid_;

        //- Wall time of the last step [s]
        scalar wallDEM_;
        scalar wallCoupling_;

        //- Registration in the mesh registry (for function objects)
        demCouplingRef registration_;


    // Private Member Functions

        //- Void fraction from the current particle cells
        //- The smoothing dictionary with its barriers given by a DEM wall
        //  ('wall <name>') replaced by that wall's plane
        dictionary withWallBarriers(const dictionary& smoothingDict) const;

        void updateVoidFraction();

        //- The fields derived from the fluid for one coupling step (only
        //  those the active forces need are computed)
        struct fluidFields
        {
            tmp<volVectorField> gradP, gradEps, vorticity, divTau, DUDt;
        };

        //- Steps of evolve (see there): the fluid data of the step,
        fluidData fluidAtStep
        (
            const volVectorField& U,
            const volScalarField& p,
            fluidFields& fields
        ) const;

        //- The momentum source's smoothing operator: sourceSmoothing where
        //  given, else the void fraction's
        const smoothingModel& sourceKernel() const
        {
            return sourceSmoothing_.valid() ? sourceSmoothing_() : smoothing_();
        }

        //- the forces on the particles,
        void particleForces(const volVectorField& U, const fluidData& fluid);

        //- the particle -> fluid momentum source after the DEM sub-steps
        void particleToFluidSource();

        //- Read the forces dictionary
        void readForces(const dictionary& dict);

        //- One force model from its entry of forces
        static autoPtr<particleForce> newForce
        (
            const word& key,
            const dictionary& fd
        );

        //- Check every keyword of couplingProperties and build (and drop)
        //  its models, so that bad input stops before any expensive work
        static bool checkInput(const dictionary& dict);

        //- One-sided gradient next to particle-only barriers
        void correctBarrierGradient
        (
            const volScalarField& p,
            volVectorField& gradP
        ) const;


public:

    // Constructors

        //- Construct from the mesh and fluid properties
        demCoupling
        (
            const fvMesh& mesh,
            const scalar rho,
            const dimensionedScalar& nu,
            const vector& g
        );

        demCoupling(const demCoupling&) = delete;
        void operator=(const demCoupling&) = delete;


    // Member Functions

        //- Fluid density [kg/m3] and gravity [m/s2]
        scalar rho() const
        {
            return rho_;
        }

        const vector& g() const
        {
            return g_;
        }

        //- The particles
        demCloud& cloud()
        {
            return cloud_;
        }

        const demCloud& cloud() const
        {
            return cloud_;
        }

        //- VANS model
        vansModel model() const
        {
            return model_;
        }

        //- Is d(eps)/dt in the continuity equation?
        bool ddtVoidFraction() const
        {
            return ddtVoidFraction_;
        }

        //- Void fraction
        const volScalarField& voidFraction() const
        {
            return eps_;
        }

        //- Implicit coefficient [1/s]
        const volScalarField& Ksp() const
        {
            return Ksp_;
        }

        //- Explicit source [m/s2]
        const volVectorField& Fexp() const
        {
            return Fexp_;
        }

        //- One coupling step: forces, DEM advance, void fraction, sources
        void evolve(const volVectorField& U, const volScalarField& p);

        //- Wall time of the last step's DEM advance and coupling [s]
        scalar wallDEM() const
        {
            return wallDEM_;
        }

        scalar wallCoupling() const
        {
            return wallCoupling_;
        }

        //- Start-up report: models, coefficients, fields computed
        void report(Ostream& os) const;

        //- Write the particles (the fields are written by the registry)
        void write() const;
};

} // End namespace lsfb
} // End namespace Foam

#endif
