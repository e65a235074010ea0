/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

    ktcPeiranoLecknerKineticTheory: the terms of the granular energy equation (5)

\*---------------------------------------------------------------------------*/

#include "wallDist.H"
#include "ktcPeiranoLecknerKineticTheory.H"
#include "twoPhaseSystem.H"
#include "ktcFoamFields.H"
#include "ktc/pressure.h"
#include "ktc/energy.h"
#include "ktc/turbulence.h"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::PsCoeff
(
    const volScalarField& alpha,
    const volScalarField& g0
) const
{
    const volScalarField& rho = phase_.rho();
    tmp<volScalarField> tPsCoeff
    (
        ktcFoam::newField("PsCoeff", alpha, rho.dimensions())
    );
    const double ev = e_.value();
    ktcFoam::evaluate
    (
        typeName + "::PsCoeff",
        {&alpha, &g0, &rho},
        {&tPsCoeff.ref()},
        [ev]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_cell_props pp{nullptr, in[2], 1};
            return ktc_pressure_coeff_array
            (
                KTC_PRESSURE_LUN, n, in[0], in[1], nullptr, &pp, ev,
                out[0], nullptr, ibad
            );
        }
    );
    return tPsCoeff;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::shearWork
(
    const volTensorField& gradU
) const
{
    // tau : grad U with the Peirano-Leckner shear and bulk viscosities (the
    // clip of negative discrete values is the balance's, energyTerms)
    const volScalarField& rho = phase_.rho();
    const volSymmTensorField D(symm(gradU));
    return tmp<volScalarField>
    (
        new volScalarField
        (
            "shearWork",
            rho*((2.0*nut_*D + (lambda_ - (2.0/3.0)*nut_)*tr(D)*I) && gradU)
        )
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::gasSource
(
    const volScalarField& alpha,
    label& nFloor
) const
{
    // S of eqs. (10)-(11), explicit and >= 0; evaluated at
    // max(Theta, ThetaSmall) (singular as 1/sqrt(Theta))
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const phaseModel& gas = fluid.otherPhase(phase_);
    const volScalarField& rho = phase_.rho();
    tmp<volScalarField> tda(phase_.d());
    const volScalarField& da = tda();

    const volScalarField muEff("muEffGas", gas.turbulence().muEff());
    const volScalarField slip2("slip2", magSqr(U_ - gas.U()));
    volScalarField ThetaEval("ThetaEval", max(Theta_, ThetaSmall_));
    forAll(Theta_, celli)
    {
        if (Theta_[celli] < ThetaSmall_.value()) ++nFloor;
    }
    tmp<volScalarField> tS
    (
        ktcFoam::newField
        (
            "gasSource", alpha, rho.dimensions()*sqr(dimVelocity)/dimTime
        )
    );
    if (transportedK())
    {
        // Simonin's model in full: beta k12 with the gas's transported k, the
        // k12 of the stresses and of the gas's particle term (riser1d's
        // model.eddyViscosity kl with model.sourceForm simonin)
        const volScalarField beta("beta", dragK());
        volScalarField k12(ktcFoam::newField("k12", alpha, sqr(dimVelocity)));
        transportedCovariance(beta, k12, nullptr);
        tS.ref() = beta*k12;
        return tS;
    }
    if (sourceSimonin_)
    {
        // Simonin's covariance source beta k12 (closures-c
        // ktc_simonin_source_algebraic_array: the k the gas's eddy viscosity
        // implies over Nikuradse's mixing length of the wall distance, as
        // riser1d's model.sourceForm simonin); cos theta = 1 (slip and
        // particle velocity aligned, as in fully developed upflow)
        const volScalarField& y = wallDist::New(this->mesh_).y();
        const double Rpipe = sourceR_;
        ktc_kl_params kp;
        ktc_kl_params_default(&kp);
        const double Cmu = kp.C_mu;
        const volScalarField rhoGas("rhoGas", gas.rho());
        const volScalarField mutGas("mutGas", gas.rho()*gas.turbulence().nut());
        const volScalarField beta("beta", dragK());
        ktcFoam::evaluate
        (
            typeName + "::simoninSource",
            {&rhoGas, &y, &mutGas, &alpha, &ThetaEval, &beta, &slip2, &rho, &da},
            {&tS.ref()},
            [Rpipe, Cmu]
            (
                std::size_t n, const double* const* in, double* const* out,
                std::size_t* ibad
            )
            {
                const ktc_cell_props pp(ktcFoam::cellProps(in, 8, 7));
                return ktc_simonin_source_algebraic_array
                (
                    Cmu, 1.0, Rpipe, n, in[0], &pp, in[1], in[2], in[3], in[4],
                    in[5], in[6], out[0], ibad
                );
            }
        );
        return tS;
    }
    const ktc_gas_source_params gp(gasSourceParams());
    ktcFoam::evaluate
    (
        typeName + "::gasTurbulenceSource",
        {&alpha, &muEff, &slip2, &ThetaEval, &rho, &da},
        {&tS.ref()},
        [&gp]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_cell_props pp(ktcFoam::cellProps(in, 5, 4));
            return ktc_gas_source_array
            (
                &gp, n, in[0], in[1], &pp, in[2], in[3],
                out[0], nullptr, ibad
            );
        }
    );
    return tS;
}


Foam::dimensionSet
Foam::RASModels::ktcPeiranoLecknerKineticTheory::dimEnergyRate() const
{
    return phase_.rho().dimensions()*sqr(dimVelocity)/dimTime;
}


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::energyTerms
(
    const volScalarField& alpha,
    const volScalarField& beta,
    const volScalarField& shearWork,
    const volScalarField& source,
    const volScalarField& conduction,
    const volScalarField& pressureWork,
    const energyTermOutputs& out,
    const bool internalOnly,
    label& nClip
) const
{
    const volScalarField& rho = phase_.rho();
    tmp<volScalarField> tda(phase_.d());
    const volScalarField& da = tda();
    const double ev = e_.value();
    const double amax = alphaMax_.value();
    const ktc_energy_options opts(terms_);
    std::size_t nc = 0;

    // closures-c ktc_energy_balance_array over one part: inputs in the order
    // of the lists below, the density in[8] and the diameter in[9]
    const ktcFoam::kernel balance = [&opts, ev, amax, &nc]
    (
        std::size_t n, const double* const* in, double* const* o,
        std::size_t* ibad
    )
    {
        const ktc_particle p{0.0, 0.0, ev, amax};
        const ktc_cell_props pp(ktcFoam::cellProps(in, 9, 8));
        const ktc_energy_cells c
        {
            in[0], in[1], in[2], in[3], in[4], in[5], nullptr, in[6], in[7]
        };
        const ktc_energy_fields f
        {
            o[0], o[1], o[2], o[3], o[4], o[5], nullptr, o[6], o[7]
        };
        std::size_t k = 0;
        const int st = ktc_energy_balance_array(&opts, &p, &pp, n, &c, &f, &k, ibad);
        nc += k;
        return st;
    };

    const word what(typeName + "::energyTerms");
    if (internalOnly)
    {
        // The cells only (what the matrix reads), clipped cells counted
        ktcFoam::evaluateInternal
        (
            what,
            {
                &alpha.primitiveField(),
                &Theta_.primitiveField(),
                &gs0_.primitiveField(),
                &beta.primitiveField(),
                &shearWork.primitiveField(),
                &source.primitiveField(),
                &conduction.primitiveField(),
                &pressureWork.primitiveField(),
                &rho.primitiveField(),
                &da.primitiveField()
            },
            {
                &out.production.primitiveFieldRef(),
                &out.source.primitiveFieldRef(),
                &out.conduction.primitiveFieldRef(),
                &out.pressureWork.primitiveFieldRef(),
                &out.collisional.primitiveFieldRef(),
                &out.drag.primitiveFieldRef(),
                &out.gamma.primitiveFieldRef(),
                &out.J1.primitiveFieldRef()
            },
            balance
        );
        nClip += label(nc);
    }
    else
    {
        ktcFoam::evaluate
        (
            what,
            {
                &alpha,
                &Theta_,
                &gs0_,
                &beta,
                &shearWork,
                &source,
                &conduction,
                &pressureWork,
                &rho,
                &da
            },
            {
                &out.production, &out.source, &out.conduction,
                &out.pressureWork, &out.collisional, &out.drag, &out.gamma,
                &out.J1
            },
            balance
        );
    }
}


// ************************************************************************* //
