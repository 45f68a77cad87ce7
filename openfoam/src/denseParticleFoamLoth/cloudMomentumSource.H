// Particle momentum source on the carrier phase (paper Eq. 2).  The cloud's
// semi-implicit source, per unit volume,
//     f = UTrans/(V dt) - UCoeff/(V dt) (U - U*),   U* the velocity at this call,
// is split so that each part is applied once and by one discrete operator:
//   - the drag coefficient's part, -UCoeff/(V dt) (U - U*), stays in the
//     momentum matrix, implicit in U and explicit in U*, cell-centred (it is
//     in 1/A and H of the pressure equation);
//   - the net force the particles exert, UTrans/(V dt), is cloudSUExplicit
//     and enters through the face flux (phicForces, UcEqn.H).
// Putting the whole explicit part UTrans/(V dt) + UCoeff/(V dt) U* through
// the flux (DPMFoam's split) applies UCoeff U*, twenty times the net force
// for 2 mm beads, by the flux-reconstruct operator while its implicit
// counterpart stays cell-centred: the two no longer cancel, and on the smoke
// case the water received +0.0028 N instead of the particles' -0.0057 N in
// the pressure-plane slab (momentumBalance function object).
alphacf = fvc::interpolate(alphac);
alphaPhic = alphacf*phic;
if (particlesTakePressureGradient)
{
    carrierPressureShare = alphacf;
}

fvVectorMatrix cloudSU(cloud.SU(Uc));
if (cloud.solution().coupled())
{
    cloudSUExplicit.primitiveFieldRef() =
        cloud.UTrans().field()/(mesh.V()*runTime.deltaTValue());
    // cloud.SU's source holds -(UTrans + UCoeff U*)/dt: keep the U* part
    cloudSU.source() += cloud.UTrans().field()/runTime.deltaTValue();
}
else
{
    cloudSUExplicit.primitiveFieldRef() = Zero;
}
cloudSUExplicit.correctBoundaryConditions();
