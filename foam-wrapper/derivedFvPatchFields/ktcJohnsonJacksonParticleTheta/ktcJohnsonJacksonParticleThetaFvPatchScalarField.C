/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcJohnsonJacksonParticleThetaFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "twoPhaseSystem.H"

#include "ktc/status.h"
#include "ktc/wall.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        ktcJohnsonJacksonParticleThetaFvPatchScalarField
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::readCoeffs
(
    const dictionary& dict
)
{
    restitutionCoefficient_ = dict.get<scalar>("restitutionCoefficient");
    specularityCoefficient_ = dict.get<scalar>("specularityCoefficient");

    if (!(restitutionCoefficient_ > 0 && restitutionCoefficient_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Coefficient 'restitutionCoefficient' = "
            << restitutionCoefficient_ << " on patch " << patch().name()
            << " is outside the allowed range (0, 1]" << exit(FatalIOError);
    }
    if (!(specularityCoefficient_ >= 0 && specularityCoefficient_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Coefficient 'specularityCoefficient' = "
            << specularityCoefficient_ << " on patch " << patch().name()
            << " is outside the allowed range [0, 1]" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::
ktcJohnsonJacksonParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    restitutionCoefficient_(0.9),
    specularityCoefficient_(0.3)
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::
ktcJohnsonJacksonParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    restitutionCoefficient_(0),
    specularityCoefficient_(0)
{
    readCoeffs(dict);

    if (dict.found("value"))
    {
        fvPatchScalarField::operator=
        (
            scalarField("value", dict, p.size())
        );
    }
    else
    {
        evaluate();
    }
    refValue() = *this;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::
ktcJohnsonJacksonParticleThetaFvPatchScalarField
(
    const ktcJohnsonJacksonParticleThetaFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    specularityCoefficient_(ptf.specularityCoefficient_)
{}


Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::
ktcJohnsonJacksonParticleThetaFvPatchScalarField
(
    const ktcJohnsonJacksonParticleThetaFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    specularityCoefficient_(ptf.specularityCoefficient_)
{}


Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::
ktcJohnsonJacksonParticleThetaFvPatchScalarField
(
    const ktcJohnsonJacksonParticleThetaFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    specularityCoefficient_(ptf.specularityCoefficient_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const twoPhaseSystem& fluid =
        db().lookupObject<twoPhaseSystem>("phaseProperties");
    const phaseModel& phase
    (
        fluid.phase1().name() == internalField().group()
      ? fluid.phase1()
      : fluid.phase2()
    );

    const fvPatchScalarField& alpha =
        patch().lookupPatchField<volScalarField, scalar>
        (
            IOobject::groupName("alpha", phase.name())
        );
    const fvPatchVectorField& U =
        patch().lookupPatchField<volVectorField, vector>
        (
            IOobject::groupName("U", phase.name())
        );
    const fvPatchScalarField& gs0 =
        patch().lookupPatchField<volScalarField, scalar>
        (
            IOobject::groupName("gs0", phase.name())
        );
    const fvPatchScalarField& kappa =
        patch().lookupPatchField<volScalarField, scalar>
        (
            IOobject::groupName("kappa", phase.name())
        );
    const scalarField& rho = phase.rho().boundaryField()[patch().index()];
    const scalarField Theta(patchInternalField());
    const scalarField& delta = patch().deltaCoeffs();

    ktc_jj_params jj;
    ktc_jj_params_default(&jj);
    jj.phi = specularityCoefficient_;
    jj.e_w = restitutionCoefficient_;
    jj.eps_max =
        db().lookupObject<IOdictionary>
        (
            IOobject::groupName("turbulenceProperties", phase.name())
        ).subDict("RAS").subDict("kineticTheoryCoeffs").get<scalar>("alphaMax");

    scalarField& vf = valueFraction();
    scalarField& rv = refValue();
    scalarField& rg = refGrad();

    forAll(Theta, facei)
    {
        if (gs0[facei] == 0)
        {
            // gs0 not evaluated yet (start-up): zero gradient
            vf[facei] = 0;
            rv[facei] = Theta[facei];
            rg[facei] = 0;
            continue;
        }

        double qGen = 0, qDiss = 0;
        const int st = ktc_jj_wall
        (
            &jj, alpha[facei], gs0[facei], rho[facei], Theta[facei],
            mag(U[facei]), nullptr, &qGen, &qDiss
        );
        if (st != KTC_OK)
        {
            FatalErrorInFunction
                << type() << " on patch " << patch().name() << ": ktc_jj_wall"
                << " returned " << st << " (" << ktc_status_name(st) << ": "
                << ktc_strerror(st) << ") at face " << facei
                << nl << "    inputs: alpha=" << alpha[facei]
                << " gs0=" << gs0[facei] << " rho=" << rho[facei]
                << " Theta=" << Theta[facei] << " |U|=" << mag(U[facei])
                << " alphaMax=" << jj.eps_max << exit(FatalError);
        }

        // q_diss = D Theta (D >= 0); kappa dTheta/dn = q_gen - D Theta_wall
        const scalar D = Theta[facei] > 0 ? qDiss/Theta[facei] : 0;
        const scalar kd = kappa[facei]*delta[facei];
        if (D > 0)
        {
            vf[facei] = D/(D + kd);
            rv[facei] = qGen/D;
            rg[facei] = 0;
        }
        else
        {
            vf[facei] = 0;
            rv[facei] = Theta[facei];
            rg[facei] = kappa[facei] > 0 ? qGen/kappa[facei] : 0;
        }
    }

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::write
(
    Ostream& os
) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("restitutionCoefficient", restitutionCoefficient_);
    os.writeEntry("specularityCoefficient", specularityCoefficient_);
    writeEntry("value", os);
}


// ************************************************************************* //
