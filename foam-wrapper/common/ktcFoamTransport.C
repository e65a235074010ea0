/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcFoamTransport.H"
#include "ktcFoamFields.H"
#include "ktcCoeffs.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ktcFoam::FoamTransport::FoamTransport
(
    const dictionary& coeffDict,
    const ktc_foam_transport_model model
)
:
    model_(model),
    L_("L", dimLength, 1)
{
    read(coeffDict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ktcFoam::FoamTransport::read(const dictionary& coeffDict)
{
    if (model_ == KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR)
    {
        L_ = readCoeff(coeffDict, "L", dimLength, positive());
    }
}


void Foam::ktcFoam::FoamTransport::evaluate
(
    const word& what,
    const transportInputs& args,
    volScalarField* nu,
    volScalarField* kappa
) const
{
    const ktc_foam_transport_model m = model_;
    const double L = L_.value();
    const double ev = args.e.value();
    if (nu)
    {
        ktcFoam::evaluate
        (
            what,
            {&args.alpha1, &args.Theta, &args.g0, &args.da},
            {nu},
            [m, L, ev]
            (
                std::size_t n, const double* const* in, double* const* out,
                std::size_t* ibad
            )
            {
                const ktc_cell_props pp{in[3], nullptr, 1};
                return ktc_foam_viscosity_array
                (
                    m, L, n, in[0], in[1], in[2], &pp, ev, out[0], ibad
                );
            }
        );
    }
    if (kappa)
    {
        ktcFoam::evaluate
        (
            what,
            {&args.alpha1, &args.Theta, &args.g0, &args.rho1, &args.da},
            {kappa},
            [m, L, ev]
            (
                std::size_t n, const double* const* in, double* const* out,
                std::size_t* ibad
            )
            {
                const ktc_cell_props pp(ktcFoam::cellProps(in, 4, 3));
                return ktc_foam_conductivity_array
                (
                    m, L, n, in[0], in[1], in[2], &pp, ev, out[0],
                    ibad
                );
            }
        );
    }
}


// ************************************************************************* //
