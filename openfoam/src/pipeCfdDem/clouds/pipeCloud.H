/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Typedef
    Foam::pipeParcel, Foam::pipeCloud

Description
    The parcel and cloud types the solver evolves: the one place that names
    them.  The parcel is the project's layer (PipeParcel: divided-method
    sources) on OpenFOAM's colliding kinematic parcel; clouds/makePipeCloud.C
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

namespace Foam
{
    typedef PipeParcel<CollidingParcel<KinematicParcel<particle>>> pipeParcel;

    typedef CollidingCloud<KinematicCloud<Cloud<pipeParcel>>> pipeCloud;
}

#endif
