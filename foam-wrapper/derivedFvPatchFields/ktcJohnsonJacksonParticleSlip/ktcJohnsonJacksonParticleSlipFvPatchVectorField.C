/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcJohnsonJacksonParticleSlipFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        ktcJohnsonJacksonParticleSlipFvPatchVectorField
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ktcJohnsonJacksonParticleSlipFvPatchVectorField::
ktcJohnsonJacksonParticleSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(p, iF)
{
    refValue() = Zero;
}


Foam::ktcJohnsonJacksonParticleSlipFvPatchVectorField::
ktcJohnsonJacksonParticleSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(p, iF, dict)
{
    refValue() = Zero;
}


Foam::ktcJohnsonJacksonParticleSlipFvPatchVectorField::
ktcJohnsonJacksonParticleSlipFvPatchVectorField
(
    const ktcJohnsonJacksonParticleSlipFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf, p, iF, mapper)
{}


Foam::ktcJohnsonJacksonParticleSlipFvPatchVectorField::
ktcJohnsonJacksonParticleSlipFvPatchVectorField
(
    const ktcJohnsonJacksonParticleSlipFvPatchVectorField& ptf
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf)
{}


Foam::ktcJohnsonJacksonParticleSlipFvPatchVectorField::
ktcJohnsonJacksonParticleSlipFvPatchVectorField
(
    const ktcJohnsonJacksonParticleSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    JohnsonJacksonParticleSlipFvPatchVectorField(ptf, iF)
{}


// ************************************************************************* //
