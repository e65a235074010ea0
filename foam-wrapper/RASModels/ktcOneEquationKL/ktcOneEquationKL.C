/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcOneEquationKL.H"
#include "ktcPeiranoLecknerKineticTheory.H"
#include "ktcSimoninCovariance.H"
#include "twoPhaseSystem.H"
#include "dragModel.H"
#include "wallDist.H"
#include "wallFvPatch.H"
#include "bound.H"
#include "fvm.H"
#include "fvc.H"
#include "ktcFoamFields.H"
#include "ktcCoeffs.H"

#include "ktc/status.h"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::RASModels::ktcOneEquationKL::ktcOneEquationKL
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
    k_
    (
        IOobject
        (
            IOobject::groupName("k", U.group()),
            this->runTime_.timeName(),
            this->mesh_,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        this->mesh_
    ),
    R_("R", dimLength, 1),
    psi_(false),
    particleSink_(true)
{
    ktc_kl_params_default(&kl_);
    ktc_loglaw_params_default(&loglaw_);
    readCoeffs();
    bound(k_, this->kMin_);

    if (type == typeName)
    {
        printCoeffs(type);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::RASModels::ktcOneEquationKL::readCoeffs()
{
    using namespace ktcFoam;
    const dictionary& d = coeffDict_;

    // Wall patches whose k is OpenFOAM's wall-function type
    DynamicList<label> wf;
    forAll(k_.boundaryField(), patchi)
    {
        if
        (
            isA<wallFvPatch>(this->mesh_.boundary()[patchi])
         && k_.boundaryField()[patchi].type() == "kqRWallFunction"
        )
        {
            wf.append(patchi);
        }
    }
    wallFunctionPatches_.transfer(wf);
    const bool anyWF = returnReduce(wallFunctionPatches_.size() > 0, orOp<bool>());

    ktc_kl_params def;
    ktc_kl_params_default(&def);
    ktc_loglaw_params ll;
    ktc_loglaw_params_default(&ll);

    R_ = readCoeff(d, "R", dimLength, positive());
    psi_ = readSwitch(d, "psi", false);
    particleSink_ = readSwitch(d, "particleSink", true);
    kl_.C_mu = readCoeffOrDefault(d, "Cmu", dimless, def.C_mu, openUnit()).value();
    kl_.sigma_k = readCoeffOrDefault(d, "sigmak", dimless, def.sigma_k, positive()).value();
    // riser1d: no near-wall damping with a wall function
    kl_.A_mu = readCoeffOrDefault
    (
        d, "Amu", dimless, anyWF ? 0.0 : def.A_mu, nonNegative()
    ).value();
    kl_.A_eps = readCoeffOrDefault
    (
        d, "Aeps", dimless, anyWF ? 0.0 : def.A_eps, nonNegative()
    ).value();
    loglaw_.kappa = readCoeffOrDefault(d, "kappa", dimless, ll.kappa, openUnit()).value();
    loglaw_.B = readCoeffOrDefault(d, "B", dimless, ll.B, nonNegative()).value();
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcOneEquationKL::mixingLength() const
{
    const volScalarField& y = wallDist::New(this->mesh_).y();
    tmp<volScalarField> tl(ktcFoam::newField("lMix", y, dimLength));
    const double R = R_.value();
    ktcFoam::evaluate
    (
        typeName + "::mixingLength",
        {&y},
        {&tl.ref()},
        [R]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                // y clipped to the pipe radius, as ktc_mixing_length_psi_array
                const double yc = in[0][i] < R ? in[0][i] : R;
                const int st = ktc_mixing_length_nikuradse(yc, R, out[0] + i);
                if (st != KTC_OK)
                {
                    *ibad = i;
                    return st;
                }
            }
            return int(KTC_OK);
        }
    );
    return tl;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcOneEquationKL::muT() const
{
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const volScalarField& y = wallDist::New(this->mesh_).y();
    const volScalarField nu("nuGas", this->nu());
    const volScalarField l(mixingLength());
    const volScalarField alphaS
    (
        "alphaSolids",
        min(max(fluid.otherPhase(phase_), scalar(0)), scalar(1))
    );
    tmp<volScalarField> tmu
    (
        ktcFoam::newField("muT", y, this->rho_.dimensions()*dimViscosity)
    );
    const ktc_kl_params kl = kl_;
    const bool usePsi = psi_;
    ktcFoam::evaluate
    (
        typeName + "::viscosity",
        {&y, &this->rho_, &nu, &k_, &l, &alphaS},
        {&tmu.ref()},
        [kl, usePsi]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                double mu = 0, psi = 1;
                int st = ktc_kl_viscosity
                (
                    &kl, in[1][i], in[2][i], in[4][i], in[0][i], in[3][i],
                    &mu, nullptr
                );
                if (st == KTC_OK && usePsi)
                {
                    st = ktc_psi(in[5][i], &psi, nullptr);
                }
                if (st != KTC_OK)
                {
                    *ibad = i;
                    return st;
                }
                out[0][i] = psi*mu;
            }
            return int(KTC_OK);
        }
    );
    return tmu;
}


void Foam::RASModels::ktcOneEquationKL::wallFunctionK
(
    labelList& cells,
    scalarList& values
) const
{
    DynamicList<label> c;
    DynamicList<scalar> v;
    const tmp<volScalarField> tnu(this->nu());
    forAll(wallFunctionPatches_, i)
    {
        const label patchi = wallFunctionPatches_[i];
        const fvPatch& p = this->mesh_.boundary()[patchi];
        const labelUList& fc = p.faceCells();
        const vectorField nf(p.nf());
        const vectorField Uc(this->U_.boundaryField()[patchi].patchInternalField());
        const scalarField& yw = this->y_[patchi];
        const scalarField nuw(tnu().boundaryField()[patchi].patchInternalField());
        forAll(fc, facei)
        {
            const vector Ut = Uc[facei] - nf[facei]*(nf[facei] & Uc[facei]);
            double ut = 0, kw = 0;
            int st = ktc_loglaw_utau
            (
                &loglaw_, mag(Ut), yw[facei], nuw[facei], &ut, nullptr, nullptr
            );
            if (st == KTC_OK)
            {
                st = ktc_kl_wall_k(&kl_, ut, &kw);
            }
            if (st != KTC_OK)
            {
                ktcFoam::fatalStatus
                (
                    st, typeName + "::wallFunction", p.name(), facei,
                    {"|U_t|", "y", "nu"}, {mag(Ut), yw[facei], nuw[facei]}
                );
            }
            c.append(fc[facei]);
            v.append(kw);
        }
    }
    cells.transfer(c);
    values.transfer(v);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::RASModels::ktcOneEquationKL::read()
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
Foam::RASModels::ktcOneEquationKL::epsilon() const
{
    const volScalarField& y = wallDist::New(this->mesh_).y();
    const volScalarField nu("nuGas", this->nu());
    const volScalarField l(mixingLength());
    tmp<volScalarField> teps
    (
        ktcFoam::newField
        (
            IOobject::groupName("epsilon", this->U_.group()),
            y, sqr(dimVelocity)/dimTime
        )
    );
    const volScalarField rhoOne("rhoOne", this->rho_/this->rho_);
    const ktc_kl_params kl = kl_;
    // internal field only: the dissipation needs y > 0 and l > 0
    scalarField& e = teps.ref().primitiveFieldRef();
    ktcFoam::evaluateInternal
    (
        typeName + "::dissipation",
        {
            &rhoOne.primitiveField(),
            &nu.primitiveField(),
            &l.primitiveField(),
            &y.primitiveField(),
            &k_.primitiveField()
        },
        {&e},
        [kl]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                const int st = ktc_kl_dissipation
                (
                    &kl, in[0][i], in[1][i], in[2][i], in[3][i], in[4][i],
                    out[0] + i, nullptr
                );
                if (st != KTC_OK)
                {
                    *ibad = i;
                    return st;
                }
            }
            return int(KTC_OK);
        }
    );
    volScalarField::Boundary& eb = teps.ref().boundaryFieldRef();
    forAll(eb, patchi)
    {
        if (eb[patchi].size())
        {
            eb[patchi] == eb[patchi].patchInternalField();
        }
    }
    return teps;
}


const Foam::RASModels::ktcPeiranoLecknerKineticTheory*
Foam::RASModels::ktcOneEquationKL::simoninPartner() const
{
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const auto& particleTurbulence = fluid.otherPhase(phase_).turbulence();
    const ktcPeiranoLecknerKineticTheory* kt =
        isA<ktcPeiranoLecknerKineticTheory>(particleTurbulence)
      ? &refCast<const ktcPeiranoLecknerKineticTheory>(particleTurbulence)
      : nullptr;
    return kt && kt->simoninSource() ? kt : nullptr;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcOneEquationKL::particleTerm() const
{
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const phaseModel& particles = fluid.otherPhase(phase_);
    const volScalarField& alpha = this->alpha_;
    const dimensionSet dimTerm(dimDensity*sqr(dimVelocity)/dimTime);
    tmp<volScalarField> tPi(ktcFoam::newField("particleTerm", alpha, dimTerm));
    if (!particleSink_)
    {
        return tPi;
    }
    const volScalarField beta
    (
        "beta",
        fluid.lookupSubModel<dragModel>(particles, phase_).K()
    );
    const ktcPeiranoLecknerKineticTheory* simonin = simoninPartner();
    if (simonin)
    {
        volScalarField k12(ktcFoam::newField("k12", alpha, sqr(dimVelocity)));
        ktcFoam::simoninKlCovariance
        (
            typeName, particles, phase_, k_, simonin->Theta(), beta, kl_,
            simonin->simoninR(), k12, nullptr
        );
        tPi.ref() = beta*(2.0*k_ - k12);
        return tPi;
    }
    const volScalarField l(mixingLength());
    const volScalarField invT12x
    (
        "invT12x",
        beta/(max(particles, particles.residualAlpha())*particles.rho())
    );
    const ktc_kl_params kl = kl_;
    ktcFoam::evaluateInternal
    (
        typeName + "::particleTerm",
        {
            &beta.primitiveField(),
            &invT12x.primitiveField(),
            &l.primitiveField(),
            &k_.primitiveField()
        },
        {&tPi.ref().primitiveFieldRef()},
        [kl]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                const int st = ktc_kl_particle_sink
                (
                    &kl, in[0][i], in[1][i], in[2][i], in[3][i], out[0] + i
                );
                if (st != KTC_OK)
                {
                    *ibad = i;
                    return st;
                }
            }
            return int(KTC_OK);
        }
    );
    return tPi;
}


void Foam::RASModels::ktcOneEquationKL::correct()
{
    eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >::correct();

    if (!turbulence_)
    {
        return;
    }

    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const phaseModel& particles = fluid.otherPhase(phase_);
    const volScalarField& alpha = this->alpha_;
    const volScalarField& rho = this->rho_;
    const surfaceScalarField& alphaRhoPhi = this->alphaRhoPhi_;
    const volScalarField& y = wallDist::New(this->mesh_).y();

    // production alpha mu_t* |S|^2 (psi-reduced mu_t, as riser1d)
    const volScalarField strain2
    (
        "strain2", 2*magSqr(symm(fvc::grad(this->U_)))
    );
    const volScalarField G("G", muT()*strain2);

    // dissipation and particle sink per unit k, internal field
    const volScalarField nu("nuGas", this->nu());
    const volScalarField l(mixingLength());
    const volScalarField beta
    (
        "beta",
        fluid.lookupSubModel<dragModel>(particles, phase_).K()
    );
    const volScalarField invT12x
    (
        "invT12x",
        beta/(max(particles, particles.residualAlpha())*particles.rho())
    );
    volScalarField Dk(ktcFoam::newField("Dk", alpha, dimDensity/dimTime));
    volScalarField Pk(ktcFoam::newField("Pk", alpha, dimDensity/dimTime));
    // Simonin's model in full (the particles' ktcPeiranoLecknerKineticTheory
    // with sourceForm simonin): the particle term beta (2k - k12) below,
    // with k12 from the same closures-c call as the particles' source beta
    // k12 (ktcSimoninCovariance), so that what the particles take the gas
    // loses; else Simonin's sink of the k-l model in the loop
    const ktcPeiranoLecknerKineticTheory* simonin = simoninPartner();
    const bool simoninTerm = particleSink_ && simonin;
    const ktc_kl_params kl = kl_;
    const bool sink = particleSink_ && !simoninTerm;
    scalarField& dk = Dk.primitiveFieldRef();
    scalarField& pk = Pk.primitiveFieldRef();
    ktcFoam::evaluateInternal
    (
        typeName + "::dissipationAndSink",
        {
            &rho.primitiveField(),
            &nu.primitiveField(),
            &l.primitiveField(),
            &y.primitiveField(),
            &k_.primitiveField(),
            &beta.primitiveField(),
            &invT12x.primitiveField()
        },
        {&dk, &pk},
        [kl, sink]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                const double k = in[4][i];
                double D = 0, Pi = 0;
                int st = ktc_kl_dissipation
                (
                    &kl, in[0][i], in[1][i], in[2][i], in[3][i], k, &D, nullptr
                );
                if (st == KTC_OK && sink)
                {
                    st = ktc_kl_particle_sink
                    (
                        &kl, in[5][i], in[6][i], in[2][i], k, &Pi
                    );
                }
                if (st != KTC_OK)
                {
                    *ibad = i;
                    return st;
                }
                // implicit: the terms per unit k (both vanish with k)
                out[0][i] = k > 0 ? D/k : 0;
                out[1][i] = k > 0 ? Pi/k : 0;
            }
            return int(KTC_OK);
        }
    );

    // Simonin's particle term: 2 beta k implicit, beta k12 explicit
    volScalarField betaK12
    (
        ktcFoam::newField("betaK12", alpha, dimDensity*sqr(dimVelocity)/dimTime)
    );
    if (simoninTerm)
    {
        volScalarField k12(ktcFoam::newField("k12", alpha, sqr(dimVelocity)));
        ktcFoam::simoninKlCovariance
        (
            typeName, particles, phase_, k_, simonin->Theta(), beta, kl_,
            simonin->simoninR(), k12, nullptr
        );
        betaK12 = beta*k12;
        Pk = 2.0*beta;
    }

    tmp<fvScalarMatrix> kEqn
    (
        fvm::ddt(alpha, rho, k_)
      + fvm::div(alphaRhoPhi, k_)
      - fvm::laplacian(alpha*rho*DkEff(), k_)
     ==
        alpha*G
      - fvm::Sp(alpha*Dk, k_)
      - fvm::Sp(Pk, k_)
      + betaK12
    );

    kEqn.ref().relax();
    if (returnReduce(wallFunctionPatches_.size() > 0, orOp<bool>()))
    {
        labelList cells;
        scalarList values;
        wallFunctionK(cells, values);
        kEqn.ref().setValues(cells, values);
    }
    solve(kEqn);
    bound(k_, this->kMin_);

    correctNut();
}


void Foam::RASModels::ktcOneEquationKL::correctNut()
{
    this->nut_ = muT()/this->rho_;
    this->nut_.correctBoundaryConditions();
}


// ************************************************************************* //
