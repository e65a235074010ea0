/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcLunSavageRadial.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{
    defineTypeNameAndDebug(ktcLunSavage, 0);
    addToRunTimeSelectionTable(radialModel, ktcLunSavage, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::radialModels::ktcLunSavage::ktcLunSavage
(
    const dictionary& dict
)
:
    ktcRadialModel(dict, KTC_RADIAL_FOAM_LUN_SAVAGE)
{}


// ************************************************************************* //
