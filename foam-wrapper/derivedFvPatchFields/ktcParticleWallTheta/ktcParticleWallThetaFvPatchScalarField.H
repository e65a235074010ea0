/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcParticleWallThetaFvPatchScalarField

Description
    Abstract base of the granular-temperature wall conditions
    (ktcJohnsonJacksonParticleTheta, ktcJenkinsLougeParticleTheta): the
    energy flux into the particles

        kappa dTheta/dn = q_gen - q_diss

    written as a mixed condition with valueFraction D/(D + kappa deltaCoeffs),
    D = q_diss/Theta, refValue q_gen/D (a fixed gradient q_gen/kappa where
    D = 0); kappa is the phase's (dynamic) conductivity field kappa.<phase>,
    Theta the wall cells' value. Before the kinetic-theory model has
    evaluated gs0 (gs0 = 0 on the patch at start-up) a face is
    zero-gradient.

    The coefficients: restitutionCoefficient e_w in (0, 1] and one wall
    coefficient in [0, 1] named by the derived condition (Johnson-Jackson's
    specularityCoefficient, Jenkins-Louge's frictionCoefficient). A derived
    condition gives q_gen and q_diss (wallFluxes, from closures-c wall.h).

SourceFiles
    ktcParticleWallThetaFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef ktcParticleWallThetaFvPatchScalarField_H
#define ktcParticleWallThetaFvPatchScalarField_H

#include "mixedFvPatchFields.H"
#include "phaseModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
          Class ktcParticleWallThetaFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class ktcParticleWallThetaFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    // Private data

        //- Particle-wall restitution coefficient e_w
        scalar restitutionCoefficient_;

        //- Name of the wall coefficient (the derived condition's)
        word wallCoeffName_;

        //- The wall coefficient (specularity phi or friction mu_w)
        scalar wallCoeff_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs(const dictionary& dict);


protected:

    // Protected Member Functions

        //- e_w
        scalar restitutionCoefficient() const
        {
            return restitutionCoefficient_;
        }

        //- The wall coefficient
        scalar wallCoeff() const
        {
            return wallCoeff_;
        }

        //- q_gen and q_diss [W/m2] of the faces where gs0 != 0, at the wall
        //  cells' Theta (the other faces are not read)
        virtual void wallFluxes
        (
            const phaseModel& phase,
            const scalarField& Theta,
            const scalarField& gs0,
            scalarField& qGen,
            scalarField& qDiss
        ) const = 0;


    // Protected constructors

        //- Construct from patch and internal field, the wall coefficient's
        //  name and the defaults
        ktcParticleWallThetaFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const word& wallCoeffName,
            const scalar restitutionDefault,
            const scalar wallCoeffDefault
        );

        //- Construct from patch, internal field, dictionary and the wall
        //  coefficient's name
        ktcParticleWallThetaFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&,
            const word& wallCoeffName
        );

        //- Construct as copy
        ktcParticleWallThetaFvPatchScalarField
        (
            const ktcParticleWallThetaFvPatchScalarField&
        );


public:

    // Constructors (inherited by the derived conditions)

        //- Construct by mapping onto a new patch
        ktcParticleWallThetaFvPatchScalarField
        (
            const ktcParticleWallThetaFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy setting internal field reference
        ktcParticleWallThetaFvPatchScalarField
        (
            const ktcParticleWallThetaFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );


    //- Destructor
    virtual ~ktcParticleWallThetaFvPatchScalarField() = default;


    // Member functions

        //- Update the coefficients associated with the patch field
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
