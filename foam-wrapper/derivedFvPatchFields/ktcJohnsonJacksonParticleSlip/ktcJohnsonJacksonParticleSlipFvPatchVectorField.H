/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcJohnsonJacksonParticleSlipFvPatchVectorField

Description
    OpenFOAM v1912's JohnsonJacksonParticleSlip with one fix: partialSlip's
    refValue (new in v1912) is initialised to its documented default 0.
    The stock dictionary constructor leaves it uninitialised, so the wall
    slip velocity, and with it the whole solution, depends on uninitialised
    memory (runs of the same case differ). Same dictionary as the stock
    condition:

    \verbatim
    walls
    {
        type            ktcJohnsonJacksonParticleSlip;
        specularityCoefficient 0.3;
        value           uniform (0 0 0);
    }
    \endverbatim

    ktcPeiranoLecknerKineticTheory applies the same fix to the stock
    condition itself; this type is for OpenFOAM's own kineticTheory.

SourceFiles
    ktcJohnsonJacksonParticleSlipFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef ktcJohnsonJacksonParticleSlipFvPatchVectorField_H
#define ktcJohnsonJacksonParticleSlipFvPatchVectorField_H

#include "JohnsonJacksonParticleSlipFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class ktcJohnsonJacksonParticleSlipFvPatchVectorField
:
    public JohnsonJacksonParticleSlipFvPatchVectorField
{
public:

    //- Runtime type information
    TypeName("ktcJohnsonJacksonParticleSlip");


    // Constructors

        ktcJohnsonJacksonParticleSlipFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF
        );

        ktcJohnsonJacksonParticleSlipFvPatchVectorField
        (
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const dictionary& dict
        );

        ktcJohnsonJacksonParticleSlipFvPatchVectorField
        (
            const ktcJohnsonJacksonParticleSlipFvPatchVectorField& ptf,
            const fvPatch& p,
            const DimensionedField<vector, volMesh>& iF,
            const fvPatchFieldMapper& mapper
        );

        ktcJohnsonJacksonParticleSlipFvPatchVectorField
        (
            const ktcJohnsonJacksonParticleSlipFvPatchVectorField& ptf
        );

        ktcJohnsonJacksonParticleSlipFvPatchVectorField
        (
            const ktcJohnsonJacksonParticleSlipFvPatchVectorField& ptf,
            const DimensionedField<vector, volMesh>& iF
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new ktcJohnsonJacksonParticleSlipFvPatchVectorField(*this)
            );
        }

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new ktcJohnsonJacksonParticleSlipFvPatchVectorField(*this, iF)
            );
        }
};


} // End namespace Foam

#endif
