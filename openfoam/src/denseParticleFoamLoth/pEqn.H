// Pressure equation of the volume-averaged continuity (paper Eq. 1):
// d(alpha_c)/dt + div(alpha_c U_c) = 0, with the water's velocity
// U_c = HbyA - (1/A) s grad p + forces, s its share of the pressure gradient
// (carrierPressureShare: alpha_c in the paper's form, 1 in DPMFoam's).
{
    volVectorField HbyA(constrainHbyA(rAUc*UcEqn.H(), Uc, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + alphacf*rAUcf*fvc::ddtCorr(Uc, phic)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, Uc, p);
    }

    phiHbyA += phicForces;

    // Pressure boundary values consistent with the flux
    const surfaceScalarField pressureFluxCoeff(carrierPressureShare*rAUcf);
    constrainPressure(p, Uc, phiHbyA, pressureFluxCoeff);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphacf*carrierPressureShare*rAUcf, p)
         ==
            fvc::ddt(alphac) + fvc::div(alphacf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phic = phiHbyA - pEqn.flux()/alphacf;

            p.relax();

            Uc = HbyA
              + rAUc*pipeCfdDem::reconstruct((phicForces - pEqn.flux()/alphacf)/rAUcf);
            Uc.correctBoundaryConditions();
        }
    }
}

#include "carrierContinuityErrs.H"
