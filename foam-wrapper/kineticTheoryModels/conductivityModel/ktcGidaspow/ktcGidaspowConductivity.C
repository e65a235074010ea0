/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcGidaspowConductivity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{
    defineTypeNameAndDebug(ktcGidaspow, 0);
    addToRunTimeSelectionTable(conductivityModel, ktcGidaspow, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::conductivityModels::ktcGidaspow::ktcGidaspow
(
    const dictionary& dict
)
:
    ktcFoamConductivityModel(dict, typeName, KTC_FOAM_TRANSPORT_GIDASPOW)
{}


// ************************************************************************* //
