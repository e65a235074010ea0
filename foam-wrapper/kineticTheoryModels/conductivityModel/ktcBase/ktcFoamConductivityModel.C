/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcFoamConductivityModel.H"
#include "ktcFoamFields.H"
#include "ktcCoeffs.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::conductivityModels::ktcFoamConductivityModel::
ktcFoamConductivityModel
(
    const dictionary& dict,
    const word& type,
    const ktc_foam_transport_model model
)
:
    conductivityModel(dict),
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
Foam::kineticTheoryModels::conductivityModels::ktcFoamConductivityModel::kappa
(
    const volScalarField& alpha1,
    const volScalarField& Theta,
    const volScalarField& g0,
    const volScalarField& rho1,
    const volScalarField& da,
    const dimensionedScalar& e
) const
{
    tmp<volScalarField> tkappa
    (
        ktcFoam::newResultField
        (
            "kappa",
            alpha1,
            rho1.dimensions()*da.dimensions()*sqrt(Theta.dimensions())
        )
    );

    const ktc_foam_transport_model m = model_;
    const double L = L_.value();
    const double ev = e.value();

    ktcFoam::evaluate
    (
        type_ + "::kappa",
        {&alpha1, &Theta, &g0},
        {&rho1, &da},
        {&tkappa.ref()},
        [m, L, ev]
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            return ktc_foam_conductivity_array
            (
                m, L, n, in[0], in[1], in[2], uni[0], uni[1], ev, out[0], ibad
            );
        }
    );

    return tkappa;
}


bool Foam::kineticTheoryModels::conductivityModels::ktcFoamConductivityModel::read()
{
    coeffDict_ <<= dict_.optionalSubDict(type_ + "Coeffs");
    if (model_ == KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR)
    {
        L_ = ktcFoam::readCoeff(coeffDict_, "L", dimLength, ktcFoam::positive());
    }
    return true;
}


// ************************************************************************* //
