/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Description
    Registers the project's particle forces for the cloud the solver uses
    (clouds/pipeCloud.H), selectable by name in <cloud>Properties.
\*---------------------------------------------------------------------------*/

#include "pipeCloud.H"
#include "ParticleForce.H"

#include "DiFeliceDragForce.H"
#include "LothLiftForce.H"
#include "SaffmanMeiLiftForcePaper.H"
#include "MagnusLiftForce.H"
#include "CarrierPressureGradientForce.H"
#include "FullPressureGradientForce.H"

makeParticleForceModelType(DiFeliceDragForce, pipeCloud);
makeParticleForceModelType(LothLiftForce, pipeCloud);
makeParticleForceModelType(SaffmanMeiLiftForcePaper, pipeCloud);
makeParticleForceModelType(MagnusLiftForce, pipeCloud);
makeParticleForceModelType(CarrierPressureGradientForce, pipeCloud);
makeParticleForceModelType(FullPressureGradientForce, pipeCloud);
