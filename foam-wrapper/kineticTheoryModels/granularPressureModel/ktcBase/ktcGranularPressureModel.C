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
    tmp<volScalarField> tc
    (
        ktcFoam::newResultField("granularPressureCoeff", alpha1, rho1.dimensions())
    );

    const ktc_pressure_model m = model_;
    const double ev = e.value();

    ktcFoam::evaluate
    (
        coeffName_,
        {&alpha1, &g0, &rho1},
        {&tc.ref()},
        [m, ev]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_cell_props pp{nullptr, in[2], 1};
            return ktc_pressure_coeff_array
            (
                m, n, in[0], in[1], nullptr, &pp, ev, out[0], nullptr, ibad
            );
        }
    );

    return tc;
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
    tmp<volScalarField> tc
    (
        ktcFoam::newResultField("granularPressureCoeffPrime", alpha1, rho1.dimensions())
    );

    const ktc_pressure_model m = model_;
    const double ev = e.value();

    ktcFoam::evaluate
    (
        coeffPrimeName_,
        {&alpha1, &g0, &g0prime, &rho1},
        {&tc.ref()},
        [m, ev]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_cell_props pp{nullptr, in[3], 1};
            return ktc_pressure_coeff_array
            (
                m, n, in[0], in[1], in[2], &pp, ev, nullptr, out[0], ibad
            );
        }
    );

    return tc;
}


// ************************************************************************* //
