/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerKineticTheory.H"
#include "twoPhaseSystem.H"
#include "dragModel.H"
#include "fvOptions.H"
#include "ktcFoamFields.H"
#include "mixedFvPatchFields.H"
#include "ktcCoeffs.H"
#include "ktc/pressure.h"
#include "ktc/transport.h"
#include "ktc/energy.h"
#include "ktc/regime.h"
#include "partialSlipFvPatchFields.H"
#include "mixedFvPatchFields.H"
#include "IOmanip.H"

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
    freePathLength_(0),
    radial_(KTC_RADIAL_LUN_SAVAGE),
    relaxationFromDrag_(true),
    conduction_(true),
    shearProduction_(true),
    pressureWork_(true),
    collisionalDissipation_(true),
    dragDissipation_(true),
    gasTurbulenceSource_(true),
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

    // The same class of v1912 bug in JohnsonJacksonParticleTheta: its
    // dictionary constructor uses mixed's (patch, internalField) constructor
    // and leaves refValue, refGrad and valueFraction uninitialised until the
    // first updateCoeffs. A gradient of Theta taken before that (this
    // model's momentum term at the first step) reads them: a floating-point
    // exception or garbage. Start them as zero gradient at the read value.
    {
        volScalarField::Boundary& Tb = Theta_.boundaryFieldRef();
        forAll(Tb, patchi)
        {
            if
            (
                Tb[patchi].type() == "JohnsonJacksonParticleTheta"
             && isA<mixedFvPatchScalarField>(Tb[patchi])
            )
            {
                mixedFvPatchScalarField& m =
                    refCast<mixedFvPatchScalarField>(Tb[patchi]);
                m.refValue() = m;
                m.refGrad() = Zero;
                m.valueFraction() = Zero;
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

    const word form(d.lookupOrDefault<word>("sourceForm", "paper"));
    if (form != "paper" && form != "koch")
    {
        FatalIOErrorInFunction(d)
            << "Coefficient 'sourceForm' = " << form
            << " in dictionary " << d.name()
            << " is not one of the allowed values (paper koch)"
            << exit(FatalIOError);
    }
    sourceKoch_ = (form == "koch");

    const word freePath(d.lookupOrDefault<word>("freePath", "unbounded"));
    if (freePath == "hrenyaSinclair")
    {
        freePathLength_ = readCoeff(d, "L", dimLength, positive()).value();
    }
    else if (freePath == "unbounded")
    {
        freePathLength_ = 0;
    }
    else
    {
        FatalIOErrorInFunction(d)
            << "Coefficient 'freePath' = " << freePath
            << " in dictionary " << d.name()
            << " is not one of the allowed values (unbounded hrenyaSinclair)"
            << exit(FatalIOError);
    }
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
    collisionalStresses_ = readSwitch(d, "collisionalStresses", true);
    writeDiagnostics_ = readSwitch(d, "writeDiagnostics", false);

    readReducedModel(d);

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


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::readReducedModel
(
    const dictionary& d
)
{
    // The 1D solver's model.reduced (standalone/src/case.c), same names
    static const wordList names
    ({
        "full", "jenkinsRichman", "kineticStresses", "algebraicT", "noGasSource"
    });

    reducedModel_ = d.lookupOrDefault<word>("reducedModel", "full");
    if (!names.found(reducedModel_))
    {
        FatalIOErrorInFunction(d)
            << "Coefficient 'reducedModel' = " << reducedModel_
            << " in dictionary " << d.name()
            << " is not one of the allowed values"
            << " (full jenkinsRichman kineticStresses algebraicT noGasSource)"
            << exit(FatalIOError);
    }

    // The switch the reduced model sets, and its value
    word key;
    word value;
    if (reducedModel_ == "jenkinsRichman")
    {
        key = "relaxationTime";
        value = "none";
        relaxationFromDrag_ = false;
    }
    else if (reducedModel_ == "kineticStresses")
    {
        key = "collisionalStresses";
        value = "off";
        collisionalStresses_ = false;
    }
    else if (reducedModel_ == "algebraicT")
    {
        key = "conduction";
        value = "off";
        conduction_ = false;
    }
    else if (reducedModel_ == "noGasSource")
    {
        key = "gasTurbulenceSource";
        value = "off";
        gasTurbulenceSource_ = false;
    }

    // An explicit entry must agree
    if (!key.empty() && d.found(key))
    {
        bool agrees;
        word given;
        if (key == "relaxationTime")
        {
            given = d.get<word>(key);
            agrees = (given == value);
        }
        else
        {
            const Switch sw(d.get<Switch>(key));
            given = sw.c_str();
            agrees = !sw;
        }
        if (!agrees)
        {
            FatalIOErrorInFunction(d)
                << "Coefficient '" << key << "' = " << given
                << " in dictionary " << d.name()
                << " contradicts reducedModel " << reducedModel_
                << ", which sets " << key << ' ' << value
                << "; allowed: " << key << ' ' << value
                << " or no entry" << exit(FatalIOError);
        }
    }
}


ktc_pl_foam_options
Foam::RASModels::ktcPeiranoLecknerKineticTheory::stressOptions() const
{
    ktc_pl_foam_options o;
    ktc_pl_foam_options_default(&o);
    o.gas_in_stresses = relaxationFromDrag_ ? 1 : 0;
    o.collisional = collisionalStresses_ ? 1 : 0;
    return o;
}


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
        {&alpha, &g0},
        {&rho},
        {&tPsCoeff.ref()},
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
    return tPsCoeff;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcPeiranoLecknerKineticTheory::shearProduction
(
    const volTensorField& gradU,
    label& nClip
) const
{
    // tau : grad U with the Peirano-Leckner shear and bulk viscosities
    const volScalarField& rho = phase_.rho();
    const volSymmTensorField D(symm(gradU));
    tmp<volScalarField> tproduction
    (
        new volScalarField
        (
            "production",
            rho*((2.0*nut_*D + (lambda_ - (2.0/3.0)*nut_)*tr(D)*I) && gradU)
        )
    );
    volScalarField& production = tproduction.ref();
    forAll(production, celli)
    {
        if (production[celli] < 0)
        {
            production[celli] = 0;
            ++nClip;
        }
    }
    return tproduction;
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
    ktc_gas_source_params gp;
    ktc_gas_source_params_default(&gp);
    gp.c_source = gasSourceCoeff_;
    gp.fluctuations = gasSourceFluctuations_ ? 1 : 0;
    gp.form = sourceKoch_ ? KTC_SOURCE_KOCH : KTC_SOURCE_PAPER;
    ktcFoam::evaluate
    (
        typeName + "::gasTurbulenceSource",
        {&alpha, &muEff, &slip2, &ThetaEval},
        {&rho, &da},
        {&tS.ref()},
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
    return tS;
}


void Foam::RASModels::ktcPeiranoLecknerKineticTheory::checkWallConditionDict()
const
{
    bool usesJJ = false;
    forAll(Theta_.boundaryField(), patchi)
    {
        const word& tt = Theta_.boundaryField()[patchi].type();
        if (tt.find("JohnsonJackson") == 0 || tt.find("ktcJohnsonJackson") == 0)
        {
            usesJJ = true;
        }
        const word& ut = U_.boundaryField()[patchi].type();
        if (ut.find("JohnsonJackson") == 0 || ut.find("ktcJohnsonJackson") == 0)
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
    const double Lfree = freePathLength_;
    const double epsFloor = phase_.residualAlpha().value();
    const bool fromDrag = relaxationFromDrag_;
    const ktc_pl_foam_options opts(stressOptions());

    ktcFoam::evaluate
    (
        typeName + "::PeiranoLeckner",
        {&alpha, &Theta_, &gs0_, &beta},
        {&rho, &da},
        {&nut_, &kappa_},
        [ev, epsFloor, fromDrag, opts, Lfree]
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            ktc_pl_params p{uni[1], uni[0], ev, Lfree};
            return ktc_pl_foam_opts_array
            (
                &p, &opts, n, in[0], in[1], in[2], fromDrag ? in[3] : nullptr,
                epsFloor, out[0], out[1], nullptr, nullptr, nullptr, nullptr,
                ibad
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
        ThetaEqn += fvm::SuSp(PsCoeff(alpha, gs0_)*tr(gradU), Theta_);
    }

    if (shearProduction_)
    {
        ThetaEqn -= shearProduction(gradU, nProd);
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
        ThetaEqn -= gasSource(alpha, nFloor);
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
    const double epsFloor = phase_.residualAlpha().value();
    const ktc_pl_foam_options opts(stressOptions());

    // Cap of the time scales where their rate is 0 [s]
    const double tMax = GREAT;

    // Peirano-Leckner parts at the new Theta: the drag's 1/t12_x (A4),
    // nu_t (A3), nu_c (A2) of the model as solved, 1/t2_c (A5)
    volScalarField invT12x(ktcFoam::newField("invT12x", alpha, inv(dimTime)));
    volScalarField nuT(ktcFoam::newField("nuT", alpha, dimViscosity));
    volScalarField nuC(ktcFoam::newField("nuC", alpha, dimViscosity));
    volScalarField invT2c(ktcFoam::newField("invT2c", alpha, inv(dimTime)));
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::PeiranoLeckner",
        {&alpha, &Theta_, &gs0_, &beta},
        {&rho, &da},
        {&invT12x, &nuT, &nuC, &invT2c},
        [ev, epsFloor, opts, Lfree]
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            ktc_pl_params p{uni[1], uni[0], ev, Lfree};
            return ktc_pl_foam_opts_array
            (
                &p, &opts, n, in[0], in[1], in[2], in[3], epsFloor,
                nullptr, nullptr, out[0], out[1], out[2], out[3], ibad
            );
        }
    );

    // Time scales
    const auto timeScale = [tMax]
    (
        std::size_t n, const double* const* in, const double*,
        double* const* out, std::size_t* ibad
    )
    {
        return ktc_time_scale_array(n, in[0], tMax, out[0], ibad);
    };
    volScalarField& t12x = diagnosticField(0, "t12x", dimTime);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::t12x", {&invT12x}, {}, {&t12x}, timeScale
    );
    volScalarField& t2c = diagnosticField(1, "t2c", dimTime);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::t2c", {&invT2c}, {}, {&t2c}, timeScale
    );
    const volScalarField shearGas("magGradUGas", mag(fvc::grad(gas.U())));
    volScalarField& tEddy = diagnosticField(2, "tEddy", dimTime);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::tEddy",
        {&shearGas},
        {},
        {&tEddy},
        [tMax]
        (
            std::size_t n, const double* const* in, const double*,
            double* const* out, std::size_t* ibad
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
        {},
        {&St},
        []
        (
            std::size_t n, const double* const* in, const double*,
            double* const* out, std::size_t* ibad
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
        {&alpha, &rhoGas, &muGas, &magUr},
        {&da},
        {&Rep},
        []
        (
            std::size_t n, const double* const* in, const double* uni,
            double* const* out, std::size_t* ibad
        )
        {
            return ktc_particle_reynolds_array
            (
                n, in[0], in[1], in[2], uni[0], in[3], out[0], ibad
            );
        }
    );
    volScalarField& nucByNut = diagnosticField(5, "nucByNut", dimless);
    ktcFoam::evaluate
    (
        typeName + "::diagnostics::nucByNut",
        {&nuC, &nuT},
        {},
        {&nucByNut},
        []
        (
            std::size_t n, const double* const* in, const double*,
            double* const* out, std::size_t* ibad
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
    const dimensionSet dimRate(rho.dimensions()*sqr(dimVelocity)/dimTime);
    volScalarField& production = diagnosticField(6, "ThetaProduction", dimRate);
    volScalarField& conduction = diagnosticField(7, "ThetaConduction", dimRate);
    volScalarField& pressureWork = diagnosticField(8, "ThetaPressureWork", dimRate);
    volScalarField& collisional =
        diagnosticField(9, "ThetaCollisionalDissipation", dimRate);
    volScalarField& drag = diagnosticField(10, "ThetaDragDissipation", dimRate);
    volScalarField& source = diagnosticField(11, "ThetaGasSource", dimRate);
    const dimensionedScalar zero(dimRate, Zero);

    label nClip = 0, nFloor = 0;
    production = shearProduction_ ? shearProduction(gradU, nClip) : zero*alpha;
    conduction =
        conduction_
      ? fvc::laplacian(kappa_, Theta_, "laplacian(kappa,Theta)")
      : zero*alpha;
    pressureWork =
        pressureWork_ ? -PsCoeff(alpha, gs0_)*Theta_*tr(gradU) : zero*alpha;
    if (collisionalDissipation_)
    {
        ktcFoam::evaluate
        (
            typeName + "::diagnostics::collisionalDissipation",
            {&alpha, &Theta_, &gs0_},
            {&rho, &da},
            {&collisional},
            [ev]
            (
                std::size_t n, const double* const* in, const double* uni,
                double* const* out, std::size_t* ibad
            )
            {
                return ktc_collisional_dissipation_array
                (
                    n, in[0], in[1], in[2], uni[0], uni[1], ev, nullptr,
                    out[0], ibad
                );
            }
        );
    }
    else
    {
        collisional = zero*alpha;
    }
    if (dragDissipation_)
    {
        ktcFoam::evaluate
        (
            typeName + "::diagnostics::dragDissipation",
            {&beta, &Theta_},
            {},
            {&drag},
            []
            (
                std::size_t n, const double* const* in, const double*,
                double* const* out, std::size_t* ibad
            )
            {
                return ktc_drag_dissipation_array
                (
                    n, in[0], in[1], nullptr, out[0], ibad
                );
            }
        );
    }
    else
    {
        drag = zero*alpha;
    }
    source = gasTurbulenceSource_ ? gasSource(alpha, nFloor) : zero*alpha;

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
}


// ************************************************************************* //
