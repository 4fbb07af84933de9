#include "readGravitationalAcceleration.H"

// Fluid properties: constant/transportProperties
//     nu   [m2/s]   kinematic viscosity (required)
//     rho  [kg/m3]  density (required)
Info<< "Reading transportProperties\n" << endl;

IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

const dimensionedScalar nu("nu", dimViscosity, transportProperties);
const dimensionedScalar rhoFluid("rho", dimDensity, transportProperties);

Info<< "Reading field p (kinematic, without the hydrostatic part)\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U (interstitial velocity)\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

// phi: flux of the interstitial velocity; alphaPhi = eps_f phi
#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// The coupling layer: particles, void fraction, forces
// nu as a field, for OpenFOAM's porosity models in fvOptions (a
// DarcyForchheimer distributor plate looks up "nu")
volScalarField nuField
(
    IOobject
    (
        "nu",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    nu
);

// system/fvOptions or constant/fvOptions (optional): OpenFOAM's momentum
// sources and constraints on U, e.g. the pressure drop of a distributor
// plate (explicitPorositySource); read before the particles are inserted
#include "createFvOptions.H"

lsfb::demCoupling coupling(mesh, rhoFluid.value(), nu, g.value());

const volScalarField& eps = coupling.voidFraction();

surfaceScalarField epsf("voidFractionf", fvc::interpolate(eps));
surfaceScalarField alphaPhi("alphaPhi", epsf*phi);
