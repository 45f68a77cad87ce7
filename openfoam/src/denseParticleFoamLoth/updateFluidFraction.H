// Fluid fraction from the cloud's solid volume fraction (PHYSICS.md 6),
// bounded below by the packing limit; then its face values and the flux
// volume fraction when they exist.
alphac = max(1.0 - cloud.theta(), alphacMin);
alphac.correctBoundaryConditions();
