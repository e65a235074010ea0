/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcGidaspowViscosity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{
    defineTypeNameAndDebug(ktcGidaspow, 0);
    addToRunTimeSelectionTable(viscosityModel, ktcGidaspow, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::viscosityModels::ktcGidaspow::ktcGidaspow
(
    const dictionary& dict
)
:
    ktcFoamViscosityModel(dict, typeName, KTC_FOAM_TRANSPORT_GIDASPOW)
{}


// ************************************************************************* //
