/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcJenkinsLougeParticleSlipFvPatchVectorField

Description
    Particle velocity wall condition of Jenkins & Louge (1997): a flat,
    frictional wall in the sliding limit. The wall shear on the solids is
    mu_w P_s against the slip, with its direction interpolated below the
    fluctuation speed (closures-c wall.h, ktc_jl_wall_shear, the same call
    as riser1d's wall.model jenkinsLouge):

        tau = mu_w P_s u / sqrt(u^2 + u0^2),   u0 = sqrt(3 Theta) + uSmall,

    u the tangential solids velocity of the wall cell, P_s the particle
    pressure (the paper's eq. 4, closures-c ktc_pressure_coeff, Lun) at the
    face solids fraction and gs0.<phase> and the wall cell's Theta, and
    the particle-particle restitution e of the phase's RAS model
    (RAS/<RASModel>Coeffs/e).

    Written as partialSlip: the wall stress balance
    rho nu (u - U_wall) deltaCoeffs = tau(u), with nu = nut - nuFric of the
    phase, gives U_wall = (1 - f) u with f = (tau/u)/(rho nu deltaCoeffs),
    clipped to [0, 1] (no slip where the wall friction exceeds what the
    particle viscosity carries): the wall shear is tau at the wall cell's
    velocity, as in riser1d.

    Before the kinetic-theory model has evaluated gs0 (gs0 = 0 on the patch
    at start-up) a face is free slip. A closure status other than KTC_OK
    stops the run with the face and its inputs.

    \verbatim
    walls
    {
        type                ktcJenkinsLougeParticleSlip;
        frictionCoefficient 0.092;  // mu_w, [0, 1] (glass, Foerster et al. 1994)
        uSmall              1e-6;   // [m/s], >= 0 (optional; regularises Theta = 0)
        value               uniform (0 0 0);
    }
    \endverbatim

SourceFiles
    ktcJenkinsLougeParticleSlipFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef ktcJenkinsLougeParticleSlipFvPatchVectorField_H
#define ktcJenkinsLougeParticleSlipFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
         Class ktcJenkinsLougeParticleSlipFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class ktcJenkinsLougeParticleSlipFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private data

        //- Particle-wall friction coefficient mu_w
        scalar frictionCoefficient_;

        //- Regularising speed added to sqrt(3 Theta) [m/s]
        scalar uSmall_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs(const dictionary& dict);


public:

    //- Runtime type information
    TypeName("ktcJenkinsLougeParticleSlip");


    // Constructors

        //- Construct from patch and internal field
        ktcJenkinsLougeParticleSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        ktcJenkinsLougeParticleSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        ktcJenkinsLougeParticleSlipFvPatchVectorField
        (
            const ktcJenkinsLougeParticleSlipFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        ktcJenkinsLougeParticleSlipFvPatchVectorField
        (
            const ktcJenkinsLougeParticleSlipFvPatchVectorField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new ktcJenkinsLougeParticleSlipFvPatchVectorField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        ktcJenkinsLougeParticleSlipFvPatchVectorField
        (
            const ktcJenkinsLougeParticleSlipFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new ktcJenkinsLougeParticleSlipFvPatchVectorField(*this, iF)
            );
        }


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
