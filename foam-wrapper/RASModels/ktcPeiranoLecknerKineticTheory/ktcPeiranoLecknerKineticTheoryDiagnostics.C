/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

    ktcPeiranoLecknerKineticTheory: diagnostics (writeDiagnostics on)

\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerKineticTheory.H"
#include "twoPhaseSystem.H"
#include "ktcFoamFields.H"
#include "ktc/transport.h"
#include "ktc/energy.h"
#include "ktc/regime.h"
#include "IOmanip.H"
#include "fvOptions.H"
#include "wallFvPatch.H"
#include "uniformDimensionedFields.H"
#include "ktcMeanSuperficialVelocityForce.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::volScalarField&
Foam::RASModels::ktcPeiranoLecknerKineticTheory::diagnosticField
(
    const label i,
    const word& name,
    const dimensionSet& dims
)
{
    if (diagnostics_.size() <= i)
    {
        diagnostics_.resize(i + 1);
    }
    if (!diagnostics_.set(i))
    {
        diagnostics_.set
        (
            i,
            new volScalarField
            (
                IOobject
                (
                    IOobject::groupName(name, phase_.name()),
                    runTime_.timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::AUTO_WRITE
                ),
                mesh_,
                dimensionedScalar(dims, Zero)
            )
        );
    }
    return diagnostics_[i];
}


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::diagnostics
(
    const volScalarField& alpha,
    const volScalarField& beta,
    const volTensorField& gradU
)
{
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const phaseModel& gas = fluid.otherPhase(phase_);
    const volScalarField& rho = phase_.rho();
    tmp<volScalarField> tda(phase_.d());
    const volScalarField& da = tda();
    const double ev = e_.value();
    const double Lfree = freePathLength_;
    const int form = freePathForm_;
    const ktc_pl_foam_options opts(stressOptions());

    // Cap of the time scales where their rate is 0 [s]
    const double tMax = GREAT;

    // Peirano-Leckner parts at the new Theta: the drag's 1/t12_x (A4),
    // nu_t (A3), nu_c (A2) of the model as solved, 1/t2_c (A5)
    volScalarField invT12x(ktcFoam::newField("invT12x", alpha, inv(dimTime)));
    volScalarField nuT(ktcFoam::newField("nuT", alpha, dimViscosity));
    volScalarField nuC(ktcFoam::newField("nuC", alpha, dimViscosity));
    volScalarField invT2c(ktcFoam::newField("invT2c", alpha, inv(dimTime)));
    volScalarField k12(ktcFoam::newField("k12", alpha, sqr(dimVelocity)));
    volScalarField t12t(ktcFoam::newField("t12t", alpha, dimTime));
    const bool cov = stressCovariance(beta, k12, t12t);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::PeiranoLeckner",
        {&alpha, &Theta_, &gs0_, &beta, &rho, &da, &k12, &t12t},
        {&invT12x, &nuT, &nuC, &invT2c},
        [ev, cov, opts, Lfree, form]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_pl_params p{0.0, 0.0, ev, Lfree, form};
            const ktc_cell_props pp(ktcFoam::cellProps(in, 5, 4));
            const ktc_pl_foam_fields f
            {
                nullptr, nullptr, out[0], out[1], out[2], out[3]
            };
            return ktc_pl_foam_cov_array
            (
                &p, &pp, &opts, n, in[0], in[1], in[2], in[3],
                cov ? in[6] : nullptr, cov ? in[7] : nullptr, &f, ibad
            );
        }
    );

    // Time scales
    const auto timeScale = [tMax]
    (
        std::size_t n, const double* const* in, double* const* out,
        std::size_t* ibad
    )
    {
        return ktc_time_scale_array(n, in[0], tMax, out[0], ibad);
    };
    volScalarField& t12x = diagnosticField(0, "t12x", dimTime);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::t12x", {&invT12x}, {&t12x}, timeScale
    );
    volScalarField& t2c = diagnosticField(1, "t2c", dimTime);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::t2c", {&invT2c}, {&t2c}, timeScale
    );
    const volScalarField shearGas("magGradUGas", mag(fvc::grad(gas.U())));
    volScalarField& tEddy = diagnosticField(2, "tEddy", dimTime);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::tEddy",
        {&shearGas},
        {&tEddy},
        [tMax]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            return ktc_eddy_time_array(n, in[0], tMax, out[0], ibad);
        }
    );

    // Numbers
    volScalarField& St = diagnosticField(3, "St", dimless);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::St",
        {&t12x, &tEddy},
        {&St},
        []
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            return ktc_stokes_number_array(n, in[0], in[1], out[0], ibad);
        }
    );
    const volScalarField rhoGas("rhoGas", gas.rho());
    const volScalarField muGas("muGas", gas.mu());
    const volScalarField magUr("magUr", mag(U_ - gas.U()));
    volScalarField& Rep = diagnosticField(4, "Rep", dimless);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::Rep",
        {&alpha, &rhoGas, &muGas, &magUr, &da},
        {&Rep},
        []
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_cell_props pp{in[4], nullptr, 1};
            return ktc_particle_reynolds_array
            (
                n, in[0], in[1], in[2], &pp, in[3], out[0], ibad
            );
        }
    );
    volScalarField& nucByNut = diagnosticField(5, "nucByNut", dimless);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::nucByNut",
        {&nuC, &nuT},
        {&nucByNut},
        []
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            // Theta = 0 (nu_t = 0, documented singular limit): 0
            for (std::size_t i = 0; i < n; ++i)
            {
                const int st = ktc_collisional_ratio(in[0][i], in[1][i], out[0] + i);
                if (st == KTC_ESINGULAR)
                {
                    out[0][i] = 0;
                }
                else if (st != KTC_OK)
                {
                    *ibad = i;
                    return st;
                }
            }
            return int(KTC_OK);
        }
    );

    // Terms of eq. (5) per unit volume: contributions to the right-hand side
    const dimensionSet dimRate(dimEnergyRate());
    volScalarField& production = diagnosticField(6, "ThetaProduction", dimRate);
    volScalarField& conduction = diagnosticField(7, "ThetaConduction", dimRate);
    volScalarField& pressureWork = diagnosticField(8, "ThetaPressureWork", dimRate);
    volScalarField& collisional =
        diagnosticField(9, "ThetaCollisionalDissipation", dimRate);
    volScalarField& drag = diagnosticField(10, "ThetaDragDissipation", dimRate);
    volScalarField& source = diagnosticField(11, "ThetaGasSource", dimRate);
    const dimensionedScalar zero(dimRate, Zero);

    // the parts the discretisation gives (zero where a term is off), the
    // local terms by closures-c (energyTerms)
    label nClip = 0, nFloor = 0;
    const volScalarField work
    (
        terms_.shear_production ? shearWork(gradU) : zero*alpha
    );
    const volScalarField cond
    (
        terms_.conduction
      ? fvc::laplacian(kappa_, Theta_, "laplacian(kappa,Theta)")
      : zero*alpha
    );
    const volScalarField work_p
    (
        terms_.pressure_work ? -PsCoeff(alpha, gs0_)*Theta_*tr(gradU) : zero*alpha
    );
    const volScalarField S
    (
        terms_.gas_source ? gasSource(alpha, nFloor) : zero*alpha
    );
    const dimensionSet dimCoeff(rho.dimensions()/dimTime);
    volScalarField gamma(ktcFoam::newField("gamma", alpha, dimCoeff));
    volScalarField J1(ktcFoam::newField("J1", alpha, dimCoeff));
    const energyTermOutputs out
    {
        production, source, conduction, pressureWork, collisional, drag,
        gamma, J1
    };
    energyTerms(alpha, beta, work, S, cond, work_p, out, false, nClip);

    // Volume-integrated shares, one log line per write time
    if (diagnosticsTimeIndex_ == runTime_.timeIndex()) return;
    diagnosticsTimeIndex_ = runTime_.timeIndex();

    const scalarField& V = mesh_.V().field();
    const auto integralMag = [&V](const volScalarField& f)
    {
        return gSum(mag(f.primitiveField())*V);
    };
    const ktc_energy_terms terms
    {
        integralMag(production),
        integralMag(source),
        integralMag(conduction),
        integralMag(pressureWork),
        integralMag(collisional),
        integralMag(drag)
    };
    ktc_energy_terms share;
    const int st = ktc_energy_shares(&terms, &share, nullptr);
    if (st != KTC_OK)
    {
        FatalErrorInFunction
            << typeName << "::diagnostics: energy shares: "
            << ktcFoam::statusText(st).c_str() << exit(FatalError);
    }
    const scalar total =
        terms.production + terms.source + terms.conduction
      + terms.pressure_work + terms.diss_coll + terms.diss_drag;

    Info<< setprecision(4)
        << "ktc energy shares (of sum integral |term| dV = " << total
        << " W): production " << share.production
        << " source " << share.source
        << " conduction " << share.conduction
        << " pressureWork " << share.pressure_work
        << " collisionalDissipation " << share.diss_coll
        << " dragDissipation " << share.diss_drag
        << setprecision(IOstream::defaultPrecision()) << endl;

    // The two-phase energy budget, as riser1d's summary.json
    // energy_budget_W_per_m (volume integrals here, W):
    // - the mechanical budget: the work of the pressure gradient (the mean
    //   gradient of a ktcMeanSuperficialVelocityForce drive included) on
    //   both phases = lifting (both phases' weight, gravity of the mesh and
    //   of the drive) + drag work K |U_g - U_s|^2 + gas-stress work
    //   alpha_g muEff_g 2 D_g:D_g + solids shear tau_s : grad U_s + solids
    //   wall work (the wall shear times the solids slip velocity); what the
    //   discretisation and the time derivative leave is the imbalance,
    //   |pressure work - sum| / (|pressure work| + |sum|);
    // - the exchange: what the particles' fluctuations gain from the gas
    //   (the source S of eq. (5)) against what the gas has to give, its
    //   drag work plus its stress work (their ratio does not depend on the
    //   slice's size).
    const auto integral = [&V](const volScalarField& f)
    {
        return gSum(f.primitiveField()*V);
    };
    const phaseModel* phases[2] = {&phase_, &gas};

    vector gMesh(Zero);
    if (mesh_.foundObject<uniformDimensionedVectorField>("g"))
    {
        gMesh = mesh_.lookupObject<uniformDimensionedVectorField>("g").value();
    }
    tmp<volVectorField> tgradp;
    if (mesh_.foundObject<volScalarField>("p"))
    {
        tgradp = fvc::grad(mesh_.lookupObject<volScalarField>("p"));
    }

    scalar pressureWorkTotal = 0, lifting = 0;
    for (const phaseModel* ph : phases)
    {
        const volScalarField& a = *ph;
        const volVectorField& Uph = ph->U();
        vector gPhase(gMesh);
        scalarField drive(mesh_.nCells(), Zero);
        if (mesh_.foundObject<fv::options>(fv::options::typeName))
        {
            const fv::optionList& opts =
                mesh_.lookupObject<fv::options>(fv::options::typeName);
            forAll(opts, oi)
            {
                const fv::ktcMeanSuperficialVelocityForce* f =
                    isA<fv::ktcMeanSuperficialVelocityForce>(opts[oi])
                  ? &refCast<const fv::ktcMeanSuperficialVelocityForce>
                    (
                        opts[oi]
                    )
                  : nullptr;
                if (f && f->applyToField(Uph.name()) >= 0)
                {
                    drive += f->gradP()*(Uph.primitiveField() & f->flowDir());
                    gPhase += f->g();
                }
            }
        }
        scalarField phaseWork(drive);
        if (tgradp.valid())
        {
            phaseWork -= Uph.primitiveField() & tgradp().primitiveField();
        }
        pressureWorkTotal += gSum(a.primitiveField()*phaseWork*V);
        lifting -=
            gSum
            (
                a.primitiveField()*ph->rho().primitiveField()
               *(Uph.primitiveField() & gPhase)*V
            );
    }

    const volScalarField dragWork("dragWork", beta*magSqr(U_ - gas.U()));
    const volSymmTensorField Dg(symm(fvc::grad(gas.U())));
    const volScalarField gasWork
    (
        "gasStressWork", gas*gas.turbulence().muEff()*2.0*(Dg && Dg)
    );
    const scalar solidsShear = integral(shearWork(gradU)());
    scalar wallWork = 0;
    forAll(mesh_.boundary(), patchi)
    {
        if (isA<wallFvPatch>(mesh_.boundary()[patchi]))
        {
            const fvPatchVectorField& Up = U_.boundaryField()[patchi];
            wallWork -=
                gSum
                (
                    rho.boundaryField()[patchi]*nut_.boundaryField()[patchi]
                   *(Up & Up.snGrad())*mesh_.boundary()[patchi].magSf()
                );
        }
    }
    const scalar dragTotal = integral(dragWork), gasStress = integral(gasWork);
    const scalar spent = lifting + dragTotal + gasStress + solidsShear + wallWork;
    const scalar scale = mag(pressureWorkTotal) + mag(spent);
    // With a transported gas k (ktcOneEquationKL) what the gas can give is
    // its k equation's particle term; with Simonin's exchange the particles
    // gain the source less the drag dissipation (the rest of beta k12 is
    // their own fluctuation energy returned by the drag), as riser1d's
    const scalar sourceTotal = integral(source);
    scalar gain = sourceTotal;
    scalar available = dragTotal + gasStress;
    if (isA<ktcOneEquationKL>(gas.turbulence()))
    {
        available =
            integral
            (
                refCast<const ktcOneEquationKL>(gas.turbulence()).particleTerm()()
            );
        if (sourceSimonin_)
        {
            gain = max(scalar(0), sourceTotal + integral(drag));
        }
    }
    Info<< setprecision(4)
        << "ktc energy budget (integral dV, W): pressure work "
        << pressureWorkTotal << " = lifting " << lifting
        << " + drag work " << dragTotal
        << " + gas-stress work " << gasStress
        << " + solids shear " << solidsShear
        << " + solids wall work " << wallWork
        << " (imbalance "
        << (scale > 0 ? mag(pressureWorkTotal - spent)/scale : 0.0)
        << "); granular source " << sourceTotal
        << " granular gain " << gain
        << " gas available " << available
        << " source/available "
        << (available > 0 ? gain/available : (gain > 0 ? GREAT : 0.0))
        << setprecision(IOstream::defaultPrecision()) << endl;
}


// ************************************************************************* //
