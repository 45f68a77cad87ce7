// Volume-averaged carrier momentum (paper Eq. 2), divided by rho_c:
//   d(alpha_c U)/dt + div(alpha_c phi U) - U (d alpha_c/dt + div(alpha_c phi))
//     = -grad p + div(alpha_c nuEff dev(2 S)) + f_pf/rho_c,
// with p the kinematic dynamic pressure (p_static - rho_c g.x)/rho_c, so the
// water feels the whole -grad p_static/rho_c + g, not alpha_c times it
// (DPMFoam's form).  The particles carry their buoyancy in their gravity
// force, m g (1 - rho_c/rho_p), and OpenFOAM's rho_c V DU/Dt
// (carrierPressureGradient); neither is returned to the water, and the
// mixture then carries its weight rho_m g and the pressure gradient once
// (the momentumBalance function object checks the balance every step).
// The implicit particle source (drag coefficient) is in the matrix; the
// pressure gradient and the net particle force enter through face fluxes
// (phicForces), which keeps them consistent with the pressure equation.
// Without g in the flux the discretisation cannot drive spurious currents
// (measured: 0.05 m/s in still water on the coarse O-grid with g in the
// flux, none without).
fvVectorMatrix UcEqn
(
    fvm::ddt(alphac, Uc) + fvm::div(alphaPhic, Uc)
  - fvm::Sp(fvc::ddt(alphac) + fvc::div(alphaPhic), Uc)
  + carrierTurbulence->divDevRhoReff(Uc)
 ==
    (1.0/rhoc)*cloudSU
);

UcEqn.relax();

volScalarField rAUc(1.0/UcEqn.A());
surfaceScalarField rAUcf("Dp", fvc::interpolate(rAUc));

surfaceScalarField phicForces(fvc::flux(rAUc*cloudSUExplicit/rhoc));

if (pimple.momentumPredictor())
{
    solve
    (
        UcEqn
     ==
        fvc::reconstruct
        (
            phicForces/rAUcf - fvc::snGrad(p)*mesh.magSf()
        )
    );
}
