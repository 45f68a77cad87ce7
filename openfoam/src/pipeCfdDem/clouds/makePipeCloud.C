/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Description
    Type names of the project's parcel and cloud, and OpenFOAM's submodel
    families instantiated for them (as OpenFOAM does for its
    basicKinematicCollidingCloud), so that every stock model stays
    selectable by name next to the project's own.
\*---------------------------------------------------------------------------*/

#include "pipeCloud.H"

#include "makeParcelCloudFunctionObjects.H"
#include "makeParcelForces.H"
#include "makeParcelDispersionModels.H"
#include "makeParcelTurbulenceDispersionModels.H"
#include "makeParcelInjectionModels.H"
#include "makeParcelCollisionModels.H"
#include "makeParcelPatchInteractionModels.H"
#include "makeParcelStochasticCollisionModels.H"
#include "makeParcelSurfaceFilmModels.H"

namespace Foam
{
    defineTemplateTypeNameAndDebug(pipeParcel, 0);
    defineTemplateTypeNameAndDebug(Cloud<pipeParcel>, 0);
}

makeParcelCloudFunctionObjects(pipeCloud);
makeParcelForces(pipeCloud);
makeParcelDispersionModels(pipeCloud);
makeParcelTurbulenceDispersionModels(pipeCloud);
makeParcelInjectionModels(pipeCloud);
// The pair and wall model tables are keyed by the colliding layer's type
makeParcelCollisionModels(pipeCollidingCloud);
makeParcelPatchInteractionModels(pipeCloud);
makeParcelStochasticCollisionModels(pipeCloud);
makeParcelSurfaceFilmModels(pipeCloud);
