/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Description
    Registers the project's cloud function objects for the solver's cloud
    (clouds/pipeCloud.H), selectable by type in <cloud>Properties'
    cloudFunctions.
\*---------------------------------------------------------------------------*/

#include "pipeCloud.H"
#include "CloudFunctionObject.H"

#include "FluidTorque.H"
#include "CollisionCounter.H"
#include "SlabSampler.H"

makeCloudFunctionObjectType(FluidTorque, pipeCloud);
makeCloudFunctionObjectType(CollisionCounter, pipeCloud);
makeCloudFunctionObjectType(SlabSampler, pipeCloud);
