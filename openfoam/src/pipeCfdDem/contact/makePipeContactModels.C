/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Description
    Registers the project's contact models (the pipePairCollision collision
    model, the Hertz-Mindlin pair and wall models) and its inlet injection
    for the solver's cloud (clouds/pipeCloud.H), selectable by name in
    <cloud>Properties.
\*---------------------------------------------------------------------------*/

#include "pipeCloud.H"
#include "CollisionModel.H"
#include "PairModel.H"
#include "WallModel.H"
#include "InjectionModel.H"

#include "PipePairCollision.H"
#include "HertzMindlinPair.H"
#include "HertzMindlinWall.H"
#include "PipeInletInjection.H"

makeCollisionModelType(PipePairCollision, pipeCloud);
makePairModelType(HertzMindlinPair, pipeCollidingCloud);
makeWallModelType(HertzMindlinWall, pipeCollidingCloud);
makeInjectionModelType(PipeInletInjection, pipeCloud);
