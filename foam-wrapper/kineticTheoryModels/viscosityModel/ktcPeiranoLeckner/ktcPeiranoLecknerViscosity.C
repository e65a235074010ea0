/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerViscosity.H"
#include "ktcFoamFields.H"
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
    viscosityModel(dict),
    coeffDict_(dict.optionalSubDict(typeName + "Coeffs")),
    transport_(coeffDict_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::viscosityModels::ktcPeiranoLeckner::nu
(
    const volScalarField& alpha1,
    const volScalarField& Theta,
    const volScalarField& g0,
    const volScalarField& rho1,
    const volScalarField& da,
    const dimensionedScalar& e
) const
{
    tmp<volScalarField> tres
    (
        ktcFoam::newField("nu", alpha1, da.dimensions()*sqrt(Theta.dimensions()))
    );

    transport_.evaluate
    (
        "ktcPeiranoLeckner::nu", alpha1, Theta, g0, rho1, da, e, &tres.ref(), nullptr
    );

    return tres;
}


bool Foam::kineticTheoryModels::viscosityModels::ktcPeiranoLeckner::read()
{
    coeffDict_ <<= dict_.optionalSubDict(typeName + "Coeffs");
    transport_.read(coeffDict_);
    return true;
}


// ************************************************************************* //
