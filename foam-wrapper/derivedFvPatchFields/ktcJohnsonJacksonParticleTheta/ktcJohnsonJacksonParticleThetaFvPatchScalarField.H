/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcJohnsonJacksonParticleThetaFvPatchScalarField

Description
    Johnson & Jackson (1987) granular-temperature wall condition from
    closures-c (ktc_jj_wall, wall.h): the energy flux into the particles

        kappa dTheta/dn = q_gen - q_diss,
        q_gen  = (pi sqrt(3)/(6 alphaMax)) phi rho alpha g0 sqrt(Theta) |U|^2,
        q_diss = (pi sqrt(3)/(4 alphaMax)) (1 - e_w^2) rho alpha g0 Theta^1.5,

    written as a mixed condition with valueFraction D/(D + kappa deltaCoeffs),
    D = q_diss/Theta, refValue q_gen/D (a fixed gradient q_gen/kappa when
    e_w = 1). kappa is the phase's (dynamic) conductivity field
    kappa.<phase>, Theta the wall cells' value, alpha, g0 (gs0.<phase>), rho
    and U the face values, as OpenFOAM's JohnsonJacksonParticleTheta.

    Why a project copy: in v1912 the stock condition divides by the dynamic
    kappa [kg/m/s] but omits the particle density from both wall terms, so its
    wall flux is rho_s times too small (for glass beads, 2540 times: the wall
    acts as nearly adiabatic). This condition includes it, and takes the
    formula from closures-c, the same as the standalone solver.

    Before the kinetic-theory model has evaluated gs0 (the first evaluation
    at start-up, gs0 = 0 on the patch) a face is zero-gradient. A closure
    status other than KTC_OK stops the run with the face and its inputs.

    \verbatim
    walls
    {
        type                    ktcJohnsonJacksonParticleTheta;
        restitutionCoefficient  0.9;    // e_w, (0, 1]
        specularityCoefficient  0.3;    // phi, [0, 1]
        value                   uniform 1e-2;
    }
    \endverbatim

    alphaMax is read from the particle turbulence dictionary's
    RAS/kineticTheoryCoeffs (as the stock condition).

See also
    ktcParticleWallThetaFvPatchScalarField (the mixed condition, the
    coefficients)

SourceFiles
    ktcJohnsonJacksonParticleThetaFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef ktcJohnsonJacksonParticleThetaFvPatchScalarField_H
#define ktcJohnsonJacksonParticleThetaFvPatchScalarField_H

#include "ktcParticleWallThetaFvPatchScalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
    Class ktcJohnsonJacksonParticleThetaFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class ktcJohnsonJacksonParticleThetaFvPatchScalarField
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
    TypeName("ktcJohnsonJacksonParticleTheta");


    // Constructors

        //- Construct from patch and internal field
        ktcJohnsonJacksonParticleThetaFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        ktcJohnsonJacksonParticleThetaFvPatchScalarField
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
                new ktcJohnsonJacksonParticleThetaFvPatchScalarField(*this)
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
                new ktcJohnsonJacksonParticleThetaFvPatchScalarField(*this, iF)
            );
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
