/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "dragModel.H"
#include "liftModel.H"
#include "checkKeywords.H"
#include "fvc.H"
#include "calculatedFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"
#include "mathematicalConstants.H"
#include "interpolationCellPoint.H"
#include "cellPointWeight.H"
#include "IOField.H"
#include "cloud.H"

#include <chrono>

namespace
{

inline Foam::vector toFoam(const dem::Vec3& v)
{
    return Foam::vector(v.x(), v.y(), v.z());
}

inline dem::Vec3 toDem(const Foam::vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}

inline double seconds
(
    const std::chrono::steady_clock::time_point& a,
    const std::chrono::steady_clock::time_point& b
)
{
    return std::chrono::duration<double>(b - a).count();
}

} // End anonymous namespace

namespace Foam
{
namespace lsfb
{
    defineTypeNameAndDebug(demCouplingRef, 0);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::lsfb::demCoupling::readForces(const dictionary& dict)
{
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry " << e.keyword() << " of forces must be a"
                << " sub-dictionary" << exit(FatalIOError);
        }
        const word key(e.keyword());
        const dictionary& fd = e.dict();

        forces_.append(newForce(key, fd).ptr());

        const particleForce& f = forces_.last();
        needGradP_ = needGradP_ || f.needsGradP();
        needGradEps_ = needGradEps_ || f.needsGradEps();
        needVorticity_ = needVorticity_ || f.needsVorticity();
        needDivTau_ = needDivTau_ || f.needsDivTau();
        needDUDt_ = needDUDt_ || f.needsDUDt();
        needDragBeta_ = needDragBeta_ || f.needsDragCoefficient();
    }

    bool hasDrag = false;
    for (const particleForce& f : forces_)
    {
        if (isA<dragModel>(f))
        {
            hasDrag = true;
            drag_ = &refCast<const dragModel>(f);
        }
    }
    if (!hasDrag)
    {
        FatalIOErrorInFunction(dict)
            << "No 'drag' entry in forces: a fluidized bed needs a drag law"
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::lsfb::particleForce> Foam::lsfb::demCoupling::newForce
(
    const word& key,
    const dictionary& fd
)
{
    autoPtr<particleForce> f;
    if (key == "drag")
    {
        f.reset(dragModel::New(fd).ptr());
    }
    else if
    (
        key == "lift"
     || (key.size() > 4 && key.compare(key.size() - 4, 4, "Lift") == 0)
    )
    {
        // forces/lift, or another lift law beside it (rotationLift, ...)
        f.reset(liftModel::New(fd).ptr());
    }
    else
    {
        f = particleForce::New(key, fd);
    }
    checkKeywords(fd, f->keywords());
    return f;
}


bool Foam::lsfb::demCoupling::checkInput(const dictionary& dict)
{
    checkKeywords
    (
        dict,
        {
            "vansModel", "ddtVoidFraction", "coupling", "voidFraction",
            "interpolation", "forces"
        }
    );

    const dictionary& vd = dict.subDict("voidFraction");
    checkKeywords
    (
        vd,
        {
            "model", "smoothing", "sourceSmoothing", "smoothSources",
            "momentumSource", "bounded", "minimum", "maximum"
        }
    );
    for (const word s : {"smoothing", "sourceSmoothing"})
    {
        const dictionary* sd = vd.findDict(s);
        if (sd)
        {
            checkKeywords(*sd, {"model", "length", "barriers"});
            const dictionary* bd = sd->findDict("barriers");
            if (bd)
            {
                for (const entry& b : *bd)
                {
                    if (b.isDict())
                    {
                        checkKeywords(b.dict(), {"point", "normal", "wall"});
                    }
                }
            }
        }
    }

    const dictionary& fd = dict.subDict("forces");
    for (const entry& e : fd)
    {
        if (e.isDict())
        {
            newForce(e.keyword(), e.dict());
        }
    }
    return true;
}


Foam::dictionary Foam::lsfb::demCoupling::withWallBarriers
(
    const dictionary& sd
) const
{
    // A barrier is a plane (point, normal) or a DEM plane wall by name,
    // e.g. floating { wall floating; }: the floating wall's height is then
    // stated once, by the walls (demProperties or the packed bed)
    dictionary result(sd);
    dictionary* bd = result.findDict("barriers");
    if (!bd)
    {
        return result;
    }
    for (entry& b : *bd)
    {
        if (!b.isDict())
        {
            continue;
        }
        dictionary& d = b.dict();
        word wall;
        if (!d.readIfPresent("wall", wall))
        {
            if (!d.found("point") || !d.found("normal"))
            {
                FatalIOErrorInFunction(d)
                    << "Barrier " << b.keyword() << " needs 'wall <name>'"
                    << " (a DEM plane wall) or 'point' and 'normal'"
                    << exit(FatalIOError);
            }
            continue;
        }
        if (d.found("point") || d.found("normal"))
        {
            FatalIOErrorInFunction(d)
                << "Barrier " << b.keyword() << ": 'wall " << wall << "'"
                << " states the plane; remove 'point' and 'normal'"
                << exit(FatalIOError);
        }
        vector pt, n;
        if (!cloud_.planeWall(wall, pt, n))
        {
            wordList planes;
            for (const dem::System::PlaneWall& w : cloud_.system().planeWalls())
            {
                planes.append(word(w.name));
            }
            FatalIOErrorInFunction(d)
                << "Barrier " << b.keyword() << ": no DEM plane wall '" << wall
                << "'; the plane walls are " << planes << exit(FatalIOError);
        }
        d.remove("wall");
        d.add("point", pt);
        d.add("normal", n);
    }
    return result;
}


void Foam::lsfb::demCoupling::updateVoidFraction()
{
    const dem::System& sys = cloud_.system();
    const std::vector<dem::Vec3>& pos = sys.positions();
    const std::vector<double>& r = sys.radii();
    const label n = cloud_.size();

    List<vector> positions(n);
    List<scalar> volumes(n);
    for (label i = 0; i < n; ++i)
    {
        positions[i] = toFoam(pos[i]);
        volumes[i] = constant::mathematical::pi/6*8*r[i]*r[i]*r[i];
    }

    voidFractionModel_->compute(cloud_.cells(), positions, volumes, eps_);
    eps_.correctBoundaryConditions();
    smoothing_->smooth(eps_);

    if (bounded_)
    {
        eps_.primitiveFieldRef() =
            max(min(eps_.primitiveField(), epsMax_), epsMin_);
        eps_.correctBoundaryConditions();
    }

    const scalar eMin = gMin(eps_.primitiveField());
    if (eMin <= 0)
    {
        FatalErrorInFunction
            << "Void fraction " << eMin << " <= 0 at t = "
            << mesh_.time().value() << ": cells smaller than the particles"
            << " need smoothing (voidFraction/smoothing) or bounding"
            << " (voidFraction/bounded)" << exit(FatalError);
    }
}


void Foam::lsfb::demCoupling::correctBarrierGradient
(
    const volScalarField& p,
    volVectorField& gradP
) const
{
    // Next to a particle-only barrier (the floating wall on a layer of cell
    // faces) the pressure has a kink: flat in the particle-free calming zone,
    // the bed's slope above.  The Gauss gradient of the first bed cell then
    // mixes both sides (3/4 of the slope in 1D) and the bottom particles
    // feel too small a pressure force.  There, use a least-squares gradient
    // from the cell's neighbours on its own side of the barrier.
    const labelList& bf = smoothing_->barrierFaces(mesh_);
    if (bf.empty())
    {
        return;
    }

    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const cellList& cellFaces = mesh_.cells();
    const vectorField& C = mesh_.C();
    const vectorField& Cf = mesh_.faceCentres();
    const label nInternal = mesh_.nInternalFaces();

    boolList isBarrier(mesh_.nFaces(), false);
    for (const label f : bf)
    {
        isBarrier[f] = true;
    }

    labelHashSet done;
    for (const label f : bf)
    {
        // (a barrier face on a processor boundary has its other cell on
        // the neighbour rank, which corrects it)
        const label other = f < nInternal ? nei[f] : own[f];
        for (const label c : {own[f], other})
        {
            if (!done.insert(c))
            {
                continue;
            }
            symmTensor dd(Zero);
            vector dp(Zero);
            for (const label g : cellFaces[c])
            {
                if (isBarrier[g])
                {
                    continue;
                }
                vector d;
                scalar dpv;
                if (g < nInternal)
                {
                    const label o = (own[g] == c) ? nei[g] : own[g];
                    d = C[o] - C[c];
                    dpv = p[o] - p[c];
                }
                else
                {
                    const label patchi = mesh_.boundaryMesh().whichPatch(g);
                    const label k = g - mesh_.boundaryMesh()[patchi].start();
                    const fvPatchScalarField& pp = p.boundaryField()[patchi];
                    if (pp.size() == 0)
                    {
                        continue;   // empty patch
                    }
                    d = Cf[g] - C[c];
                    dpv = pp[k] - p[c];
                }
                const scalar w = 1/magSqr(d);
                dd += w*sqr(d);
                dp += w*d*dpv;
            }
            if (mag(det(dd)) > VSMALL)
            {
                gradP[c] = inv(dd) & dp;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lsfb::demCoupling::demCoupling
(
    const fvMesh& mesh,
    const scalar rho,
    const dimensionedScalar& nu,
    const vector& g
)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "couplingProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    inputChecked_(checkInput(dict_)),
    model_(vansModel::A),
    ddtVoidFraction_(dict_.getOrDefault<bool>("ddtVoidFraction", true)),
    twoWay_(true),
    rho_(rho),
    nu_(nu),
    g_(g),
    cloud_(mesh, g),
    voidFractionModel_(),
    smoothing_(),
    sourceSmoothing_(),
    bounded_(false),
    smoothSources_(true),
    interpolateToParticle_(false),
    smoothedFluidVelocity_(false),
    epsMin_(0),
    epsMax_(1),
    forces_(),
    needGradP_(false),
    needGradEps_(false),
    needVorticity_(false),
    needDivTau_(false),
    needDUDt_(false),
    needDragBeta_(false),
    drag_(nullptr),
    eps_
    (
        IOobject
        (
            "voidFraction",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, scalar(1)),
        zeroGradientFvPatchScalarField::typeName
    ),
    Ksp_
    (
        IOobject
        (
            "Ksp",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar("zero", dimless/dimTime, scalar(0)),
        zeroGradientFvPatchScalarField::typeName
    ),
    Fexp_
    (
        IOobject
        (
            "Fexp",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector("zero", dimAcceleration, Zero),
        calculatedFvPatchVectorField::typeName
    ),
    Fpf_
    (
        IOobject
        (
            "Fpf",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector("zero", dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    conservativeSource_(false),
    wallDEM_(0),
    wallCoupling_(0),
    registration_(mesh, *this)
{
    recordsValid_ = false;

    // VANS model
    {
        const word m(dict_.get<word>("vansModel"));
        if (m == "A")
        {
            model_ = vansModel::A;
        }
        else if (m == "B")
        {
            model_ = vansModel::B;
        }
        else
        {
            FatalIOErrorInFunction(dict_)
                << "Unknown vansModel " << m << nl
                << "Valid vansModel entries are: (A B)"
                << exit(FatalIOError);
        }
    }

    // Coupling
    {
        const word c(dict_.getOrDefault<word>("coupling", "twoWay"));
        if (c == "twoWay")
        {
            twoWay_ = true;
        }
        else if (c == "oneWay")
        {
            twoWay_ = false;
        }
        else
        {
            FatalIOErrorInFunction(dict_)
                << "Unknown coupling " << c << nl
                << "Valid coupling entries are: (oneWay twoWay)"
                << exit(FatalIOError);
        }
    }

    // Void fraction
    {
        const dictionary& vd = dict_.subDict("voidFraction");
        voidFractionModel_ = voidFractionModel::New(vd);
        smoothing_ =
            smoothingModel::New(withWallBarriers(vd.subDict("smoothing")));
        // The momentum source is spread like the void fraction unless it
        // has its own kernel (diffusion-based coarse graining, Sun and Xiao
        // 2015, spreads the exchange over several d_p)
        if (vd.found("sourceSmoothing"))
        {
            sourceSmoothing_ = smoothingModel::New
            (
                withWallBarriers(vd.subDict("sourceSmoothing"))
            );
        }
        bounded_ = vd.get<bool>("bounded");
        smoothSources_ = vd.getOrDefault<bool>("smoothSources", true);
        const word ms(vd.getOrDefault<word>("momentumSource", "conservative"));
        if (ms != "conservative" && ms != "smoothedProduct")
        {
            FatalIOErrorInFunction(vd)
                << "voidFraction/momentumSource '" << ms << "' in "
                << dict_.objectPath() << " is not one of (conservative"
                << " smoothedProduct)" << exit(FatalIOError);
        }
        conservativeSource_ = (ms == "conservative");
        if (bounded_)
        {
            epsMin_ = vd.get<scalar>("minimum");
            epsMax_ = vd.getOrDefault<scalar>("maximum", 1);
            if (epsMin_ <= 0 || epsMin_ >= epsMax_ || epsMax_ > 1)
            {
                FatalIOErrorInFunction(vd)
                    << "Need 0 < minimum < maximum <= 1, got minimum "
                    << epsMin_ << " maximum " << epsMax_
                    << exit(FatalIOError);
            }
        }
    }

    // Fluid quantities at the particle
    {
        const word m(dict_.getOrDefault<word>("interpolation", "smoothed"));
        if (m == "cell")
        {
            interpolateToParticle_ = false;
        }
        else if (m == "cellPoint")
        {
            interpolateToParticle_ = true;
        }
        else if (m == "smoothed")
        {
            // The cell value of U smoothed by the source's operator S (the
            // void fraction's or sourceSmoothing): S is symmetric in the
            // volume-weighted inner product (its matrix is V - L^2 Lap,
            // Lap symmetric), so sum_p K_p (S U)_p = sum_c V_c (S K)_c U_c:
            // the particles' drag and the fluid's smoothed implicit
            // reaction -K_s U balance in total, and a particle beside a
            // fast channel feels that channel as the fluid there feels it
            smoothedFluidVelocity_ = true;
            if (!smoothSources_ && sourceKernel().active())
            {
                // the balance needs the source spread by the same S: with
                // an unsmoothed source the particles would feel S U but
                // the fluid return K U at the cell
                FatalIOErrorInFunction(dict_)
                    << "interpolation smoothed needs the momentum source"
                    << " smoothed by the same operator, but"
                    << " voidFraction/smoothSources is no in "
                    << dict_.objectPath() << nl
                    << "Use interpolation cell (or cellPoint) with"
                    << " smoothSources no, or smoothSources yes"
                    << exit(FatalIOError);
            }
        }
        else
        {
            FatalIOErrorInFunction(dict_)
                << "Unknown interpolation " << m << nl
                << "Valid interpolation entries are: (cell cellPoint"
                << " smoothed)" << exit(FatalIOError);
        }
    }

    readForces(dict_.subDict("forces"));

    const label n = cloud_.size();
    const std::vector<dem::Vec3>& vel = cloud_.system().velocities();
    vOld_.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        vOld_[i] = toFoam(vel[i]);
    }

    updateVoidFraction();
    eps_.oldTime();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::lsfb::fluidData Foam::lsfb::demCoupling::fluidAtStep
(
    const volVectorField& U,
    const volScalarField& p,
    fluidFields& fields
) const
{
    // Step 1 of evolve: the fluid data, with only the fields the active
    // forces need (held in `fields` for the step)
    const scalar dt = mesh_.time().deltaTValue();
    fluidData fluid;
    fluid.rho = rho_;
    fluid.mu = rho_*nu_.value();
    fluid.g = g_;
    fluid.deltaT = dt;
    fluid.time = mesh_.time().value() - dt;
    fluid.U = &U;
    fluid.eps = &eps_;

    if (needGradP_)
    {
        fields.gradP = fvc::grad(p);
        correctBarrierGradient(p, fields.gradP.ref());
        fluid.gradP = &fields.gradP();
    }
    if (needGradEps_)
    {
        fields.gradEps = fvc::grad(eps_);
        correctBarrierGradient(eps_, fields.gradEps.ref());
        fluid.gradEps = &fields.gradEps();
    }
    if (needVorticity_)
    {
        fields.vorticity = fvc::curl(U);
        fluid.vorticity = &fields.vorticity();
    }
    if (needDivTau_)
    {
        fields.divTau =
            fvc::laplacian(nu_, U) + fvc::div(nu_*dev2(T(fvc::grad(U))));
        fluid.divTau = &fields.divTau();
    }
    if (needDUDt_)
    {
        fields.DUDt = fvc::ddt(U) + (U & fvc::grad(U));
        fluid.DUDt = &fields.DUDt();
    }

    return fluid;
}


void Foam::lsfb::demCoupling::particleForces
(
    const volVectorField& U,
    const fluidData& fluid
)
{
    // Step 2 of evolve: the forces on the particles from the fluid at
    // their cells (or interpolated to their centres), handed to the DEM
    // (external force, implicit drag coefficient, fluid velocity), and
    // what the fluid's reaction needs after the sub-steps, kept by the DEM
    // with each particle
    dem::System& sys = cloud_.system();
    const label n = cloud_.size();
    const labelList& cells = cloud_.cells();
    const std::vector<dem::Vec3>& vel = sys.velocities();
    const std::vector<dem::Vec3>& omg = sys.angularVelocities();
    const std::vector<double>& r = sys.radii();
    const std::vector<double>& m = sys.masses();

    // (the DEM's arrays hold n particles, and the ghosts of a -parallel run
    // after them: never resized here)
    std::vector<dem::ParticleMemory>& memory = sys.memory();
    const label me = Pstream::myProcNo();

    const scalarField& epsI = eps_.primitiveField();
    const vectorField& UI = U.primitiveField();
    const scalar mu = fluid.mu;
    if (conservativeSource_)
    {
        Ustar_ = UI;    // the source's U* (particleToFluidSource)
    }

    // Interpolation to the particle centre: one set of tet weights per
    // particle serves every interpolated field
    autoPtr<interpolationCellPoint<vector>> UInterp, wInterp;
    autoPtr<interpolationCellPoint<scalar>> epsInterp;
    if (interpolateToParticle_)
    {
        UInterp.reset(new interpolationCellPoint<vector>(U));
        epsInterp.reset(new interpolationCellPoint<scalar>(eps_));
        if (needVorticity_)
        {
            wInterp.reset(new interpolationCellPoint<vector>(*fluid.vorticity));
        }
    }
    // interpolation smoothed: U smoothed like the momentum source
    tmp<vectorField> tUs;
    if (smoothedFluidVelocity_)
    {
        volVectorField Us("UsmoothedAtParticles", U);
        sourceKernel().smooth(Us);
        tUs = tmp<vectorField>(new vectorField(Us.primitiveField()));
    }
    const vectorField& UatParticles = tUs.valid() ? tUs() : UI;

    const std::vector<dem::Vec3>& pos = sys.positions();
    const std::vector<std::int64_t>& ids = sys.ids();

    // Each particle's forces depend only on its own state and the fluid's
    // fields (the force models hold no state: dragFluctuation draws from a
    // hash of id and time): the loop runs on the DEM's threads, and gives the
    // same bits on any thread count.  Not with interpolation cellPoint, whose
    // tet decomposition and weights the mesh builds on demand.
    const int nThreads = interpolateToParticle_ ? 1 : sys.threads();

    #pragma omp parallel for schedule(static) num_threads(nThreads) if(n > 2000)
    for (label i = 0; i < n; ++i)
    {
        particleState ps;
        ps.index = i;
        ps.id = ids[i];
        ps.celli = cells[i];
        ps.d = 2*r[i];
        ps.Vp = constant::mathematical::pi/6*ps.d*ps.d*ps.d;
        ps.mass = m[i];
        ps.v = toFoam(vel[i]);
        ps.omega = toFoam(omg[i]);
        ps.vOld = vOld_[i];
        if (interpolateToParticle_)
        {
            const cellPointWeight cpw(mesh_, toFoam(pos[i]), ps.celli);
            ps.Uf = UInterp->interpolate(cpw);
            ps.eps = epsInterp->interpolate(cpw);
            if (needVorticity_)
            {
                ps.vorticity = wInterp->interpolate(cpw);
            }
        }
        else
        {
            ps.Uf = UatParticles[ps.celli];
            ps.eps = epsI[ps.celli];
            if (needVorticity_)
            {
                ps.vorticity = (*fluid.vorticity)[ps.celli];
            }
        }
        ps.Ur = ps.Uf - ps.v;
        ps.magUr = mag(ps.Ur);
        ps.Re = ps.eps*rho_*ps.magUr*ps.d/mu;
        if (needDragBeta_)
        {
            ps.beta = drag_->beta(ps.eps, ps.Re, ps.d, ps.magUr, rho_, mu);
        }

        forceSuSp total, toFluid;
        for (const particleForce& f : forces_)
        {
            const forceSuSp fs(f.calc(ps, fluid));
            total += fs;
            if (twoWay_ && f.entersFluid(model_))
            {
                const scalar k = f.fluidReactionFactor();
                toFluid += (k == 1 ? fs : forceSuSp(k*fs.Su, k*fs.Sp));
            }
        }

        dem::System::CouplingForce cf;
        cf.force = toDem(total.Su);
        cf.beta = total.Sp;
        cf.fluidVelocity = toDem(ps.Uf);
        sys.setCouplingForce(i, cf);

        // What the fluid's reaction needs after the DEM sub-steps, kept by
        // the DEM with the particle (it may be re-ordered, or migrate)
        couplingRecord rec;
        rec.SuFluid = toFluid.Su;
        rec.SpFluid = toFluid.Sp;
        rec.SuAll = total.Su;
        rec.SpAll = total.Sp;
        rec.Uf = ps.Uf;
        rec.Ucell = UI[ps.celli];
        rec.Re = ps.Re;
        rec.eps = ps.eps;
        rec.cell = ps.celli;
        rec.rank = me;
        rec.store(memory[i]);
    }
    recordsValid_ = true;

}


void Foam::lsfb::demCoupling::particleToFluidSource()
{
    // Step 5 of evolve: the particle -> fluid momentum source, in the cell
    // where each force was evaluated, with the particle velocity at the end
    // of the step
    const dem::System& sys = cloud_.system();
    const label me = Pstream::myProcNo();
    scalarField& K = Ksp_.primitiveFieldRef();
    vectorField& F = Fexp_.primitiveFieldRef();
    vectorField& Fpf = Fpf_.primitiveFieldRef();
    K = 0;
    F = Zero;
    Fpf = Zero;

    //    The implicit drag the DEM actually applied over the sub-steps,
    //    beta (u_p - v_mean), comes back from the DEM (dragForces), so the
    //    fluid takes exactly the opposite momentum.  The fluid's source is
    //    implicit in its cell velocity U_c: -K (U_c - U_c*) - f, with f the
    //    forces the particles got (into the fluid) and U_c* the cell velocity
    //    they were evaluated with: -f once U_c = U_c*, whether u_p was U_c*
    //    (interpolation cell) or interpolated to the particle (cellPoint).
    //    With momentumSource conservative (the default), K and f are
    //    smoothed each as a field and the source is assembled from them and
    //    the unsmoothed U*, so it sums to -sum f in the column whatever the
    //    smoothing.  smoothedProduct smooths K and K U* - f: K_s U - (K U*)_s
    //    moves drag from dense cells of slow interstitial flow into faster
    //    ones, and the fluid carried 2 % more than the bed's weight
    //    (Gidaspow, alumina 40 L/min; 6 % on quickBed).  That extra drag in
    //    the fast cells held the beds still where the conservative source
    //    with the particles at their cell's U let a one-sided plume of
    //    7-15 cm/s form (bedElasticity C = 16, 40-55 L/min); with the
    //    particles at the smoothed U (interpolation smoothed, the default)
    //    the conservative bed stays still (validation/bedStructure).
    //    Each particle's record of the forces it was given comes back with
    //    it (slots re-ordered, -parallel: particles that crossed to another
    //    rank).  A particle that arrived from another rank gives its
    //    reaction to its cell here, next to the one of the force.
    const label nNow = cloud_.size();
    const labelList& cellsNow = cloud_.cells();
    const std::vector<dem::Vec3>& vNew = sys.velocities();
    const std::vector<dem::ParticleMemory>& memNow = sys.memory();
    const std::vector<dem::Vec3>* fDrag =
        cloud_.frozen() ? nullptr : &sys.dragForces();
    vOld_.setSize(nNow);

    for (label i = 0; i < nNow; ++i)
    {
        const couplingRecord rec(memNow[i]);
        const label c = (rec.rank == me) ? rec.cell : cellsNow[i];
        const vector v(toFoam(vNew[i]));

        vector vMean(v + rec.Ucell - rec.Uf);
        vector fImplicit(rec.SpAll*(rec.Uf - v));
        if (fDrag && rec.SpAll > 0)
        {
            fImplicit = toFoam((*fDrag)[i]);
            vMean = rec.Ucell - fImplicit/rec.SpAll;
        }

        K[c] += rec.SpFluid;
        if (conservativeSource_)
        {
            // the explicit force this particle's reaction takes from the
            // fluid: -Su - K (U* - v_mean) (the implicit drag the DEM
            // applied, at U*); K U* is added after the smoothing
            F[c] -= rec.SuFluid + rec.SpFluid*(rec.Ucell - vMean);
        }
        else
        {
            F[c] += rec.SpFluid*vMean - rec.SuFluid;
        }
        Fpf[c] += rec.SuAll + fImplicit;
        vOld_[i] = v;
    }

    const scalarField& V = mesh_.V();
    K /= rho_*V;
    F /= rho_*V;
    Fpf /= V;

    const smoothingModel& sourceSmoothing = sourceKernel();
    if (smoothSources_ && sourceSmoothing.active())
    {
        // Spread the source like the void fraction (see implicitDiffusion.H)
        // or with its own kernel
        sourceSmoothing.smooth(Ksp_);
        sourceSmoothing.smooth(Fexp_);
        if (mesh_.time().writeTime())
        {
            // Output only: smoothed when written
            sourceSmoothing.smooth(Fpf_);
        }
    }
    // the implicit part's explicit half, K U*, with the cell velocity the
    // forces were evaluated with (a cell that smoothing gave a share of K
    // has its own U*)
    if (conservativeSource_)
    {
        Fexp_.primitiveFieldRef() += Ksp_.primitiveField()*Ustar_;
        Fexp_.correctBoundaryConditions();
    }
    Ksp_.correctBoundaryConditions();
    Fpf_.correctBoundaryConditions();

}


void Foam::lsfb::demCoupling::evolve
(
    const volVectorField& U,
    const volScalarField& p
)
{
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();

    // 1. Fluid data: only the fields the active forces need
    fluidFields fields;
    const fluidData fluid(fluidAtStep(U, p, fields));

    // 2. Forces on the particles (and the records of the fluid's reaction)
    particleForces(U, fluid);

    const auto t1 = clock::now();

    // 3. DEM sub-steps
    cloud_.advance(mesh_.time().deltaTValue());

    const auto t2 = clock::now();

    // 4. Relocate, void fraction at the new positions
    cloud_.locate();
    updateVoidFraction();

    // 5. Particle -> fluid momentum source
    particleToFluidSource();

    const auto t3 = clock::now();

    wallDEM_ = seconds(t1, t2);
    wallCoupling_ = seconds(t0, t1) + seconds(t2, t3);
}


void Foam::lsfb::demCoupling::report(Ostream& os) const
{
    os  << nl << "Coupling (" << dict_.objectPath() << "):" << nl
        << "    VANS model " << (model_ == vansModel::A ? "A" : "B")
        << (model_ == vansModel::A
            ? " (-eps grad p + eps div tau - F_A, eqs. 12-13)"
            : " (-grad p + div tau - F_B, eqs. 14-15)") << nl
        << "    coupling " << (twoWay_ ? "twoWay" : "oneWay") << nl
        << "    d(eps)/dt in continuity: "
        << (ddtVoidFraction_ ? "on" : "off") << nl
        << "    void fraction: " << voidFractionModel_->type()
        << ", smoothing: ";
    smoothing_->writeCoeffs(os);
    os  << nl << "    fluid velocity, void fraction, vorticity at the particle: "
        << (interpolateToParticle_
            ? "interpolated to its centre (cellPoint)"
            : smoothedFluidVelocity_
            ? "its cell's, U smoothed like the momentum source (smoothed)"
            : "its cell's (cell)");
    os  << nl << "    momentum source smoothed like eps: "
        << (smoothSources_
         && (sourceSmoothing_.valid()
           ? sourceSmoothing_->active() : smoothing_->active())
            ? "yes" : "no");
    if (smoothSources_ && sourceSmoothing_.valid())
    {
        os  << ", with its own kernel: ";
        sourceSmoothing_->writeCoeffs(os);
    }
    if (conservativeSource_)
    {
        os  << nl << "    fluid's momentum source: -Ksp (U - U*) - f, f the"
            << " particles' forces into the fluid, Ksp and f smoothed, U* the"
            << " velocity they were evaluated with (conservative exchange)";
    }
    else
    {
        os  << nl << "    fluid's momentum source: -Ksp U + (Ksp U* - f), both"
            << " parts smoothed (smoothedProduct; momentumSource conservative"
            << " takes exactly what the particles got)";
    }
    os  << nl << "    bounded: ";
    if (bounded_)
    {
        os  << "[" << epsMin_ << ", " << epsMax_ << "]";
    }
    else
    {
        os  << "no";
    }
    os  << nl << "    active forces (" << forces_.size() << "):" << nl;
    for (const particleForce& f : forces_)
    {
        os  << "        " << f.modelName() << ": ";
        f.writeCoeffs(os);
        os  << "; into fluid: "
            << (twoWay_ && f.entersFluid(model_) ? "yes" : "no");
        if (twoWay_ && f.entersFluid(model_) && f.fluidReactionFactor() != 1)
        {
            os  << " (" << f.fluidReactionFactor() << " times its reaction:"
                << " not Newton's third law)";
        }
        os  << nl;
    }
    os  << "    fields computed for the forces: grad(p) "
        << (needGradP_ ? "yes" : "no (not computed)")
        << ", grad(eps) " << (needGradEps_ ? "yes" : "no (not computed)")
        << ", vorticity " << (needVorticity_ ? "yes" : "no (not computed)")
        << ", div(tau) " << (needDivTau_ ? "yes" : "no (not computed)")
        << ", DU/Dt " << (needDUDt_ ? "yes" : "no (not computed)") << nl
        << "    fluid: rho " << rho_ << " kg/m3, nu " << nu_.value()
        << " m2/s, mu " << rho_*nu_.value() << " Pa s; g " << g_ << nl;
    cloud_.report(os);

    const scalar eMin = gMin(eps_.primitiveField());
    const scalar eMax = gMax(eps_.primitiveField());
    os  << "    void fraction at start: min " << eMin << " max " << eMax
        << nl << endl;
}


void Foam::lsfb::demCoupling::write() const
{
    cloud_.write();

    // The states the forces saw, in the cloud's (current slot) order: the
    // last coupling step's Re_p (eq. 23) and eps at each particle
    const label n = cloud_.size();
    if (!recordsValid_)
    {
        return;     // no coupling step yet
    }
    const std::vector<dem::ParticleMemory>& mem = cloud_.system().memory();
    const fileName local(cloud::prefix/"demCloud");
    auto field = [&](const word& name)
    {
        return IOobject
        (
            name, mesh_.time().timeName(), local, mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };
    IOField<scalar> Re(field("Re"), n);
    IOField<scalar> epsP(field("epsAtParticle"), n);
    for (label i = 0; i < n; ++i)
    {
        const couplingRecord rec(mem[i]);
        Re[i] = rec.Re;
        epsP[i] = rec.eps;
    }
    Re.note() = "Re_p = eps rho_f |u - v| d/mu at the last force evaluation";
    epsP.note() = "void fraction at the particle at the last force evaluation";
    Re.write();
    epsP.write();
}


// ************************************************************************* //
