/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "injectedSolids.H"
#include "Time.H"

namespace Foam
{
namespace pipeCfdDem
{
    defineTypeNameAndDebug(injectedSolids, 0);
}
}

Foam::pipeCfdDem::injectedSolids::injectedSolids
(
    const word& name,
    const objectRegistry& db
)
:
    regIOobject
    (
        IOobject
        (
            name,
            db.time().timeName(),
            db,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        )
    )
{}


Foam::pipeCfdDem::injectedSolids& Foam::pipeCfdDem::injectedSolids::New
(
    const word& name,
    const objectRegistry& db
)
{
    injectedSolids* ptr = db.getObjectPtr<injectedSolids>(name);
    if (!ptr)
    {
        ptr = new injectedSolids(name, db);
        ptr->store();
    }
    return *ptr;
}


void Foam::pipeCfdDem::injectedSolids::add(const scalar volume)
{
    const label index = db().time().timeIndex();
    if (index != timeIndex_)
    {
        timeIndex_ = index;
        volume_ = 0;
    }
    volume_ += volume;
}


Foam::scalar Foam::pipeCfdDem::injectedSolids::volume() const
{
    return db().time().timeIndex() == timeIndex_ ? volume_ : 0;
}
