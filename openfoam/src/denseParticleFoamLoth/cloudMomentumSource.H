// Particle momentum source on the carrier phase (PHYSICS.md 1).  The cloud
// returns it as a matrix: its diagonal is the implicit drag coefficient and
// stays in UcEqn (and hence in 1/A of the pressure equation); its explicit
// part is moved to cloudSUExplicit and enters the face flux with gravity.
alphacf = fvc::interpolate(alphac);
alphaPhic = alphacf*phic;

fvVectorMatrix cloudSU(cloud.SU(Uc));
cloudSUExplicit.primitiveFieldRef() = -cloudSU.source()/mesh.V();
cloudSUExplicit.correctBoundaryConditions();
cloudSU.source() = Zero;
