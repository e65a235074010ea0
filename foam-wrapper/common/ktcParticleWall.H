/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Namespace
    Foam::ktcFoam

Description
    What the particle wall conditions share: the phase of a patch field, the
    particle-particle restitution coefficient of its turbulence model, the
    particle pressure on the wall faces from closures-c (the paper's
    eq. 4, ktc_pressure_coeff with KTC_PRESSURE_LUN, the pressure of
    ktcPeiranoLecknerKineticTheory), at the face solids fraction and radial
    function (gs0.<phase>) and the wall cells' Theta, as riser1d takes it
    in its wall cell, and the one report of their errors (wallError): a
    closures-c status at a face, or a coefficient of the condition's
    dictionary outside its range, as a FatalError naming the condition, the
    field, the patch, and every input with its value and allowed range.

    No closure formula lives here.

SourceFiles
    ktcParticleWall.C

\*---------------------------------------------------------------------------*/

#ifndef ktcParticleWall_H
#define ktcParticleWall_H

#include "fvPatchFields.H"
#include "volFields.H"
#include "phaseModel.H"
#include <initializer_list>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

//- Where a wall condition reports from: its type, its field and its patch
struct wallSite
{
    word type;
    word field;
    word patch;
};

//- The wallSite of a patch field
template<class Type>
wallSite siteOf(const fvPatchField<Type>& pf)
{
    return wallSite{pf.type(), pf.internalField().name(), pf.patch().name()};
}

//- One input of a wall closure in an error report: its name, its value and
//  its allowed range ("[0, 1]", ">= 0", ...)
struct wallInput
{
    const char* name;
    scalar value;
    const char* range;
};

//- The one report of a wall condition's errors: FatalError for the closures-c
//  status of `closure` (ktc_jl_wall, ...) at face facei of the site, or,
//  with dict (facei ignored), FatalIOError for a coefficient of the
//  condition's dictionary outside its range; both name the condition, the
//  field, the patch and every input with its value and allowed range
void wallError
(
    const wallSite& site,
    const word& closure,
    const int status,
    const label facei,
    std::initializer_list<wallInput> inputs,
    const dictionary* dict = nullptr
);

//- A coefficient of a wall condition's dictionary: wallError (KTC_EPARAM)
//  unless ok, the coefficient's value being within range
void checkWallCoeff
(
    const wallSite& site,
    const dictionary& dict,
    const char* name,
    const scalar value,
    const char* range,
    const bool ok
);

//- The phase of a patch field (its internal field's group)
const phaseModel& patchPhase(const fvPatchField<scalar>& pf);
const phaseModel& patchPhase(const fvPatchField<vector>& pf);

//- The patch field of the phase's field name.<phase> on patch
template<class Type>
const fvPatchField<Type>& phasePatchField
(
    const fvPatch& patch,
    const word& name,
    const phaseModel& phase
)
{
    return patch.lookupPatchField
    <
        GeometricField<Type, fvPatchField, volMesh>, Type
    >(IOobject::groupName(name, phase.name()));
}

//- Particle-particle restitution coefficient 'e' of the phase's RAS model
//  (turbulenceProperties.<phase>: RAS/<RASModel>Coeffs/e)
scalar particleRestitution(const objectRegistry& db, const phaseModel& phase);

//- Particle pressure P_s [Pa] on the patch faces at the given Theta; a
//  closure status other than KTC_OK stops (wallError) with the face and its
//  inputs. 0 on faces where gs0 is 0 (not evaluated yet, at start-up)
tmp<scalarField> wallParticlePressure
(
    const wallSite& site,
    const fvPatch& patch,
    const phaseModel& phase,
    const scalarField& Theta,
    const scalar e
);

} // End namespace ktcFoam
} // End namespace Foam

#endif
