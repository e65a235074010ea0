/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcV1912Workarounds.H"
#include "partialSlipFvPatchFields.H"
#include "mixedFvPatchFields.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::ktcFoam::v1912::initJohnsonJacksonSlip(volVectorField& U)
{
    volVectorField::Boundary& Ub = U.boundaryFieldRef();
    forAll(Ub, patchi)
    {
        if
        (
            Ub[patchi].type() == "JohnsonJacksonParticleSlip"
         && isA<partialSlipFvPatchVectorField>(Ub[patchi])
        )
        {
            refCast<partialSlipFvPatchVectorField>(Ub[patchi]).refValue()
                = Zero;
        }
    }
}


void Foam::ktcFoam::v1912::initJohnsonJacksonTheta(volScalarField& Theta)
{
    volScalarField::Boundary& Tb = Theta.boundaryFieldRef();
    forAll(Tb, patchi)
    {
        if
        (
            Tb[patchi].type() == "JohnsonJacksonParticleTheta"
         && isA<mixedFvPatchScalarField>(Tb[patchi])
        )
        {
            mixedFvPatchScalarField& m =
                refCast<mixedFvPatchScalarField>(Tb[patchi]);
            m.refValue() = m;
            m.refGrad() = Zero;
            m.valueFraction() = Zero;
        }
    }
}


// ************************************************************************* //
