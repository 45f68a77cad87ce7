// Which part of the pressure gradient the water takes (UcEqn.H, pEqn.H),
// face by face: carrierPressureShare multiplies the water's -grad p.
//   - The cloud has fullPressureGradient (the paper's F_p = -V_p grad p,
//     Eq. 20): the particles take -alpha_p grad p, so the water takes
//     -alpha_c grad p, the paper's Eq. 2 with F_p in the exchange force
//     written the other way round.  Share = alpha_c.
//   - The cloud has carrierPressureGradient (OpenFOAM's rho_c V DU_c/Dt, not
//     returned), OpenFOAM's coupled pressureGradient, or none: the water
//     takes the whole -grad p (DPMFoam's form).  Share = 1.
// The cloud's force list decides, so the two sides cannot disagree; two
// pressure-gradient forces at once would count the gradient twice.
bool particlesTakePressureGradient = false;
{
    const wordList pressureForces
    ({"fullPressureGradient", "carrierPressureGradient", "pressureGradient"});
    wordList found;
    forAll(cloud.forces(), forcei)
    {
        const word& type = cloud.forces()[forcei].type();
        if (pressureForces.found(type))
        {
            found.append(type);
        }
    }
    if (found.size() > 1)
    {
        FatalErrorInFunction
            << "cloud " << cloud.name() << " has " << found.size()
            << " pressure-gradient forces " << found << ": each counts the"
            << " pressure gradient on the particles, so it would be counted"
            << " more than once.  Allowed: one of " << pressureForces
            << exit(FatalError);
    }
    particlesTakePressureGradient =
        found.size() == 1 && found[0] == "fullPressureGradient";
    Info<< "Pressure gradient: the water takes "
        << (particlesTakePressureGradient ? "-alpha_c grad p" : "-grad p")
        << ", the particles "
        << (
               particlesTakePressureGradient ? "-V_p grad p (fullPressureGradient, paper Eq. 20)"
             : found.size() ? word(found[0]) : word("none")
           )
        << nl << endl;
}

surfaceScalarField carrierPressureShare
(
    IOobject
    (
        "carrierPressureShare",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    alphacf
);
if (!particlesTakePressureGradient)
{
    carrierPressureShare = dimensionedScalar("one", dimless, 1.0);
}
