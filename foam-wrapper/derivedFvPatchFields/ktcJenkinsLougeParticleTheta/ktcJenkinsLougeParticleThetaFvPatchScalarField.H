/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcJenkinsLougeParticleThetaFvPatchScalarField

Description
    Granular-temperature wall condition of Jenkins & Louge (1997): a flat,
    frictional wall in the sliding limit, from closures-c (ktc_jl_wall,
    wall.h, the same call as riser1d's wall.model jenkinsLouge). The energy
    flux into the particles

        kappa dTheta/dn = q_gen - q_diss,
        q_gen  = (21/16) mu_w^2 (1 + e_w) P_s sqrt(3 Theta),
        q_diss = (3/8) (1 - e_w) P_s sqrt(3 Theta),

    with P_s the particle pressure (the paper's eq. 4, closures-c
    ktc_pressure_coeff, Lun) at the face solids fraction and gs0.<phase>,
    the wall cell's Theta and the particle-particle restitution e of the
    phase's RAS model (RAS/<RASModel>Coeffs/e). Written as a mixed
    condition with valueFraction D/(D + kappa deltaCoeffs), D = q_diss/Theta,
    refValue q_gen/D (a fixed gradient q_gen/kappa when e_w = 1), as
    ktcJohnsonJacksonParticleTheta; kappa is the phase's (dynamic)
    conductivity field kappa.<phase>.

    Before the kinetic-theory model has evaluated gs0 (gs0 = 0 on the patch
    at start-up) a face is zero-gradient. A closure status other than
    KTC_OK stops the run with the face and its inputs.

    \verbatim
    walls
    {
        type                    ktcJenkinsLougeParticleTheta;
        restitutionCoefficient  0.9;    // e_w, (0, 1]
        frictionCoefficient     0.092;  // mu_w, [0, 1]
        value                   uniform 1e-2;
    }
    \endverbatim

See also
    ktcParticleWallThetaFvPatchScalarField (the mixed condition, the
    coefficients)

SourceFiles
    ktcJenkinsLougeParticleThetaFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef ktcJenkinsLougeParticleThetaFvPatchScalarField_H
#define ktcJenkinsLougeParticleThetaFvPatchScalarField_H

#include "ktcParticleWallThetaFvPatchScalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
    Class ktcJenkinsLougeParticleThetaFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class ktcJenkinsLougeParticleThetaFvPatchScalarField
:
    public ktcParticleWallThetaFvPatchScalarField
{
protected:

    // Protected Member Functions

        //- q_gen and q_diss from closures-c
        virtual void wallFluxes
        (
            const phaseModel& phase,
            const scalarField& Theta,
            const scalarField& gs0,
            scalarField& qGen,
            scalarField& qDiss
        ) const;


public:

    //- Runtime type information
    TypeName("ktcJenkinsLougeParticleTheta");


    // Constructors

        //- Construct from patch and internal field
        ktcJenkinsLougeParticleThetaFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        ktcJenkinsLougeParticleThetaFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch, and as copy setting the
        //  internal field reference: the base's
        using ktcParticleWallThetaFvPatchScalarField::
            ktcParticleWallThetaFvPatchScalarField;

        //- Construct and return a clone
        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new ktcJenkinsLougeParticleThetaFvPatchScalarField(*this)
            );
        }

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new ktcJenkinsLougeParticleThetaFvPatchScalarField(*this, iF)
            );
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
