// Courant number of the carrier-phase flux (mean and maximum over cells).
scalar CoNum = 0.0;
{
    scalar meanCoNum = 0.0;
    if (mesh.nInternalFaces())
    {
        const scalarField sumPhi
        (
            fvc::surfaceSum(mag(phic))().primitiveField()
        );
        CoNum = 0.5*gMax(sumPhi/mesh.V().field())*runTime.deltaTValue();
        meanCoNum =
            0.5*(gSum(sumPhi)/gSum(mesh.V().field()))*runTime.deltaTValue();
    }
    Info<< "Courant Number mean: " << meanCoNum << " max: " << CoNum << endl;
}
