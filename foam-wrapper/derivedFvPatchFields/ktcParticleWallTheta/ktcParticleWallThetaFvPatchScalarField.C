/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcParticleWallThetaFvPatchScalarField.H"
#include "volFields.H"
#include "ktcParticleWall.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ktcParticleWallThetaFvPatchScalarField::readCoeffs
(
    const dictionary& dict
)
{
    restitutionCoefficient_ = dict.get<scalar>("restitutionCoefficient");
    wallCoeff_ = dict.get<scalar>(wallCoeffName_);

    // read in the base's constructor: the condition's own type() is not
    // known yet
    const ktcFoam::wallSite site
    {
        word::null, internalField().name(), patch().name()
    };
    ktcFoam::checkWallCoeff
    (
        site, dict, "restitutionCoefficient", restitutionCoefficient_,
        "(0, 1]", restitutionCoefficient_ > 0 && restitutionCoefficient_ <= 1
    );
    ktcFoam::checkWallCoeff
    (
        site, dict, wallCoeffName_.c_str(), wallCoeff_, "[0, 1]",
        wallCoeff_ >= 0 && wallCoeff_ <= 1
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ktcParticleWallThetaFvPatchScalarField::
ktcParticleWallThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const word& wallCoeffName,
    const scalar restitutionDefault,
    const scalar wallCoeffDefault
)
:
    mixedFvPatchScalarField(p, iF),
    restitutionCoefficient_(restitutionDefault),
    wallCoeffName_(wallCoeffName),
    wallCoeff_(wallCoeffDefault)
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::ktcParticleWallThetaFvPatchScalarField::
ktcParticleWallThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict,
    const word& wallCoeffName
)
:
    mixedFvPatchScalarField(p, iF),
    restitutionCoefficient_(0),
    wallCoeffName_(wallCoeffName),
    wallCoeff_(0)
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


Foam::ktcParticleWallThetaFvPatchScalarField::
ktcParticleWallThetaFvPatchScalarField
(
    const ktcParticleWallThetaFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    wallCoeffName_(ptf.wallCoeffName_),
    wallCoeff_(ptf.wallCoeff_)
{}


Foam::ktcParticleWallThetaFvPatchScalarField::
ktcParticleWallThetaFvPatchScalarField
(
    const ktcParticleWallThetaFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    wallCoeffName_(ptf.wallCoeffName_),
    wallCoeff_(ptf.wallCoeff_)
{}


Foam::ktcParticleWallThetaFvPatchScalarField::
ktcParticleWallThetaFvPatchScalarField
(
    const ktcParticleWallThetaFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    restitutionCoefficient_(ptf.restitutionCoefficient_),
    wallCoeffName_(ptf.wallCoeffName_),
    wallCoeff_(ptf.wallCoeff_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ktcParticleWallThetaFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const phaseModel& phase = ktcFoam::patchPhase(*this);

    const fvPatchScalarField& gs0 =
        ktcFoam::phasePatchField<scalar>(patch(), "gs0", phase);
    const fvPatchScalarField& kappa =
        ktcFoam::phasePatchField<scalar>(patch(), "kappa", phase);
    const scalarField Theta(patchInternalField());
    const scalarField& delta = patch().deltaCoeffs();

    scalarField qGen(Theta.size(), Zero);
    scalarField qDiss(Theta.size(), Zero);
    wallFluxes(phase, Theta, gs0, qGen, qDiss);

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

        // q_diss = D Theta (D >= 0); kappa dTheta/dn = q_gen - D Theta_wall
        const scalar D = Theta[facei] > 0 ? qDiss[facei]/Theta[facei] : 0;
        const scalar kd = kappa[facei]*delta[facei];
        if (D > 0)
        {
            vf[facei] = D/(D + kd);
            rv[facei] = qGen[facei]/D;
            rg[facei] = 0;
        }
        else
        {
            vf[facei] = 0;
            rv[facei] = Theta[facei];
            rg[facei] = kappa[facei] > 0 ? qGen[facei]/kappa[facei] : 0;
        }
    }

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::ktcParticleWallThetaFvPatchScalarField::write
(
    Ostream& os
) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("restitutionCoefficient", restitutionCoefficient_);
    os.writeEntry(wallCoeffName_, wallCoeff_);
    writeEntry("value", os);
}


// ************************************************************************* //
