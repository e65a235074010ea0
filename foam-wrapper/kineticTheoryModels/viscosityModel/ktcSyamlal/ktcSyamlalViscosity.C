/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcSyamlalViscosity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{
    defineTypeNameAndDebug(ktcSyamlal, 0);
    addToRunTimeSelectionTable(viscosityModel, ktcSyamlal, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::viscosityModels::ktcSyamlal::ktcSyamlal
(
    const dictionary& dict
)
:
    ktcFoamViscosityModel(dict, typeName, KTC_FOAM_TRANSPORT_SYAMLAL)
{}


// ************************************************************************* //
