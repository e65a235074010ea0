/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcGranularPressureModel.H"
#include "ktcFoamFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::granularPressureModels::ktcGranularPressureModel::
ktcGranularPressureModel
(
    const dictionary& dict,
    const word& type,
    const ktc_pressure_model model
)
:
    granularPressureModel(dict),
    model_(model),
    coeffName_(type + "::granularPressureCoeff"),
    coeffPrimeName_(type + "::granularPressureCoeffPrime")
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::ktcGranularPressureModel::
coeff
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField* g0prime,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    const bool prime = g0prime != nullptr;
    tmp<volScalarField> tc
    (
        ktcFoam::newResultField
        (
            prime ? "granularPressureCoeffPrime" : "granularPressureCoeff",
            alpha1,
            rho1.dimensions()
        )
    );

    const ktc_pressure_model m = model_;
    const double ev = e.value();

    // inputs alpha1, g0, rho1 and, for the derivative, g0prime
    const ktcFoam::kernel k = [m, ev, prime]
    (
        std::size_t n, const double* const* in, double* const* out,
        std::size_t* ibad
    )
    {
        const ktc_cell_props pp{nullptr, in[2], 1};
        return ktc_pressure_coeff_array
        (
            m, n, in[0], in[1], prime ? in[3] : nullptr, &pp, ev,
            prime ? nullptr : out[0], prime ? out[0] : nullptr, ibad
        );
    };
    if (prime)
    {
        ktcFoam::evaluate
        (
            coeffPrimeName_, {&alpha1, &g0, &rho1, g0prime}, {&tc.ref()}, k
        );
    }
    else
    {
        ktcFoam::evaluate(coeffName_, {&alpha1, &g0, &rho1}, {&tc.ref()}, k);
    }

    return tc;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::ktcGranularPressureModel::
granularPressureCoeff
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    return coeff(alpha1, g0, nullptr, rho1, e);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::ktcGranularPressureModel::
granularPressureCoeffPrime
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& g0prime,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    return coeff(alpha1, g0, &g0prime, rho1, e);
}


// ************************************************************************* //
