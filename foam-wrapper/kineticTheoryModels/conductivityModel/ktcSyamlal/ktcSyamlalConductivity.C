/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcSyamlalConductivity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{
    defineTypeNameAndDebug(ktcSyamlal, 0);
    addToRunTimeSelectionTable(conductivityModel, ktcSyamlal, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::conductivityModels::ktcSyamlal::ktcSyamlal
(
    const dictionary& dict
)
:
    ktcFoamConductivityModel(dict, typeName, KTC_FOAM_TRANSPORT_SYAMLAL)
{}


// ************************************************************************* //
