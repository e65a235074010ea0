/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

    ktcPeiranoLecknerKineticTheory: reading and checking the coefficients, the closure options

\*---------------------------------------------------------------------------*/

#include "ktcPeiranoLecknerKineticTheory.H"
#include "ktcCoeffs.H"
#include "ktcFoamFields.H"
#include "ktc/reduced.h"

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

    const word sourceForm
    (
        readChoice(d, "sourceForm", "paper", {"paper", "koch", "simonin"})
    );
    sourceKoch_ = sourceForm == "koch";
    sourceSimonin_ = sourceForm == "simonin";
    // Simonin's covariance from the gas's eddy viscosity needs the mixing
    // length of the wall distance: Nikuradse's over the pipe radius R
    sourceR_ =
        sourceSimonin_
      ? readCoeff(d, "R", dimLength, positive()).value()
      : 0;

    const word freePath
    (
        readChoice
        (
            d, "freePath", "unbounded",
            {"unbounded", "hrenyaSinclair", "hrenyaSinclairAllKinetic"}
        )
    );
    freePathLength_ =
        freePath != "unbounded"
      ? readCoeff(d, "L", dimLength, positive()).value()
      : 0;
    freePathForm_ =
        freePath == "hrenyaSinclairAllKinetic"
      ? KTC_FREE_PATH_KINETIC
      : KTC_FREE_PATH_DILUTE;
    thetaPressureGradient_ = readSwitch(d, "thetaPressureGradient", true);
    pressureGradientWhole_ =
        readChoice
        (
            d, "particlePressureForce", "gradient", {"split", "gradient"}
        ) == "gradient";
    if (pressureGradientWhole_ && !thetaPressureGradient_)
    {
        FatalIOErrorInFunction(d)
            << "Coefficient 'thetaPressureGradient' = off in dictionary "
            << d.name() << " contradicts 'particlePressureForce' = gradient"
            << " (the whole grad P_s, its Theta part included);"
            << " allowed: on, or particlePressureForce split"
            << exit(FatalIOError);
    }

    const word radialName(d.getOrDefault<word>("radialModel", "LunSavage"));
    if (ktc_radial_model_from_name(radialName.c_str(), &radial_) != KTC_OK)
    {
        FatalIOErrorInFunction(d)
            << "Coefficient 'radialModel' = " << radialName
            << " in dictionary " << d.name()
            << " is not one of the closures-c radial models"
            << " (LunSavage CarnahanStarling foamLunSavage SinclairJackson)"
            << exit(FatalIOError);
    }

    relaxationFromDrag_ =
        readChoice(d, "relaxationTime", "drag", {"drag", "none"}) == "drag";

    // The terms of eq. (5) (closures-c ktc_energy_options); a negative
    // discrete shear production is clipped (counted)
    ktc_energy_options_default(&terms_);
    terms_.conduction = readSwitch(d, "conduction", true);
    terms_.shear_production = readSwitch(d, "shearProduction", true);
    terms_.pressure_work = readSwitch(d, "pressureWork", true);
    terms_.collisional_dissipation = readSwitch(d, "collisionalDissipation", true);
    terms_.drag_dissipation = readSwitch(d, "dragDissipation", true);
    terms_.gas_source = readSwitch(d, "gasTurbulenceSource", true);
    terms_.clip_production = 1;
    collisionalStresses_ = readSwitch(d, "collisionalStresses", true);
    writeDiagnostics_ = readSwitch(d, "writeDiagnostics", false);

    readReducedModel(d);

    const word friction(d.getOrDefault<word>("frictionalStressModel", "none"));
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
    // The names and switches: closures-c's table of the reduced models
    // (ktc/reduced.h), the same as the 1D solver's model.reduced
    wordList names(ktc_reduced_count());
    forAll(names, i)
    {
        names[i] = ktc_reduced_get(i)->name;
    }

    reducedModel_ = ktcFoam::readChoice(d, "reducedModel", "full", names);
    const unsigned drops = ktc_reduced_get(ktc_reduced_index(reducedModel_.c_str()))->drops;

    // The switch the reduced model sets (each model of the table sets one),
    // with the name and value of this model's coefficient for it
    word key;
    word value;
    if (drops & KTC_REDUCED_DROP_GAS_IN_STRESSES)
    {
        key = "relaxationTime";
        value = "none";
        relaxationFromDrag_ = false;
    }
    else if (drops & KTC_REDUCED_DROP_COLLISIONAL_STRESSES)
    {
        key = "collisionalStresses";
        value = "off";
        collisionalStresses_ = false;
    }
    else if (drops & KTC_REDUCED_DROP_CONDUCTION)
    {
        key = "conduction";
        value = "off";
        terms_.conduction = 0;
    }
    else if (drops & KTC_REDUCED_DROP_GAS_SOURCE)
    {
        key = "gasTurbulenceSource";
        value = "off";
        terms_.gas_source = 0;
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


ktc_pl_foam_options
Foam::RASModels::ktcPeiranoLecknerKineticTheory::stressOptions() const
{
    ktc_pl_foam_options o;
    ktc_pl_foam_options_default(&o);
    o.gas_in_stresses = relaxationFromDrag_ ? 1 : 0;
    o.collisional = collisionalStresses_ ? 1 : 0;
    o.eps_floor = phase_.residualAlpha().value();
    return o;
}


ktc_gas_source_params
Foam::RASModels::ktcPeiranoLecknerKineticTheory::gasSourceParams() const
{
    ktc_gas_source_params gp;
    ktc_gas_source_params_default(&gp);
    gp.c_source = gasSourceCoeff_;
    gp.fluctuations = gasSourceFluctuations_ ? 1 : 0;
    gp.form = sourceKoch_ ? KTC_SOURCE_KOCH : KTC_SOURCE_PAPER;
    return gp;
}


// ************************************************************************* //
