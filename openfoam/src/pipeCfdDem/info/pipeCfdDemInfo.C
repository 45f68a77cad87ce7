#include "pipeCfdDemInfo.H"

Foam::word Foam::pipeCfdDem::buildInfo()
{
    return word("libpipeCfdDem_compiled_" __DATE__ "_" __TIME__, false);
}
