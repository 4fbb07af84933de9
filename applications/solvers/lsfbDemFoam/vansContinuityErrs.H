// Continuity errors of the VANS equations (eq. 10):
//   d(eps)/dt + div(eps_f phi)   (d(eps)/dt only when it is switched on)
{
    volScalarField contErr(fvc::div(alphaPhi));
    if (coupling.ddtVoidFraction())
    {
        contErr += fvc::ddt(eps);
    }

    sumLocalContErr = runTime.deltaTValue()*
        mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr = runTime.deltaTValue()*
        contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
