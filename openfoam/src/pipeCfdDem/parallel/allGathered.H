/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Function
    Foam::pipeCfdDem::allGathered

Description
    Each processor's value, indexed by processor, on every processor
    (Pstream::gatherList to the master, then scatterList back; v1912 has no
    all-gather of lists).  Used where a processor needs what the others hold
    near its own part of the pipe: the inlet's recent parcels
    (PipeInletInjection), the mesh wall's faces and the halo boxes (PipeCloud's
    flat loop).  Collective: every processor calls it.
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_allGathered_H
#define pipeCfdDem_allGathered_H

#include "Pstream.H"
#include "List.H"

namespace Foam
{
namespace pipeCfdDem
{

template<class T>
List<T> allGathered(const T& mine)
{
    List<T> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = mine;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    return all;
}

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
