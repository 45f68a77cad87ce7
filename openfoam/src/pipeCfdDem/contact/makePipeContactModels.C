/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Description
    Registers the project's contact models (Hertz-Mindlin pair and wall
    models of pairCollision) and its inlet injection for the solver's cloud
    (clouds/pipeCloud.H), selectable by name in <cloud>Properties.
\*---------------------------------------------------------------------------*/

#include "pipeCloud.H"
#include "PairModel.H"
#include "WallModel.H"
#include "InjectionModel.H"

#include "HertzMindlinPair.H"
#include "HertzMindlinWall.H"
#include "PipeInletInjection.H"

makePairModelType(HertzMindlinPair, pipeCloud);
makeWallModelType(HertzMindlinWall, pipeCloud);
makeInjectionModelType(PipeInletInjection, pipeCloud);
