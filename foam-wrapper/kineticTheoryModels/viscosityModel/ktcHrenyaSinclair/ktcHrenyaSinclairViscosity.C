/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcHrenyaSinclairViscosity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{
    defineTypeNameAndDebug(ktcHrenyaSinclair, 0);
    addToRunTimeSelectionTable(viscosityModel, ktcHrenyaSinclair, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::viscosityModels::ktcHrenyaSinclair::ktcHrenyaSinclair
(
    const dictionary& dict
)
:
    ktcFoamViscosityModel(dict, typeName, KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR)
{}


// ************************************************************************* //
