/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::pipeCfdDem::injectedSolids

Description
    The solids volume that the particle injection placed in the domain during
    the current time step, on the mesh's registry as "<cloud>:injectedSolids":
    pipeInletInjection adds each particle it places, and the carrier's inlet
    (solidsDisplacingInletVelocity) lets in that much less water in the same
    step.  A value from an earlier time step reads as zero.

SourceFiles
    injectedSolids.C
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_injectedSolids_H
#define pipeCfdDem_injectedSolids_H

#include "regIOobject.H"
#include "objectRegistry.H"

namespace Foam
{
namespace pipeCfdDem
{

class injectedSolids
:
    public regIOobject
{
    label timeIndex_ = -1;
    scalar volume_ = 0;

public:

    TypeName("injectedSolids");

    injectedSolids(const word& name, const objectRegistry& db);

    //- The registry's object of this name, created (and owned by the
    //  registry) on first use
    static injectedSolids& New(const word& name, const objectRegistry& db);

    //- Add a volume placed during the current time step
    void add(const scalar volume);

    //- The volume placed during the current time step (m^3)
    scalar volume() const;

    virtual bool writeData(Ostream&) const
    {
        return true;
    }
};

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
