// Continuity error of the volume-averaged carrier phase (paper Eq. 1).
{
    const volScalarField contErr(fvc::ddt(alphac) + fvc::div(alphacf*phic));

    const scalar sumLocalContErr = runTime.deltaTValue()
       *mag(contErr)().weightedAverage(mesh.V()).value();
    const scalar globalContErr = runTime.deltaTValue()
       *contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr << endl;
}
