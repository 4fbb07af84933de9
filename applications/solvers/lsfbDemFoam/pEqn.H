{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + epsf*rAUf*fvc::ddtCorr(U, phi)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForces;

    // Update the pressure BCs to ensure flux consistency
    surfaceScalarField rAUp("rAUp", pCoeff*rAUf);
    constrainPressure(p, U, phiHbyA, rAUp);

    while (pimple.correctNonOrthogonal())
    {
        // Continuity (eq. 10): d(eps)/dt + div(eps_f phi) = 0
        fvScalarMatrix pEqn
        (
            fvm::laplacian(epsf*rAUp, p)
         ==
            fvc::div(epsf*phiHbyA)
        );
        if (coupling.ddtVoidFraction())
        {
            pEqn -= fvc::ddt(eps);
        }

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/epsf;

            p.relax();

            // Cell-centred correction (as pimpleFoam): reconstructing the
            // face fluxes instead is unstable on non-orthogonal O-grids
            if (modelA)
            {
                U = HbyA + rAU*(Fexp - eps*fvc::grad(p));
            }
            else
            {
                U = HbyA + rAU*(Fexp - fvc::grad(p));
            }
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    alphaPhi = epsf*phi;
}
