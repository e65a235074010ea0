/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcRadialModel.H"
#include "ktcFoamFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::radialModels::ktcRadialModel::ktcRadialModel
(
    const dictionary& dict,
    const ktc_radial_model model
)
:
    radialModel(dict),
    model_(model),
    ownAlphaMax_(-1)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

ktc_radial_params
Foam::kineticTheoryModels::radialModels::ktcRadialModel::params
(
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    ktc_radial_params p;
    ktc_radial_params_default(&p);
    p.model = model_;
    p.eps_max = ownAlphaMax_ > 0 ? ownAlphaMax_ : alphaMax.value();
    p.eps_min_friction = alphaMinFriction.value();

    const int status = ktc_radial_params_check(&p);
    if (status != KTC_OK)
    {
        FatalErrorInFunction
            << "radial model " << ktc_radial_model_name(model_)
            << ": invalid parameters alphaMax = " << p.eps_max
            << " (allowed (0, 1)), alphaMinFriction = " << p.eps_min_friction
            << " (allowed (0, alphaMax)): "
            << ktcFoam::statusText(status).c_str()
            << exit(FatalError);
    }
    return p;
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::radialModels::ktcRadialModel::eval
(
    const volScalarField& alpha,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax,
    const bool derivative
) const
{
    const ktc_radial_params p(params(alphaMinFriction, alphaMax));

    tmp<volScalarField> tres
    (
        ktcFoam::newResultField(derivative ? "g0prime" : "g0", alpha, dimless)
    );

    ktcFoam::evaluate
    (
        type() + (derivative ? "::g0prime" : "::g0"),
        {&alpha},
        {&tres.ref()},
        [&p, derivative]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            return ktc_radial_g0_array
            (
                &p, n, in[0],
                derivative ? nullptr : out[0],
                derivative ? out[0] : nullptr,
                ibad
            );
        }
    );

    return tres;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::radialModels::ktcRadialModel::g0
(
    const volScalarField& alpha,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    return eval(alpha, alphaMinFriction, alphaMax, false);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::radialModels::ktcRadialModel::g0prime
(
    const volScalarField& alpha,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    return eval(alpha, alphaMinFriction, alphaMax, true);
}


// ************************************************************************* //
