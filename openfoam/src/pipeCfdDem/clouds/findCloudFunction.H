/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Function
    Foam::pipeCfdDem::findCloudFunction

Description
    The cloud's function object of type FunctionType (the first one), or
    nullptr when it has none.  The contact models and the flat DEM loop find
    the collision counter and the fluid torque this way.
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_findCloudFunction_H
#define pipeCfdDem_findCloudFunction_H

namespace Foam
{
namespace pipeCfdDem
{

template<class FunctionType, class CloudType>
FunctionType* findCloudFunction(const CloudType& cloud)
{
    auto& functions = const_cast<CloudType&>(cloud).functions();
    forAll(functions, i)
    {
        FunctionType* f = dynamic_cast<FunctionType*>(&functions[i]);
        if (f)
        {
            return f;
        }
    }
    return nullptr;
}

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
