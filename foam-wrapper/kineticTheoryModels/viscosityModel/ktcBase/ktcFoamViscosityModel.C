/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcFoamViscosityModel.H"
#include "ktcFoamFields.H"
#include "ktcCoeffs.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::viscosityModels::ktcFoamViscosityModel::
ktcFoamViscosityModel
(
    const dictionary& dict,
    const word& type,
    const ktc_foam_transport_model model
)
:
    viscosityModel(dict),
    model_(model),
    coeffDict_(dict.optionalSubDict(type + "Coeffs")),
    L_("L", dimLength, 1),
    type_(type)
{
    if (model_ == KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR)
    {
        L_ = ktcFoam::readCoeff(coeffDict_, "L", dimLength, ktcFoam::positive());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::viscosityModels::ktcFoamViscosityModel::nu
(
    const volScalarField& alpha1,
    const volScalarField& Theta,
    const volScalarField& g0,
    const volScalarField& rho1,
    const volScalarField& da,
    const dimensionedScalar& e
) const
{
    tmp<volScalarField> tnu
    (
        ktcFoam::newResultField
        (
            "nu",
            alpha1,
            da.dimensions()*sqrt(Theta.dimensions())
        )
    );

    const ktc_foam_transport_model m = model_;
    const double L = L_.value();
    const double ev = e.value();

    ktcFoam::evaluate
    (
        type_ + "::nu",
        {&alpha1, &Theta, &g0},
        {&da},
        {&tnu.ref()},
        [m, L, ev]
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            return ktc_foam_viscosity_array
            (
                m, L, n, in[0], in[1], in[2], uni[0], ev, out[0], ibad
            );
        }
    );

    return tnu;
}


bool Foam::kineticTheoryModels::viscosityModels::ktcFoamViscosityModel::read()
{
    coeffDict_ <<= dict_.optionalSubDict(type_ + "Coeffs");
    if (model_ == KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR)
    {
        L_ = ktcFoam::readCoeff(coeffDict_, "L", dimLength, ktcFoam::positive());
    }
    return true;
}


// ************************************************************************* //
