// Fluid fraction by the divided method (docs/models.md, The fluid fraction): the solid volume of
// every particle's 64 parts in the cells holding them (dividedCoupling),
// bounded below by the packing limit; then its face values and the flux
// volume fraction when they exist.
fluidFractionTimer.cpuTimeIncrement();
alphac.primitiveFieldRef() =
    max(1.0 - coupling.solidVolume(cloud)/mesh.V().field(), alphacMin);
alphac.correctBoundaryConditions();
{
    const scalar stepCpu = fluidFractionTimer.cpuTimeIncrement();
    fluidFractionCpu += stepCpu;
    Info<< "Fluid fraction (64 parts): " << stepCpu << " s CPU this step, "
        << fluidFractionCpu << " s in all" << endl;
}
