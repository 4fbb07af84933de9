// VANS momentum, kinematic (divided by rho_f), for the interstitial U:
//   model A: d(eps U)/dt + div(eps U U) = -eps grad p + eps div(tau)/rho
//                                         - Ksp U + Fexp          (eq. 12)
//   model B: d(eps U)/dt + div(eps U U) = -grad p + div(tau)/rho
//                                         - Ksp U + Fexp          (eq. 14)
// in non-conservative form (the continuity residual is removed, as in
// DPMFoam), with the particle source split implicit/explicit; the
// explicit part and the pressure enter the pressure equation through face
// fluxes (phiForces, eps_f rAU_f snGrad p).

const volScalarField& Ksp = coupling.Ksp();
const volVectorField& Fexp = coupling.Fexp();

tmp<fvVectorMatrix> tviscous;
if (modelA)
{
    tviscous =
        eps()*
        (
            fvm::laplacian(nu, U)
          + fvc::div(nu*dev2(T(fvc::grad(U))))
        );
}
else
{
    tviscous =
        fvm::laplacian(nu, U)
      + fvc::div(nu*dev2(T(fvc::grad(U))));
}

fvVectorMatrix UEqn
(
    fvm::ddt(eps, U) + fvm::div(alphaPhi, U)
  - fvm::Sp(fvc::ddt(eps) + fvc::div(alphaPhi), U)
  - tviscous
 ==
  - fvm::Sp(Ksp, U)
  + fvOptions(U)
);

UEqn.relax();
fvOptions.constrain(UEqn);

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("Dp", fvc::interpolate(rAU));

// Pressure coefficient on the faces: eps_f (model A) or 1 (model B)
surfaceScalarField pCoeff("pCoeff", epsf);
if (!modelA)
{
    pCoeff = dimensionedScalar("one", dimless, 1.0);
}

// Explicit particle source as a face flux (zero on every patch)
surfaceScalarField phiForces("phiForces", fvc::flux(rAU*Fexp));

// Cell-centred pressure gradient and explicit source in the predictor and
// the corrector (as pimpleFoam); the face fluxes carry them in the pressure
// equation.  (Reconstructing them from the face fluxes, as DPMFoam does,
// diverged within a few steps on the O-grid column meshes.)
if (pimple.momentumPredictor())
{
    if (modelA)
    {
        solve(UEqn == Fexp - eps*fvc::grad(p));
    }
    else
    {
        solve(UEqn == Fexp - fvc::grad(p));
    }
    fvOptions.correct(U);
}
