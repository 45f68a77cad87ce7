/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Typedef
    Foam::pipeCloud

Description
    The cloud type the solver evolves: the one place that names it.  For now
    OpenFOAM's colliding kinematic cloud; the project's own parcel layer
    (fluid-torque spin, random-walk state) replaces it here, and every model
    is then registered for that cloud (ARCHITECTURE.md, "Rules of the house").
\*---------------------------------------------------------------------------*/

#ifndef pipeCloud_H
#define pipeCloud_H

#include "basicKinematicCollidingCloud.H"

namespace Foam
{
    typedef basicKinematicCollidingCloud pipeCloud;
}

#endif
