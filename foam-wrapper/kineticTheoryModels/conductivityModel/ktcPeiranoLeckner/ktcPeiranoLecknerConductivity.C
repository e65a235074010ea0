/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerConductivity.H"
#include "ktcFoamFields.H"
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
    conductivityModel(dict),
    coeffDict_(dict.optionalSubDict(typeName + "Coeffs")),
    transport_(coeffDict_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::conductivityModels::ktcPeiranoLeckner::kappa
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
        ktcFoam::newField("kappa", alpha1, rho1.dimensions()*da.dimensions()*sqrt(Theta.dimensions()))
    );

    transport_.evaluate
    (
        "ktcPeiranoLeckner::kappa", alpha1, Theta, g0, rho1, da, e, nullptr, &tres.ref()
    );

    return tres;
}


bool Foam::kineticTheoryModels::conductivityModels::ktcPeiranoLeckner::read()
{
    coeffDict_ <<= dict_.optionalSubDict(typeName + "Coeffs");
    transport_.read(coeffDict_);
    return true;
}


// ************************************************************************* //
