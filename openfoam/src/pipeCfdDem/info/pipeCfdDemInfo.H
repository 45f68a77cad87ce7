/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Description
    Build identity of libpipeCfdDem (its compile date and time), so
    that a run log says which build produced it (case.json adds the
    binaries' content hash and the git commit).
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDemInfo_H
#define pipeCfdDemInfo_H

#include "word.H"

namespace Foam
{
namespace pipeCfdDem
{
    //- "libpipeCfdDem_compiled_<date>_<time>"
    word buildInfo();
}
}

#endif
