/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerConductivity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{
    defineTypeNameAndDebug(ktcPeiranoLeckner, 0);
    addToRunTimeSelectionTable(conductivityModel, ktcPeiranoLeckner, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::conductivityModels::ktcPeiranoLeckner::ktcPeiranoLeckner
(
    const dictionary& dict
)
:
    ktcFoam::conductivityModelOf<ktcFoam::PeiranoLecknerTransport>(dict, typeName)
{}


// ************************************************************************* //
