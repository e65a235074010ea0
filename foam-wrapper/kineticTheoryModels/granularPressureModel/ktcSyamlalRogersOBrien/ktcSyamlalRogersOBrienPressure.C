/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcSyamlalRogersOBrienPressure.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{
    defineTypeNameAndDebug(ktcSyamlalRogersOBrien, 0);
    addToRunTimeSelectionTable(granularPressureModel, ktcSyamlalRogersOBrien, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::granularPressureModels::ktcSyamlalRogersOBrien::ktcSyamlalRogersOBrien
(
    const dictionary& dict
)
:
    ktcGranularPressureModel(dict, typeName, KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN)
{}


// ************************************************************************* //
