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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::
ktcJenkinsLougeParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    ktcParticleWallThetaFvPatchScalarField(p, iF, "frictionCoefficient", 0.9, 0.092)
{}


Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::
ktcJenkinsLougeParticleThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    ktcParticleWallThetaFvPatchScalarField(p, iF, dict, "frictionCoefficient")
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField::wallFluxes
(
    const phaseModel& phase,
    const scalarField& Theta,
    const scalarField& gs0,
    scalarField& qGen,
    scalarField& qDiss
) const
{
    const scalar e = ktcFoam::particleRestitution(db(), phase);
    const scalarField Ps
    (
        ktcFoam::wallParticlePressure(ktcFoam::siteOf(*this), patch(), phase, Theta, e)
    );

    const ktc_jl_params jl{wallCoeff(), restitutionCoefficient()};

    forAll(Theta, facei)
    {
        if (gs0[facei] == 0) continue;

        const int st = ktc_jl_wall
        (
            &jl, Ps[facei], Theta[facei], nullptr, &qGen[facei], &qDiss[facei]
        );
        if (st != KTC_OK)
        {
            ktcFoam::wallError
            (
                ktcFoam::siteOf(*this), "ktc_jl_wall", st, facei,
                {
                    {"Ps", Ps[facei], ">= 0"},
                    {"Theta", Theta[facei], ">= 0"},
                    {"frictionCoefficient", jl.mu_w, "[0, 1]"},
                    {"restitutionCoefficient", jl.e_w, "(0, 1]"}
                }
            );
        }
    }
}


// ************************************************************************* //
