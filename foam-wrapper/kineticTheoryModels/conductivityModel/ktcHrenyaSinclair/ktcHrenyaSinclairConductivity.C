/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcHrenyaSinclairConductivity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{
    defineTypeNameAndDebug(ktcHrenyaSinclair, 0);
    addToRunTimeSelectionTable(conductivityModel, ktcHrenyaSinclair, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::conductivityModels::ktcHrenyaSinclair::ktcHrenyaSinclair
(
    const dictionary& dict
)
:
    ktcFoamConductivityModel(dict, typeName, KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR)
{}


// ************************************************************************* //
