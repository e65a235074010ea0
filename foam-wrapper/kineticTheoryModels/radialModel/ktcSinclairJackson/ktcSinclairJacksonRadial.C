/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcSinclairJacksonRadial.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{
    defineTypeNameAndDebug(ktcSinclairJackson, 0);
    addToRunTimeSelectionTable(radialModel, ktcSinclairJackson, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::radialModels::ktcSinclairJackson::ktcSinclairJackson
(
    const dictionary& dict
)
:
    ktcRadialModel(dict, KTC_RADIAL_FOAM_SINCLAIR_JACKSON)
{}


// ************************************************************************* //
