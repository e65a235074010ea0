/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcJohnsonJacksonParticleThetaFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "twoPhaseSystem.H"
#include "ktcParticleWall.H"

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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::
ktcJohnsonJacksonParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    ktcParticleWallThetaFvPatchScalarField(p, iF, "specularityCoefficient", 0.9, 0.3)
{}


Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::
ktcJohnsonJacksonParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    ktcParticleWallThetaFvPatchScalarField(p, iF, dict, "specularityCoefficient")
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField::wallFluxes
(
    const phaseModel& phase,
    const scalarField& Theta,
    const scalarField& gs0,
    scalarField& qGen,
    scalarField& qDiss
) const
{
    const fvPatchScalarField& alpha =
        ktcFoam::phasePatchField<scalar>(patch(), "alpha", phase);
    const fvPatchVectorField& U =
        ktcFoam::phasePatchField<vector>(patch(), "U", phase);
    const scalarField& rho = phase.rho().boundaryField()[patch().index()];

    ktc_jj_params jj;
    ktc_jj_params_default(&jj);
    jj.phi = wallCoeff();
    jj.e_w = restitutionCoefficient();
    jj.eps_max =
        db().lookupObject<IOdictionary>
        (
            IOobject::groupName("turbulenceProperties", phase.name())
        ).subDict("RAS").subDict("kineticTheoryCoeffs").get<scalar>("alphaMax");

    forAll(Theta, facei)
    {
        if (gs0[facei] == 0) continue;

        const int st = ktc_jj_wall
        (
            &jj, alpha[facei], gs0[facei], rho[facei], Theta[facei],
            mag(U[facei]), nullptr, &qGen[facei], &qDiss[facei]
        );
        if (st != KTC_OK)
        {
            ktcFoam::wallError
            (
                ktcFoam::siteOf(*this), "ktc_jj_wall", st, facei,
                {
                    {"alpha", alpha[facei], "[0, alphaMax)"},
                    {"gs0", gs0[facei], ">= 1"},
                    {"rho", rho[facei], "> 0"},
                    {"Theta", Theta[facei], ">= 0"},
                    {"|U|", mag(U[facei]), ">= 0"},
                    {"specularityCoefficient", jj.phi, "[0, 1]"},
                    {"restitutionCoefficient", jj.e_w, "(0, 1]"},
                    {"alphaMax", jj.eps_max, "(0, 1)"}
                }
            );
        }
    }
}


// ************************************************************************* //
