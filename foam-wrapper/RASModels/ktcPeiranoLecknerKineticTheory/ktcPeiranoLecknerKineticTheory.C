/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerKineticTheory.H"
#include "ktcSimoninCovariance.H"
#include "wallFvPatch.H"
#include "twoPhaseSystem.H"
#include "dragModel.H"
#include "fvOptions.H"
#include "ktcFoamFields.H"
#include "ktcV1912Workarounds.H"
#include "ktc/pressure.h"
#include "ktc/transport.h"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::RASModels::ktcPeiranoLecknerKineticTheory::ktcPeiranoLecknerKineticTheory
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const phaseModel& phase,
    const word& propertiesName,
    const word& type
)
:
    eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
    (
        type,
        alpha,
        rho,
        U,
        alphaRhoPhi,
        phi,
        phase,
        propertiesName
    ),

    phase_(phase),

    e_("e", dimless, 1),
    alphaMax_("alphaMax", dimless, 0.645),
    alphaMinFriction_("alphaMinFriction", dimless, 0.5),
    maxNut_("maxNut", dimViscosity, 1000),
    ThetaMax_("ThetaMax", sqr(dimVelocity), 100),
    ThetaSmall_("ThetaSmall", sqr(dimVelocity), 1e-6),
    gasSourceCoeff_(1),
    gasSourceFluctuations_(true),
    sourceKoch_(false),
    sourceSimonin_(false),
    sourceR_(0),
    freePathLength_(0),
    freePathForm_(KTC_FREE_PATH_DILUTE),
    radial_(KTC_RADIAL_LUN_SAVAGE),
    relaxationFromDrag_(true),
    terms_(),
    collisionalStresses_(true),
    reducedModel_("full"),
    writeDiagnostics_(false),

    frictionalStressModel_(),

    Theta_
    (
        IOobject
        (
            IOobject::groupName("Theta", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh()
    ),
    lambda_
    (
        IOobject
        (
            IOobject::groupName("lambda", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    ),
    gs0_
    (
        IOobject
        (
            IOobject::groupName("gs0", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimless, Zero)
    ),
    kappa_
    (
        IOobject
        (
            IOobject::groupName("kappa", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimensionSet(1, -1, -1, 0, 0), Zero)
    ),
    nuFric_
    (
        IOobject
        (
            IOobject::groupName("nuFric", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    ),

    nClipLow_(0),
    nClipHigh_(0),
    nProdClip_(0),
    nSourceFloor_(0),
    diagnostics_(),
    diagnosticsTimeIndex_(-1)
{
    readCoeffs();
    checkWallConditionDict();

    // Particle diameter and density (phaseProperties, thermophysicalProperties)
    {
        const twoPhaseSystem& fluid =
            refCast<const twoPhaseSystem>(phase_.fluid());
        const dictionary& phaseDict = fluid.subDict(phase_.name());
        tmp<volScalarField> td(phase_.d());
        const scalar dMin = gMin(td().primitiveField());
        if (!(dMin > 0))
        {
            FatalIOErrorInFunction(phaseDict)
                << "Particle diameter 'd' of phase " << phase_.name()
                << " (diameterModel in " << phaseDict.name() << ") = " << dMin
                << " is outside the allowed range (0, inf)"
                << exit(FatalIOError);
        }
        const scalar rhoMin = gMin(phase_.rho().primitiveField());
        if (!(rhoMin > 0))
        {
            FatalIOErrorInFunction(phaseDict)
                << "Density 'rho' of phase " << phase_.name() << " = " << rhoMin
                << " is outside the allowed range (0, inf)"
                << exit(FatalIOError);
        }
    }

    // Uninitialised coefficients of the stock Johnson-Jackson conditions
    ktcFoam::v1912::initJohnsonJacksonSlip(const_cast<volVectorField&>(U_));
    ktcFoam::v1912::initJohnsonJacksonTheta(Theta_);

    if (type == typeName)
    {
        printCoeffs(type);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::radial
(
    const volScalarField& alpha,
    volScalarField* g0,
    volScalarField* g0prime
) const
{
    const ktc_radial_params p(radialParams());
    const bool wantG0 = g0 != nullptr;
    const bool wantG0p = g0prime != nullptr;

    tmp<volScalarField> tscratch;
    if (!g0 || !g0prime)
    {
        tscratch = ktcFoam::newField("g0scratch", alpha, dimless);
        if (!g0) g0 = &tscratch.ref();
        if (!g0prime) g0prime = &tscratch.ref();
    }

    ktcFoam::evaluate
    (
        typeName + "::radial",
        {&alpha},
        {g0, g0prime},
        [&p, wantG0, wantG0p]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            return ktc_radial_g0_array
            (
                &p, n, in[0],
                wantG0 ? out[0] : nullptr,
                wantG0p ? out[1] : nullptr,
                ibad
            );
        }
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::dragK() const
{
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    return fluid.lookupSubModel<dragModel>
    (
        phase_,
        fluid.otherPhase(phase_)
    ).K();
}


const Foam::RASModels::ktcOneEquationKL*
Foam::RASModels::ktcPeiranoLecknerKineticTheory::transportedK() const
{
    if (!sourceSimonin_)
    {
        return nullptr;
    }
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const auto& gasTurbulence =
        fluid.otherPhase(phase_).turbulence();
    return
        isA<ktcOneEquationKL>(gasTurbulence)
      ? &refCast<const ktcOneEquationKL>(gasTurbulence)
      : nullptr;
}


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::transportedCovariance
(
    const volScalarField& beta,
    volScalarField& k12,
    volScalarField* t12t
) const
{
    const ktcOneEquationKL* kl = transportedK();
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    ktcFoam::simoninKlCovariance
    (
        typeName, phase_, fluid.otherPhase(phase_), kl->k(), Theta_, beta,
        kl->klParams(), sourceR_, k12, t12t
    );
}


bool Foam::RASModels::ktcPeiranoLecknerKineticTheory::stressCovariance
(
    const volScalarField& beta,
    volScalarField& k12,
    volScalarField& t12t
) const
{
    // Simonin's model in full (a transported gas k, sourceForm simonin, the
    // gas in the stresses): k12 in (A3), (A7), as riser1d's
    if (!relaxationFromDrag_ || !transportedK())
    {
        return false;
    }
    transportedCovariance(beta, k12, &t12t);
    return true;
}


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::transport
(
    const volScalarField& alpha,
    const volScalarField& beta
)
{
    const volScalarField& rho = phase_.rho();
    tmp<volScalarField> tda(phase_.d());
    const volScalarField& da = tda();
    const double ev = e_.value();
    const double Lfree = freePathLength_;
    const int form = freePathForm_;
    const bool fromDrag = relaxationFromDrag_;
    const ktc_pl_foam_options opts(stressOptions());

    volScalarField k12(ktcFoam::newField("k12", alpha, sqr(dimVelocity)));
    volScalarField t12t(ktcFoam::newField("t12t", alpha, dimTime));
    const bool cov = stressCovariance(beta, k12, t12t);
    ktcFoam::evaluate
    (
        typeName + "::PeiranoLeckner",
        {&alpha, &Theta_, &gs0_, &beta, &rho, &da, &k12, &t12t},
        {&nut_, &kappa_},
        [ev, fromDrag, cov, opts, Lfree, form]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_pl_params p{0.0, 0.0, ev, Lfree, form};
            const ktc_cell_props pp(ktcFoam::cellProps(in, 5, 4));
            const ktc_pl_foam_fields f
            {
                out[0], out[1], nullptr, nullptr, nullptr, nullptr
            };
            return ktc_pl_foam_cov_array
            (
                &p, &pp, &opts, n, in[0], in[1], in[2],
                fromDrag ? in[3] : nullptr, cov ? in[6] : nullptr,
                cov ? in[7] : nullptr, &f, ibad
            );
        }
    );

    ktcFoam::evaluate
    (
        typeName + "::bulkViscosity",
        {&alpha, &Theta_, &gs0_, &da},
        {&lambda_},
        [ev]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_cell_props pp{in[3], nullptr, 1};
            return ktc_bulk_viscosity_array
            (
                n, in[0], in[1], in[2], &pp, ev, out[0], ibad
            );
        }
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::RASModels::ktcPeiranoLecknerKineticTheory::read()
{
    if
    (
        eddyViscosity
        <
            RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
        >::read()
    )
    {
        readCoeffs();
        return true;
    }

    return false;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::k() const
{
    NotImplemented;
    return nut_;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::epsilon() const
{
    NotImplemented;
    return nut_;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::R() const
{
    return tmp<volSymmTensorField>
    (
        new volSymmTensorField
        (
            IOobject
            (
                IOobject::groupName("R", U_.group()),
                runTime_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
          - (nut_)*dev(twoSymm(fvc::grad(U_)))
          - (lambda_*fvc::div(phi_))*symmTensor::I
        )
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::pPrime() const
{
    const volScalarField& rho = phase_.rho();
    const volScalarField alpha(max(alpha_, scalar(0)));

    tmp<volScalarField> tg0(ktcFoam::newField("g0", alpha, dimless));
    tmp<volScalarField> tg0p(ktcFoam::newField("g0prime", alpha, dimless));
    radial(alpha, &tg0.ref(), &tg0p.ref());

    // d(P_s/Theta)/d(alpha), Lun (paper eq. 4)
    tmp<volScalarField> tdc
    (
        ktcFoam::newField("PsCoeffPrime", alpha, rho.dimensions())
    );
    const double ev = e_.value();
    ktcFoam::evaluate
    (
        typeName + "::pPrime",
        {&alpha, &tg0(), &tg0p(), &rho},
        {&tdc.ref()},
        [ev]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            const ktc_cell_props pp{nullptr, in[3], 1};
            return ktc_pressure_coeff_array
            (
                KTC_PRESSURE_LUN, n, in[0], in[1], in[2], &pp, ev,
                nullptr, out[0], ibad
            );
        }
    );

    // particlePressureForce gradient: the kinetic P_s acts through
    // divDevRhoReff as a whole gradient, so none of it here
    tmp<volScalarField> tpPrime
    (
        pressureGradientWhole_ ? Theta_*tdc()*scalar(0) : Theta_*tdc()
    );
    if (frictionalStressModel_.valid())
    {
        tpPrime.ref() += frictionalStressModel_->frictionalPressurePrime
        (
            phase_,
            alphaMinFriction_,
            alphaMax_
        );
    }

    volScalarField::Boundary& bpPrime = tpPrime.ref().boundaryFieldRef();
    forAll(bpPrime, patchi)
    {
        if (!bpPrime[patchi].coupled())
        {
            bpPrime[patchi] == 0;
        }
    }

    return tpPrime;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::pPrimef() const
{
    return fvc::interpolate(pPrime());
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::devRhoReff() const
{
    return tmp<volSymmTensorField>
    (
        new volSymmTensorField
        (
            IOobject
            (
                IOobject::groupName("devRhoReff", U_.group()),
                runTime_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
          - (rho_*nut_)
           *dev(twoSymm(fvc::grad(U_)))
          - ((rho_*lambda_)*fvc::div(phi_))*symmTensor::I
        )
    );
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::divDevRhoReff
(
    volVectorField& U
) const
{
    tmp<fvVectorMatrix> tEqn
    (
      - fvm::laplacian(rho_*nut_, U)
      - fvc::div
        (
            (rho_*nut_)*dev2(T(fvc::grad(U)))
          + ((rho_*lambda_)*fvc::div(phi_))
           *dimensioned<symmTensor>("I", dimless, symmTensor::I)
        )
    );

    // twoPhaseEulerFoam applies the particle pressure only through
    // pPrime() grad(alpha) (the pressure equation's phase-pressure flux).
    // The paper's momentum balance has the whole grad P_s: add its Theta
    // part, (P_s/Theta)(alpha) grad(Theta), explicitly.
    // particlePressureForce gradient: the whole grad P_s instead. The split
    // pair (face snGrad(alpha) in the pressure equation, cell-centred
    // grad(Theta) here) approximates grad P_s by the chain rule on two
    // stencils; where both alpha and Theta change by factors over a cell
    // (the dense, cold core on a riser's axis) the two parts, large and
    // opposite, no longer cancel, and the steady P_s is not uniform.
    // One Gauss gradient of P_s is zero for a uniform P_s on any mesh.
    if (pressureGradientWhole_)
    {
        const volScalarField alpha("alpha", max(alpha_, scalar(0)));
        volScalarField g0(ktcFoam::newField("g0", alpha, dimless));
        radial(alpha, &g0, nullptr);
        volScalarField Ps("Ps", PsCoeff(alpha, g0)*Theta_);
        // The faces of an open boundary (inlet, outlet: not a wall, not a
        // constraint such as wedge, empty or cyclic) carry the cell's P_s,
        // zero normal gradient, as the split form's boundary pPrime of zero
        // does: there the face alpha of an inletOutlet condition switches
        // with the sign of the flux, and a face P_s would jump with it
        volScalarField::Boundary& bPs = Ps.boundaryFieldRef();
        forAll(bPs, patchi)
        {
            const fvPatch& patch = mesh_.boundary()[patchi];
            if
            (
                !patch.coupled()
             && !polyPatch::constraintType(patch.type())
             && !isA<wallFvPatch>(patch)
            )
            {
                bPs[patchi] == bPs[patchi].patchInternalField();
            }
        }
        tEqn.ref() += fvc::grad(Ps);
    }
    else if (thetaPressureGradient_)
    {
        const volScalarField alpha("alpha", max(alpha_, scalar(0)));
        volScalarField g0(ktcFoam::newField("g0", alpha, dimless));
        radial(alpha, &g0, nullptr);
        tEqn.ref() += PsCoeff(alpha, g0)*fvc::grad(Theta_);
    }

    return tEqn;
}


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::correct()
{
    const volScalarField alpha("alpha", max(alpha_, scalar(0)));
    const volScalarField& rho = phase_.rho();
    const surfaceScalarField& alphaRhoPhi = alphaRhoPhi_;

    tmp<volTensorField> tgradU(fvc::grad(U_));
    const volTensorField& gradU(tgradU());
    const volSymmTensorField D(symm(gradU));

    // Radial distribution (8)
    radial(alpha, &gs0_, nullptr);

    // Drag coefficient beta0 of the case
    const volScalarField beta("beta", dragK());

    // Stresses and conductivity at the old Theta
    transport(alpha, beta);

    label nProd = 0, nFloor = 0;

    fvScalarMatrix ThetaEqn
    (
        1.5*
        (
            fvm::ddt(alpha, rho, Theta_)
          + fvm::div(alphaRhoPhi, Theta_)
          + fvm::SuSp(-(fvc::ddt(alpha, rho) + fvc::div(alphaRhoPhi)), Theta_)
        )
    );

    if (terms_.conduction)
    {
        ThetaEqn -= fvm::laplacian(kappa_, Theta_, "laplacian(kappa,Theta)");
    }

    if (terms_.pressure_work)
    {
        // P_s = PsCoeff Theta, eq. (4); work -P_s div U
        ThetaEqn += fvm::SuSp(PsCoeff(alpha, gs0_)*tr(gradU), Theta_);
    }

    // The local terms of eq. (5) (closures-c, this model's switches; zero
    // where a term is off): the production and the gas source explicit
    // (>= 0), the collisional (7) and drag dissipation implicit sinks
    // gamma Theta and J1 Theta = 3 beta Theta
    {
        const volScalarField zero(ktcFoam::newField("zero", alpha, dimEnergyRate()));
        const volScalarField work
        (
            terms_.shear_production ? shearWork(gradU) : tmp<volScalarField>(zero)
        );
        const volScalarField S
        (
            terms_.gas_source ? gasSource(alpha, nFloor) : tmp<volScalarField>(zero)
        );
        const dimensionSet dimCoeff(rho.dimensions()/dimTime);
        volScalarField production(ktcFoam::newField("production", alpha, dimEnergyRate()));
        volScalarField source(ktcFoam::newField("source", alpha, dimEnergyRate()));
        volScalarField gamma(ktcFoam::newField("gamma", alpha, dimCoeff));
        volScalarField J1(ktcFoam::newField("J1", alpha, dimCoeff));
        volScalarField unused(ktcFoam::newField("unused", alpha, dimEnergyRate()));
        const energyTermOutputs out
        {
            production, source, unused, unused, unused, unused, gamma, J1
        };
        energyTerms(alpha, beta, work, S, zero, zero, out, true, nProd);

        ThetaEqn -= production;
        ThetaEqn += fvm::Sp(gamma, Theta_);
        ThetaEqn += fvm::Sp(J1, Theta_);
        ThetaEqn -= source;
    }

    fv::options& fvOptions(fv::options::New(mesh_));
    ThetaEqn -= fvOptions(alpha, rho, Theta_);

    ThetaEqn.relax();
    fvOptions.constrain(ThetaEqn);
    ThetaEqn.solve();
    fvOptions.correct(Theta_);

    // Safety clip, counted
    label nLow = 0, nHigh = 0;
    scalar minBeforeClip = gMin(Theta_.primitiveField());
    forAll(Theta_, celli)
    {
        if (Theta_[celli] < 0) ++nLow;
        else if (Theta_[celli] > ThetaMax_.value()) ++nHigh;
    }
    Theta_.max(dimensionedScalar(Theta_.dimensions(), Zero));
    Theta_.min(ThetaMax_);

    reduce(nLow, sumOp<label>());
    reduce(nHigh, sumOp<label>());
    reduce(nProd, sumOp<label>());
    reduce(nFloor, sumOp<label>());
    nClipLow_ += nLow;
    nClipHigh_ += nHigh;
    nProdClip_ += nProd;
    nSourceFloor_ += nFloor;

    Info<< typeName << ": limiters (cells this step / run total):"
        << " Theta<0 " << nLow << '/' << nClipLow_
        << " (min before clip " << minBeforeClip << ")"
        << ", Theta>ThetaMax " << nHigh << '/' << nClipHigh_
        << ", production<0 " << nProd << '/' << nProdClip_
        << ", Theta<ThetaSmall in S " << nFloor << '/' << nSourceFloor_
        << "; max(Theta) " << gMax(Theta_.primitiveField())
        << " min(Theta) " << gMin(Theta_.primitiveField()) << endl;

    // Stresses at the new Theta, friction, limits as OpenFOAM's kineticTheory
    transport(alpha, beta);

    if (frictionalStressModel_.valid())
    {
        const volScalarField pf
        (
            frictionalStressModel_->frictionalPressure
            (
                phase_,
                alphaMinFriction_,
                alphaMax_
            )
        );
        nuFric_ = frictionalStressModel_->nu
        (
            phase_,
            alphaMinFriction_,
            alphaMax_,
            pf/rho,
            D
        );
    }
    else
    {
        nuFric_ = dimensionedScalar(dimViscosity, Zero);
    }

    nut_.min(maxNut_);
    nuFric_ = min(nuFric_, maxNut_ - nut_);
    nut_ += nuFric_;

    if (writeDiagnostics_ && runTime_.writeTime())
    {
        diagnostics(alpha, beta, gradU);
    }
}


// ************************************************************************* //
