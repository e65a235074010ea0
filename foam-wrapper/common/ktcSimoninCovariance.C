/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcSimoninCovariance.H"
#include "ktcFoamFields.H"
#include "wallDist.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::ktcFoam::simoninKlCovariance
(
    const word& caller,
    const phaseModel& particles,
    const phaseModel& gas,
    const volScalarField& k,
    const volScalarField& Theta,
    const volScalarField& beta,
    const ktc_kl_params& kp,
    const scalar R,
    volScalarField& k12,
    volScalarField* t12t
)
{
    const volScalarField& y = wallDist::New(k.mesh()).y();
    const volScalarField alpha("alpha", max(particles, scalar(0)));
    const volScalarField rhoGas("rhoGas", gas.rho());
    const volScalarField rhoS("rhoS", particles.rho());
    tmp<volScalarField> tda(particles.d());
    const volScalarField slip2("slip2", magSqr(particles.U() - gas.U()));
    const volScalarField kPos("kPos", max(k, dimensionedScalar(k.dimensions(), Zero)));
    volScalarField unused(newField("unused", alpha, dimTime));
    const ktc_kl_params p = kp;
    const double Rpipe = R;
    evaluate
    (
        caller + "::simoninCovariance",
        {&rhoGas, &y, &kPos, &alpha, &Theta, &beta, &slip2, &rhoS, &tda()},
        {&k12, t12t ? t12t : &unused},
        [p, Rpipe]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_cell_props pp(cellProps(in, 8, 7));
            return ktc_simonin_kl_array
            (
                &p, 1.0, Rpipe, n, in[0], &pp, in[1], in[2], in[3], in[4],
                in[5], in[6], out[0], out[1], ibad
            );
        }
    );
}


// ************************************************************************* //
