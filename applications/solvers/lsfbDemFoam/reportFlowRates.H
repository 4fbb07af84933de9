// The flow rates in force: the patch conditions of U evaluated as they will
// be in the first step (a flowRateInletVelocity inlet reads its
// volumetricFlowRate here), so the log states what the run does, not what
// was requested.  Positive = into the domain.
{
    volVectorField Ubc("Ubc", U);
    Ubc.correctBoundaryConditions();
    Info<< "Flow rates through the patches (U's conditions evaluated):" << nl;
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if (pp.coupled())
        {
            continue;
        }
        const scalar qIn = -gSum(pp.Sf() & Ubc.boundaryField()[patchi]);
        const scalar area = gSum(pp.magSf());
        if (area > 0 && mag(qIn) > SMALL*area)
        {
            Info<< "    " << pp.name() << ": " << qIn*60000 << " L/min in ("
                << qIn << " m3/s, superficial velocity " << qIn/area
                << " m/s over " << area << " m2)" << nl;
        }
    }
    Info<< endl;
}
