/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcCarnahanStarlingRadial.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{
    defineTypeNameAndDebug(ktcCarnahanStarling, 0);
    addToRunTimeSelectionTable(radialModel, ktcCarnahanStarling, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::radialModels::ktcCarnahanStarling::ktcCarnahanStarling
(
    const dictionary& dict
)
:
    ktcRadialModel(dict, KTC_RADIAL_FOAM_CARNAHAN_STARLING)
{}


// ************************************************************************* //
