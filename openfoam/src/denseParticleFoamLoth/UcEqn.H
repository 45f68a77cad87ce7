// Volume-averaged carrier momentum (paper Eq. 2), divided by rho_c:
//   d(alpha_c U)/dt + div(alpha_c phi U) - U (d alpha_c/dt + div(alpha_c phi))
//     = -s grad p + div(alpha_c nuEff dev(2 S)) + f_pf/rho_c,
// with p the kinematic pressure less the water's hydrostatic head,
// (p_static - rho_c g.x)/rho_c, and s the water's share of its gradient
// (carrierPressureShare, pressureGradientForm.H):
//   - paper form (the cloud has fullPressureGradient, the default case):
//     s = alpha_c.  The water feels -alpha_c grad p_static + alpha_c rho_c g,
//     the particles m g - V_p grad p_static (gravity's buoyancy factor and
//     -V_p rho_c grad p), and f_pf returns only drag, lift and virtual mass;
//   - DPMFoam's form (carrierPressureGradient): s = 1.  The water feels the
//     whole -grad p_static + rho_c g, the particles m g (1 - rho_c/rho_p) and
//     rho_c V DU_c/Dt, neither returned.
// Either way the mixture carries its weight rho_m g and the pressure
// gradient once (the momentumBalance function object checks the water's
// share every step).
// The implicit particle source (drag coefficient) is in the matrix; the
// pressure gradient and the net particle force enter through face fluxes
// (phicForces), which keeps them consistent with the pressure equation;
// their cell values come from pipeCfdDem::reconstruct (OpenFOAM's formula,
// cellReconstruct.H: v1912's own can alias its operands).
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
        pipeCfdDem::reconstruct
        (
            phicForces/rAUcf - carrierPressureShare*fvc::snGrad(p)*mesh.magSf()
        )
    );
}
