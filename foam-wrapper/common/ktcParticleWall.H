/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Namespace
    Foam::ktcFoam

Description
    What the particle wall conditions share: the phase of a patch field, the
    particle-particle restitution coefficient of its turbulence model, and
    the particle pressure on the wall faces from closures-c (the paper's
    eq. 4, ktc_pressure_coeff with KTC_PRESSURE_LUN, the pressure of
    ktcPeiranoLecknerKineticTheory), at the face solids fraction and radial
    function (gs0.<phase>) and the wall cells' Theta, as riser1d takes it
    in its wall cell.

    No closure formula lives here.

SourceFiles
    ktcParticleWall.C

\*---------------------------------------------------------------------------*/

#ifndef ktcParticleWall_H
#define ktcParticleWall_H

#include "fvPatchFields.H"
#include "phaseModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

//- The phase of a patch field (its internal field's group)
const phaseModel& patchPhase(const fvPatchField<scalar>& pf);
const phaseModel& patchPhase(const fvPatchField<vector>& pf);

//- Particle-particle restitution coefficient 'e' of the phase's RAS model
//  (turbulenceProperties.<phase>: RAS/<RASModel>Coeffs/e)
scalar particleRestitution(const objectRegistry& db, const phaseModel& phase);

//- Particle pressure P_s [Pa] on the patch faces at the given Theta; a
//  closure status other than KTC_OK stops with the face and its inputs.
//  0 on faces where gs0 is 0 (not evaluated yet, at start-up)
tmp<scalarField> wallParticlePressure
(
    const word& what,
    const fvPatch& patch,
    const phaseModel& phase,
    const scalarField& Theta,
    const scalar e
);

} // End namespace ktcFoam
} // End namespace Foam

#endif
