/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcJenkinsLougeParticleThetaFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "ktcParticleWall.H"
#include "ktcFoamFields.H"

#include "ktc/status.h"
#include "ktc/wall.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        ktcJenkinsLougeParticleThetaFvPatchScalarField
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::readCoeffs
(
    const dictionary& dict
)
{
    restitutionCoefficient_ = dict.get<scalar>("restitutionCoefficient");
    frictionCoefficient_ = dict.get<scalar>("frictionCoefficient");

    if (!(restitutionCoefficient_ > 0 && restitutionCoefficient_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Coefficient 'restitutionCoefficient' = "
            << restitutionCoefficient_ << " on patch " << patch().name()
            << " is outside the allowed range (0, 1]" << exit(FatalIOError);
    }
    if (!(frictionCoefficient_ >= 0 && frictionCoefficient_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Coefficient 'frictionCoefficient' = "
            << frictionCoefficient_ << " on patch " << patch().name()
            << " is outside the allowed range [0, 1]" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::
ktcJenkinsLougeParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    restitutionCoefficient_(0.9),
    frictionCoefficient_(0.092)
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::
ktcJenkinsLougeParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    restitutionCoefficient_(0),
    frictionCoefficient_(0)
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


Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::
ktcJenkinsLougeParticleThetaFvPatchScalarField
(
    const ktcJenkinsLougeParticleThetaFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    frictionCoefficient_(ptf.frictionCoefficient_)
{}


Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::
ktcJenkinsLougeParticleThetaFvPatchScalarField
(
    const ktcJenkinsLougeParticleThetaFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    frictionCoefficient_(ptf.frictionCoefficient_)
{}


Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::
ktcJenkinsLougeParticleThetaFvPatchScalarField
(
    const ktcJenkinsLougeParticleThetaFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    frictionCoefficient_(ptf.frictionCoefficient_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const phaseModel& phase = ktcFoam::patchPhase(*this);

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
    const scalarField Theta(patchInternalField());
    const scalarField& delta = patch().deltaCoeffs();

    const scalar e = ktcFoam::particleRestitution(db(), phase);
    const scalarField Ps
    (
        ktcFoam::wallParticlePressure(type(), patch(), phase, Theta, e)
    );

    const ktc_jl_params jl{frictionCoefficient_, restitutionCoefficient_};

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
        const int st = ktc_jl_wall
        (
            &jl, Ps[facei], Theta[facei], nullptr, &qGen, &qDiss
        );
        if (st != KTC_OK)
        {
            ktcFoam::fatalStatus
            (
                st, type() + "::ktc_jl_wall", patch().name(), facei,
                {"Ps", "Theta", "frictionCoefficient", "restitutionCoefficient"},
                {Ps[facei], Theta[facei], jl.mu_w, jl.e_w}
            );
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


void Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::write
(
    Ostream& os
) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("restitutionCoefficient", restitutionCoefficient_);
    os.writeEntry("frictionCoefficient", frictionCoefficient_);
    writeEntry("value", os);
}


// ************************************************************************* //
