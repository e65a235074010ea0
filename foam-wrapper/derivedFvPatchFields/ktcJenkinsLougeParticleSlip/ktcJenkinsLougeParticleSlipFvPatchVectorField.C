/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcJenkinsLougeParticleSlipFvPatchVectorField.H"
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
        fvPatchVectorField,
        ktcJenkinsLougeParticleSlipFvPatchVectorField
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField::readCoeffs
(
    const dictionary& dict
)
{
    frictionCoefficient_ = dict.get<scalar>("frictionCoefficient");
    uSmall_ = dict.getOrDefault<scalar>("uSmall", 1e-6);

    const ktcFoam::wallSite site(ktcFoam::siteOf(*this));
    ktcFoam::checkWallCoeff
    (
        site, dict, "frictionCoefficient", frictionCoefficient_, "[0, 1]",
        frictionCoefficient_ >= 0 && frictionCoefficient_ <= 1
    );
    ktcFoam::checkWallCoeff
    (
        site, dict, "uSmall", uSmall_, "[0, inf)", uSmall_ >= 0 && uSmall_ < GREAT
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField::
ktcJenkinsLougeParticleSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    frictionCoefficient_(0.092),
    uSmall_(1e-6)
{
    refValue() = Zero;
    valueFraction() = Zero;
}


Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField::
ktcJenkinsLougeParticleSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    frictionCoefficient_(0),
    uSmall_(0)
{
    readCoeffs(dict);
    refValue() = Zero;
    valueFraction() = Zero;

    if (dict.found("value"))
    {
        fvPatchVectorField::operator=
        (
            vectorField("value", dict, p.size())
        );
    }
    else
    {
        fvPatchVectorField::operator=(patchInternalField());
    }
}


Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField::
ktcJenkinsLougeParticleSlipFvPatchVectorField
(
    const ktcJenkinsLougeParticleSlipFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    frictionCoefficient_(ptf.frictionCoefficient_),
    uSmall_(ptf.uSmall_)
{}


Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField::
ktcJenkinsLougeParticleSlipFvPatchVectorField
(
    const ktcJenkinsLougeParticleSlipFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    frictionCoefficient_(ptf.frictionCoefficient_),
    uSmall_(ptf.uSmall_)
{}


Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField::
ktcJenkinsLougeParticleSlipFvPatchVectorField
(
    const ktcJenkinsLougeParticleSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    frictionCoefficient_(ptf.frictionCoefficient_),
    uSmall_(ptf.uSmall_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const phaseModel& phase = ktcFoam::patchPhase(*this);

    const fvPatchScalarField& gs0 =
        ktcFoam::phasePatchField<scalar>(patch(), "gs0", phase);
    const scalarField nut
    (
        ktcFoam::phasePatchField<scalar>(patch(), "nut", phase)
    );
    const word nuFricName(IOobject::groupName("nuFric", phase.name()));
    const scalarField nuFric
    (
        db().foundObject<volScalarField>(nuFricName)
      ? scalarField
        (
            patch().lookupPatchField<volScalarField, scalar>(nuFricName)
        )
      : scalarField(patch().size(), Zero)
    );
    const volScalarField& ThetaVf =
        db().lookupObject<volScalarField>
        (
            IOobject::groupName("Theta", phase.name())
        );
    const scalarField Theta
    (
        ThetaVf.boundaryField()[patch().index()].patchInternalField()
    );
    const scalarField& rho = phase.rho().boundaryField()[patch().index()];
    const scalarField& delta = patch().deltaCoeffs();

    const vectorField nHat(patch().nf());
    const vectorField Uc(patchInternalField());
    const scalarField u(mag(transform(I - sqr(nHat), Uc)));

    const scalar e = ktcFoam::particleRestitution(db(), phase);
    const scalarField Ps
    (
        ktcFoam::wallParticlePressure(ktcFoam::siteOf(*this), patch(), phase, Theta, e)
    );

    // e_w does not enter the shear (ktc_jl_wall checks it: any valid value)
    const ktc_jl_params jl{frictionCoefficient_, 0.9};
    scalarField& vf = valueFraction();

    forAll(u, facei)
    {
        if (gs0[facei] == 0)
        {
            // gs0 not evaluated yet (start-up): free slip
            vf[facei] = 0;
            continue;
        }

        double tau = 0, dtau = 0;
        const int st = ktc_jl_wall_shear
        (
            &jl, Ps[facei], Theta[facei], u[facei], uSmall_, &tau, &dtau
        );
        if (st != KTC_OK)
        {
            ktcFoam::wallError
            (
                ktcFoam::siteOf(*this), "ktc_jl_wall_shear", st, facei,
                {
                    {"Ps", Ps[facei], ">= 0"},
                    {"Theta", Theta[facei], ">= 0"},
                    {"u", u[facei], "finite"},
                    {"uSmall", uSmall_, ">= 0, > 0 where Theta = 0"},
                    {"frictionCoefficient", jl.mu_w, "[0, 1]"}
                }
            );
        }

        // c = tau/u (its limit dtau/du at u = 0)
        const scalar c = u[facei] > 0 ? tau/u[facei] : dtau;
        const scalar visc = rho[facei]*max(nut[facei] - nuFric[facei], 0.0)*delta[facei];
        vf[facei] = visc > c ? c/visc : 1.0;
    }

    partialSlipFvPatchVectorField::updateCoeffs();
}


void Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField::write
(
    Ostream& os
) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("frictionCoefficient", frictionCoefficient_);
    os.writeEntry("uSmall", uSmall_);
    writeEntry("value", os);
}


// ************************************************************************* //
