// Volume-averaged carrier momentum (paper Eq. 2), divided by rho_c.  The
// implicit particle source (drag coefficient) is in the matrix; the pressure
// gradient and the explicit particle source enter through face fluxes
// (phicForces), which keeps them consistent with the pressure equation.
// p is the dynamic pressure (hydrostatic head of the water removed):
// alpha_c (-grad p_static/rho_c + g) = -alpha_c grad p exactly for constant
// rho_c, and without g in the flux the discretisation cannot drive spurious
// currents (measured: 0.05 m/s in still water on the coarse O-grid with g in
// the flux, none without).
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
