/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerViscosity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{
    defineTypeNameAndDebug(ktcPeiranoLeckner, 0);
    addToRunTimeSelectionTable(viscosityModel, ktcPeiranoLeckner, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::viscosityModels::ktcPeiranoLeckner::ktcPeiranoLeckner
(
    const dictionary& dict
)
:
    ktcFoam::viscosityModelOf<ktcFoam::PeiranoLecknerTransport>(dict, typeName)
{}


// ************************************************************************* //
