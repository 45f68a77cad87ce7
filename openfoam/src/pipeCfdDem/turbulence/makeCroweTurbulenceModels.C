/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Description
    Registers kEpsilonCrowe for the carrier phase's turbulence model type
    (PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>, whose
    RAS table lives in OpenFOAM's libDPMTurbulenceModels).
\*---------------------------------------------------------------------------*/

#include "PhaseIncompressibleTurbulenceModel.H"
#include "singlePhaseTransportModel.H"
#include "addToRunTimeSelectionTable.H"
#include "makeTurbulenceModel.H"
#include "RASModel.H"
#include "kEpsilonCrowe.H"

namespace Foam
{
    typedef PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>
        singlePhaseTransportModelPhaseIncompressibleTurbulenceModel;
    typedef RASModel<singlePhaseTransportModelPhaseIncompressibleTurbulenceModel>
        RASsinglePhaseTransportModelPhaseIncompressibleTurbulenceModel;
}

makeTemplatedTurbulenceModel
(
    singlePhaseTransportModelPhaseIncompressibleTurbulenceModel,
    RAS,
    kEpsilonCrowe
);
