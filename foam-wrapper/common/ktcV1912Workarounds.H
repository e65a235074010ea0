/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Namespace
    Foam::ktcFoam::v1912

Description
    Workarounds for two bugs of OpenFOAM v1912's stock Johnson-Jackson wall
    conditions (twoPhaseEulerFoam's kineticTheoryModels), both the same
    class: a dictionary constructor that uses the base class's
    (patch, internalField) constructor and leaves coefficients of the base
    uninitialised until the first updateCoeffs.

      - JohnsonJacksonParticleSlip (a partialSlip): partialSlip gained a
        refValue in v1912 that this constructor leaves uninitialised; the
        slip velocity then depends on uninitialised memory (valgrind:
        "depends on uninitialised value(s)" from partialSlipFvPatchField;
        runs of the same case differ by several per cent).
        initJohnsonJacksonSlip sets it to partialSlip's documented default, 0.

      - JohnsonJacksonParticleTheta (a mixed): refValue, refGrad and
        valueFraction are uninitialised; a gradient of Theta taken before the
        first updateCoeffs (a model's momentum term at the first step) reads
        them: a floating-point exception or garbage. initJohnsonJacksonTheta
        starts them as zero gradient at the read value.

    Each acts only on the patches of the stock condition's type name and is
    a no-op for every other patch (the ktc wall conditions initialise their
    coefficients themselves). Called by the particle-phase RAS model's
    constructor.

SourceFiles
    ktcV1912Workarounds.C

\*---------------------------------------------------------------------------*/

#ifndef ktcV1912Workarounds_H
#define ktcV1912Workarounds_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{
namespace v1912
{

//- refValue = 0 on the JohnsonJacksonParticleSlip patches of U
void initJohnsonJacksonSlip(volVectorField& U);

//- Zero gradient at the read value on the JohnsonJacksonParticleTheta
//  patches of Theta
void initJohnsonJacksonTheta(volScalarField& Theta);

} // End namespace v1912
} // End namespace ktcFoam
} // End namespace Foam

#endif

// ************************************************************************* //
