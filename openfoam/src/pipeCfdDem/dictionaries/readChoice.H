/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Function
    Foam::pipeCfdDem::readChoice

Description
    The word of a dictionary entry that names one of a fixed set of readings
    (the lift's slip, Loth's spin, the cloud's modulationSlip and
    fluidForces), or its default when the entry is absent.  Any other word
    stops the run with a FatalIOError that names the entry, the word given
    and the words allowed, before a step is taken.
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_readChoice_H
#define pipeCfdDem_readChoice_H

#include "dictionary.H"
#include "wordList.H"

namespace Foam
{
namespace pipeCfdDem
{

inline word readChoice
(
    const dictionary& dict,
    const word& key,
    const wordList& allowed,
    const word& byDefault
)
{
    const word value(dict.getOrDefault<word>(key, byDefault));
    if (!allowed.found(value))
    {
        FatalIOErrorInFunction(dict) << key << " " << value << ": expected ";
        forAll(allowed, i)
        {
            FatalIOError
                << (i == 0 ? "" : i + 1 < allowed.size() ? ", " : " or ")
                << allowed[i];
        }
        FatalIOError << exit(FatalIOError);
    }
    return value;
}

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
