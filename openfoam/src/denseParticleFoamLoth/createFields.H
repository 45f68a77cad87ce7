// Carrier-phase fields, the cloud and the carrier turbulence model.
// Every carrier field carries the phase name (U.water, alpha.water, ...).

#include "readGravitationalAcceleration.H"

const word carrierName
(
    IOdictionary
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ
        )
    ).get<word>("continuousPhase")
);

Info<< "Reading field " << IOobject::groupName("U", carrierName) << nl << endl;
volVectorField Uc
(
    IOobject
    (
        IOobject::groupName("U", carrierName),
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field p (kinematic dynamic pressure)\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

surfaceScalarField phic
(
    IOobject
    (
        IOobject::groupName("phi", carrierName),
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    linearInterpolate(Uc) & mesh.Sf()
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel carrierTransport(Uc, phic);

const dimensionedScalar rhocValue
(
    IOobject::groupName("rho", carrierName),
    dimDensity,
    carrierTransport
);

volScalarField rhoc
(
    IOobject
    (
        rhocValue.name(),
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    rhocValue
);

volScalarField muc
(
    IOobject
    (
        IOobject::groupName("mu", carrierName),
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    rhoc*carrierTransport.nu()
);

// The fluid fraction exists before the cloud: drag models look it up by name.
volScalarField alphac
(
    IOobject
    (
        IOobject::groupName("alpha", carrierName),
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero)
);

const word cloudName(args.get<word>("cloud", "kinematicCloud"));
Info<< "Constructing particle cloud " << cloudName << endl;
Foam::pipeCloud cloud(cloudName, rhoc, Uc, muc, g);

// The divided method's bookkeeping: the fluid fraction and the cloud's
// carrier sources spread over the cells holding each particle's 64 parts
// (and along the axis by the cloud's volumeSpread entry).
Foam::pipeCfdDem::dividedCoupling& coupling
(
    Foam::pipeCfdDem::dividedCoupling::New(mesh, cloud.particleProperties())
);

// Lower bound of the fluid fraction, from the cloud's packing limit.
const scalar alphacMin
(
    1.0
  - cloud.particleProperties().subDict("constantProperties")
       .get<scalar>("alphaMax")
);

// CPU time of the fluid-fraction step (reported each step: its share of the run)
cpuTime fluidFractionTimer;
cpuTime stepTimer;  // the step's split (denseParticleFoamLoth.C)
scalar fluidFractionCpu = 0;

#include "updateFluidFraction.H"

// A run that starts with parcels in the pipe (a resume) keeps the fluid
// fraction's old time from here on, so that the first step's update
// (updateFluidFraction.H, primitiveFieldRef) stores this value as the old
// one.  Without it the first ddt(alphac) asked for the old time only after
// the update and got the new value: a zero ddt that dropped that step's
// change of the solids volume from the continuity equation, and the water
// column surged by one bead's volume and back in the first two steps of
// every resume (+-30 N round a 5.6 N pressure force between the paper
// mesh's planes).  A run that starts with none takes its first step's
// fraction as its initial state (the old time is then made from it): what
// that step injects was there from the start, not water displaced within
// one step.  That is the pre-filled pipe of make bench, all its beads
// injected at once: with their volume as a ddt, the paper mesh's first
// step's Courant number rose from 0.085 to 6.1 and the second step blew
// up (the smoke pipe's: 0.095 to 0.31).
if (returnReduce(cloud.size(), sumOp<label>()) > 0)
{
    alphac.oldTime();
}

surfaceScalarField alphacf("alphacf", fvc::interpolate(alphac));
surfaceScalarField alphaPhic
(
    IOobject::groupName("alphaPhi", carrierName),
    alphacf*phic
);

#include "pressureGradientForm.H"

autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>>
carrierTurbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alphac,
        Uc,
        alphaPhic,
        phic,
        carrierTransport
    )
);

// Explicit part of the particle momentum source per unit volume (filled each
// step by cloudMomentumSource.H).
volVectorField cloudSUExplicit
(
    IOobject
    (
        "cloudSUExplicit",
        runTime.timeName(),
        mesh
    ),
    mesh,
    dimensionedVector(dimForce/dimVolume, Zero),
    zeroGradientFvPatchVectorField::typeName
);
