/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcLunPressure.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{
    defineTypeNameAndDebug(ktcLun, 0);
    addToRunTimeSelectionTable(granularPressureModel, ktcLun, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::granularPressureModels::ktcLun::ktcLun
(
    const dictionary& dict
)
:
    ktcGranularPressureModel(dict, typeName, KTC_PRESSURE_LUN)
{}


// ************************************************************************* //
