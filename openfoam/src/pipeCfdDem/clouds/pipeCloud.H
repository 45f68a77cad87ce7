/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Typedef
    Foam::pipeParcel, Foam::pipeCloud

Description
    The parcel and cloud types the solver evolves: the one place that names
    them.  The parcel is the project's layer (PipeParcel: divided-method
    sources) on OpenFOAM's colliding kinematic parcel, the cloud the
    project's layer (PipeCloud: the choice of DEM loop) on OpenFOAM's
    colliding cloud; clouds/makePipeCloud.C
    instantiates OpenFOAM's submodel families for this cloud, and every
    project model registers for it (docs/contributing.md, "Rules of the house").
\*---------------------------------------------------------------------------*/

#ifndef pipeCloud_H
#define pipeCloud_H

#include "Cloud.H"
#include "KinematicCloud.H"
#include "CollidingCloud.H"
#include "KinematicParcel.H"
#include "CollidingParcel.H"
#include "PipeParcel.H"
#include "PipeCloud.H"

namespace Foam
{
    typedef PipeParcel<CollidingParcel<KinematicParcel<particle>>> pipeParcel;

    //- The colliding layer the collision, pair and wall models are built on
    //  (CollidingCloud hands them itself)
    typedef CollidingCloud<KinematicCloud<Cloud<pipeParcel>>> pipeCollidingCloud;

    typedef PipeCloud<pipeCollidingCloud> pipeCloud;
}

#endif
