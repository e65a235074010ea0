/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerKineticTheory.H"
#include "twoPhaseSystem.H"
#include "dragModel.H"
#include "fvOptions.H"
#include "ktcFoamFields.H"
#include "ktcCoeffs.H"
#include "ktc/pressure.h"
#include "ktc/transport.h"
#include "ktc/energy.h"
#include "partialSlipFvPatchFields.H"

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
    radial_(KTC_RADIAL_LUN_SAVAGE),
    relaxationFromDrag_(true),
    conduction_(true),
    shearProduction_(true),
    pressureWork_(true),
    collisionalDissipation_(true),
    dragDissipation_(true),
    gasTurbulenceSource_(true),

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
    nSourceFloor_(0)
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

    // OpenFOAM v1912 bug: partialSlip gained a refValue in v1912, and its
    // (patch, internalField) constructor, used by the dictionary constructor
    // of JohnsonJacksonParticleSlip, leaves refValue uninitialised. The slip
    // velocity then depends on uninitialised memory (valgrind: "depends on
    // uninitialised value(s)" from partialSlipFvPatchField; runs of the same
    // case differ by several per cent). Set it to partialSlip's documented
    // default, 0.
    {
        volVectorField& U = const_cast<volVectorField&>(U_);
        volVectorField::Boundary& Ub = U.boundaryFieldRef();
        forAll(Ub, patchi)
        {
            if
            (
                Ub[patchi].type() == "JohnsonJacksonParticleSlip"
             && isA<partialSlipFvPatchVectorField>(Ub[patchi])
            )
            {
                refCast<partialSlipFvPatchVectorField>(Ub[patchi]).refValue()
                    = Zero;
            }
        }
    }

    if (type == typeName)
    {
        printCoeffs(type);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::RASModels::ktcPeiranoLecknerKineticTheory::readCoeffs()
{
    using namespace ktcFoam;
    const dictionary& d = coeffDict_;

    ktc_radial_params rp;
    ktc_radial_params_default(&rp);

    e_ = readCoeff(d, "e", dimless, halfOpenUnit());
    alphaMax_ = readCoeffOrDefault(d, "alphaMax", dimless, rp.eps_max, openUnit());
    alphaMinFriction_ = readCoeffOrDefault
    (
        d, "alphaMinFriction", dimless, rp.eps_min_friction,
        range{0, alphaMax_.value(), true, true}
    );
    maxNut_ = readCoeffOrDefault(d, "maxNut", dimViscosity, 1000, positive());
    ThetaMax_ = readCoeffOrDefault(d, "ThetaMax", sqr(dimVelocity), 100, positive());
    ThetaSmall_ = readCoeffOrDefault(d, "ThetaSmall", sqr(dimVelocity), 1e-6, positive());
    gasSourceCoeff_ =
        readCoeffOrDefault(d, "gasSourceCoeff", dimless, 1, nonNegative()).value();
    gasSourceFluctuations_ = readSwitch(d, "gasSourceFluctuations", true);
    thetaPressureGradient_ = readSwitch(d, "thetaPressureGradient", true);

    const word radialName(d.lookupOrDefault<word>("radialModel", "LunSavage"));
    if (ktc_radial_model_from_name(radialName.c_str(), &radial_) != KTC_OK)
    {
        FatalIOErrorInFunction(d)
            << "Coefficient 'radialModel' = " << radialName
            << " in dictionary " << d.name()
            << " is not one of the closures-c radial models"
            << " (LunSavage CarnahanStarling foamLunSavage SinclairJackson)"
            << exit(FatalIOError);
    }

    const word relax(d.lookupOrDefault<word>("relaxationTime", "drag"));
    if (relax != "drag" && relax != "none")
    {
        FatalIOErrorInFunction(d)
            << "Coefficient 'relaxationTime' = " << relax
            << " in dictionary " << d.name()
            << " is not one of the allowed values (drag none)"
            << exit(FatalIOError);
    }
    relaxationFromDrag_ = (relax == "drag");

    conduction_ = readSwitch(d, "conduction", true);
    shearProduction_ = readSwitch(d, "shearProduction", true);
    pressureWork_ = readSwitch(d, "pressureWork", true);
    collisionalDissipation_ = readSwitch(d, "collisionalDissipation", true);
    dragDissipation_ = readSwitch(d, "dragDissipation", true);
    gasTurbulenceSource_ = readSwitch(d, "gasTurbulenceSource", true);

    const word friction(d.lookupOrDefault<word>("frictionalStressModel", "none"));
    if (friction == "none")
    {
        frictionalStressModel_.clear();
    }
    else if (!frictionalStressModel_.valid())
    {
        frictionalStressModel_ =
            kineticTheoryModels::frictionalStressModel::New(d);
    }
    else
    {
        frictionalStressModel_->read();
    }

    // Check the radial parameters once
    radialParams();
}


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::checkWallConditionDict()
const
{
    bool usesJJ = false;
    forAll(Theta_.boundaryField(), patchi)
    {
        if (Theta_.boundaryField()[patchi].type().find("JohnsonJackson") == 0)
        {
            usesJJ = true;
        }
        if (U_.boundaryField()[patchi].type().find("JohnsonJackson") == 0)
        {
            usesJJ = true;
        }
    }
    if (!usesJJ) return;

    if (!RASDict_.isDict("kineticTheoryCoeffs"))
    {
        FatalIOErrorInFunction(RASDict_)
            << "The Johnson-Jackson wall conditions read alphaMax from the"
            << " subdictionary 'kineticTheoryCoeffs' of " << RASDict_.name()
            << ": add  kineticTheoryCoeffs { alphaMax " << alphaMax_.value()
            << "; }" << exit(FatalIOError);
    }
    const scalar amJJ =
        RASDict_.subDict("kineticTheoryCoeffs").get<scalar>("alphaMax");
    if (mag(amJJ - alphaMax_.value()) > 1e-12)
    {
        FatalIOErrorInFunction(RASDict_)
            << "Coefficient 'alphaMax' = " << amJJ << " in kineticTheoryCoeffs"
            << " (read by the Johnson-Jackson wall conditions) differs from"
            << " alphaMax = " << alphaMax_.value() << " of " << coeffDict_.name()
            << "; allowed: the same value" << exit(FatalIOError);
    }
}


ktc_radial_params
Foam::RASModels::ktcPeiranoLecknerKineticTheory::radialParams() const
{
    ktc_radial_params p;
    ktc_radial_params_default(&p);
    p.model = radial_;
    p.eps_max = alphaMax_.value();
    p.eps_min_friction = alphaMinFriction_.value();
    const int st = ktc_radial_params_check(&p);
    if (st != KTC_OK)
    {
        FatalIOErrorInFunction(coeffDict_)
            << "radial model " << ktc_radial_model_name(radial_)
            << ": alphaMax = " << p.eps_max << " (allowed (0, 1)),"
            << " alphaMinFriction = " << p.eps_min_friction
            << " (allowed (0, alphaMax)): " << ktcFoam::statusText(st).c_str()
            << exit(FatalIOError);
    }
    return p;
}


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
        {},
        {g0, g0prime},
        [&p, wantG0, wantG0p]
        (
            std::size_t n, const double* const* in, const double*,
            double* const* out, std::size_t* ibad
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
    const double epsFloor = phase_.residualAlpha().value();
    const bool fromDrag = relaxationFromDrag_;

    ktcFoam::evaluate
    (
        typeName + "::PeiranoLeckner",
        {&alpha, &Theta_, &gs0_, &beta},
        {&rho, &da},
        {&nut_, &kappa_},
        [ev, epsFloor, fromDrag]
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            ktc_pl_params p{uni[1], uni[0], ev};
            return ktc_pl_foam_array
            (
                &p, n, in[0], in[1], in[2], fromDrag ? in[3] : nullptr,
                epsFloor, out[0], out[1], nullptr, ibad
            );
        }
    );

    ktcFoam::evaluate
    (
        typeName + "::bulkViscosity",
        {&alpha, &Theta_, &gs0_},
        {&da},
        {&lambda_},
        [ev]
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            return ktc_bulk_viscosity_array
            (
                n, in[0], in[1], in[2], uni[0], ev, out[0], ibad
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
        {&alpha, &tg0(), &tg0p()},
        {&rho},
        {&tdc.ref()},
        [ev]
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            return ktc_pressure_coeff_array
            (
                KTC_PRESSURE_LUN, n, in[0], in[1], in[2], uni[0], ev,
                nullptr, out[0], ibad
            );
        }
    );

    tmp<volScalarField> tpPrime(Theta_*tdc());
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
    if (thetaPressureGradient_)
    {
        tEqn.ref() += PsCoeff()*fvc::grad(Theta_);
    }

    return tEqn;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::PsCoeff() const
{
    const volScalarField& rho = phase_.rho();
    const volScalarField alpha(max(alpha_, scalar(0)));

    tmp<volScalarField> tg0(ktcFoam::newField("g0", alpha, dimless));
    radial(alpha, &tg0.ref(), nullptr);

    // P_s/Theta, Lun (paper eq. 4)
    tmp<volScalarField> tc
    (
        ktcFoam::newField("PsCoeff", alpha, rho.dimensions())
    );
    const double ev = e_.value();
    ktcFoam::evaluate
    (
        typeName + "::PsCoeff",
        {&alpha, &tg0()},
        {&rho},
        {&tc.ref()},
        [ev]
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            return ktc_pressure_coeff_array
            (
                KTC_PRESSURE_LUN, n, in[0], in[1], nullptr, uni[0], ev,
                out[0], nullptr, ibad
            );
        }
    );
    return tc;
}


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::correct()
{
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const phaseModel& gas = fluid.otherPhase(phase_);

    const volScalarField alpha("alpha", max(alpha_, scalar(0)));
    const volScalarField& rho = phase_.rho();
    const surfaceScalarField& alphaRhoPhi = alphaRhoPhi_;
    tmp<volScalarField> tda(phase_.d());
    const volScalarField& da = tda();
    const double ev = e_.value();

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

    if (conduction_)
    {
        ThetaEqn -= fvm::laplacian(kappa_, Theta_, "laplacian(kappa,Theta)");
    }

    if (pressureWork_)
    {
        // P_s = PsCoeff Theta, eq. (4); work -P_s div U
        volScalarField PsCoeff(ktcFoam::newField("PsCoeff", alpha, rho.dimensions()));
        ktcFoam::evaluate
        (
            typeName + "::PsCoeff",
            {&alpha, &gs0_},
            {&rho},
            {&PsCoeff},
            [ev]
            (
                std::size_t n, const double* const* in, const double* uni,
                double* const* out, std::size_t* ibad
            )
            {
                return ktc_pressure_coeff_array
                (
                    KTC_PRESSURE_LUN, n, in[0], in[1], nullptr, uni[0], ev,
                    out[0], nullptr, ibad
                );
            }
        );
        ThetaEqn += fvm::SuSp(PsCoeff*tr(gradU), Theta_);
    }

    if (shearProduction_)
    {
        // tau : grad U with the Peirano-Leckner shear and bulk viscosities
        volScalarField production
        (
            "production",
            rho*((2.0*nut_*D + (lambda_ - (2.0/3.0)*nut_)*tr(D)*I) && gradU)
        );
        forAll(production, celli)
        {
            if (production[celli] < 0)
            {
                production[celli] = 0;
                ++nProd;
            }
        }
        ThetaEqn -= production;
    }

    if (collisionalDissipation_)
    {
        // gamma Theta, eq. (7), implicit sink
        volScalarField gamma
        (
            ktcFoam::newField("gamma", alpha, rho.dimensions()/dimTime)
        );
        ktcFoam::evaluate
        (
            typeName + "::collisionalDissipation",
            {&alpha, &Theta_, &gs0_},
            {&rho, &da},
            {&gamma},
            [ev]
            (
                std::size_t n, const double* const* in, const double* uni,
                double* const* out, std::size_t* ibad
            )
            {
                return ktc_collisional_dissipation_array
                (
                    n, in[0], in[1], in[2], uni[0], uni[1], ev, out[0],
                    nullptr, ibad
                );
            }
        );
        ThetaEqn += fvm::Sp(gamma, Theta_);
    }

    if (dragDissipation_)
    {
        // 3 beta0 Theta, implicit sink
        volScalarField J1(ktcFoam::newField("J1", alpha, beta.dimensions()));
        ktcFoam::evaluate
        (
            typeName + "::dragDissipation",
            {&beta},
            {},
            {&J1},
            []
            (
                std::size_t n, const double* const* in, const double*,
                double* const* out, std::size_t* ibad
            )
            {
                return ktc_drag_dissipation_array
                (
                    n, in[0], nullptr, out[0], nullptr, ibad
                );
            }
        );
        ThetaEqn += fvm::Sp(J1, Theta_);
    }

    if (gasTurbulenceSource_)
    {
        // S of eqs. (10)-(11), explicit and >= 0; evaluated at
        // max(Theta, ThetaSmall) (singular as 1/sqrt(Theta))
        const volScalarField muEff("muEffGas", gas.turbulence().muEff());
        const volScalarField slip2("slip2", magSqr(U_ - gas.U()));
        volScalarField ThetaEval("ThetaEval", max(Theta_, ThetaSmall_));
        forAll(Theta_, celli)
        {
            if (Theta_[celli] < ThetaSmall_.value()) ++nFloor;
        }
        volScalarField S
        (
            ktcFoam::newField
            (
                "gasSource", alpha, rho.dimensions()*sqr(dimVelocity)/dimTime
            )
        );
        ktc_gas_source_params gp;
        ktc_gas_source_params_default(&gp);
        gp.c_source = gasSourceCoeff_;
        gp.fluctuations = gasSourceFluctuations_ ? 1 : 0;
        ktcFoam::evaluate
        (
            typeName + "::gasTurbulenceSource",
            {&alpha, &muEff, &slip2, &ThetaEval},
            {&rho, &da},
            {&S},
            [&gp]
            (
                std::size_t n, const double* const* in, const double* uni,
                double* const* out, std::size_t* ibad
            )
            {
                return ktc_gas_source_array
                (
                    &gp, n, in[0], in[1], uni[0], uni[1], in[2], in[3],
                    out[0], nullptr, ibad
                );
            }
        );
        ThetaEqn -= S;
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
}


// ************************************************************************* //
