/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Description
    Registers the foam-wrapper RAS models in twoPhaseEulerFoam's
    phaseModelPhaseCompressibleTurbulenceModel RAS table.

\*---------------------------------------------------------------------------*/

#include "PhaseCompressibleTurbulenceModel.H"
#include "phaseModel.H"
#include "twoPhaseSystem.H"
#include "addToRunTimeSelectionTable.H"
#include "makeTurbulenceModel.H"

#include "ThermalDiffusivity.H"
#include "EddyDiffusivity.H"

#include "laminarModel.H"
#include "RASModel.H"
#include "LESModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeTurbulenceModelTypes
(
    volScalarField,
    volScalarField,
    compressibleTurbulenceModel,
    PhaseCompressibleTurbulenceModel,
    ThermalDiffusivity,
    phaseModel
);

#include "ktcPeiranoLecknerKineticTheory.H"
makeTurbulenceModel
(
    phaseModelPhaseCompressibleTurbulenceModel,
    RAS,
    ktcPeiranoLecknerKineticTheory
);

#include "ktcMixingLengthPsi.H"
makeTurbulenceModel
(
    phaseModelPhaseCompressibleTurbulenceModel,
    RAS,
    ktcMixingLengthPsi
);

#include "ktcOneEquationKL.H"
makeTurbulenceModel
(
    phaseModelPhaseCompressibleTurbulenceModel,
    RAS,
    ktcOneEquationKL
);

// ************************************************************************* //
