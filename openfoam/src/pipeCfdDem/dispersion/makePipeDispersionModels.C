/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Description
    Registers the project's dispersion model (the paper's random walk) for the
    solver's cloud (clouds/pipeCloud.H).
\*---------------------------------------------------------------------------*/

#include "pipeCloud.H"
#include "DispersionModel.H"

#include "PaperRandomWalk.H"

makeDispersionModelType(PaperRandomWalk, pipeCloud);
