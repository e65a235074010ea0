/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcParticleWall.H"
#include "twoPhaseSystem.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "ktcFoamFields.H"

#include "ktc/status.h"
#include "ktc/pressure.h"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

namespace
{

template<class Type>
const Foam::phaseModel& phaseOf(const Foam::fvPatchField<Type>& pf)
{
    const Foam::twoPhaseSystem& fluid =
        pf.db().template lookupObject<Foam::twoPhaseSystem>("phaseProperties");
    return
        fluid.phase1().name() == pf.internalField().group()
      ? fluid.phase1()
      : fluid.phase2();
}

}


void Foam::ktcFoam::wallError
(
    const wallSite& site,
    const word& closure,
    const int status,
    const label facei,
    std::initializer_list<wallInput> inputs,
    const dictionary* dict
)
{
    OStringStream os;
    for (const wallInput& in : inputs)
    {
        os  << nl << "    '" << in.name << "' = " << in.value
            << " (allowed " << in.range << ")";
    }
    const std::string where
    (
        "field " + site.field
      + (site.type.empty() ? std::string() : " (" + site.type + ")")
      + " on patch " + site.patch
    );
    if (dict)
    {
        FatalIOErrorInFunction(*dict)
            << "Coefficient outside the allowed range, " << where.c_str()
            << ":" << os.str().c_str() << nl << exit(FatalIOError);
    }
    FatalErrorInFunction
        << closure << " returned " << status << " ("
        << statusText(status).c_str() << "), " << where.c_str()
        << ", face " << facei << "; inputs:" << os.str().c_str() << nl
        << exit(FatalError);
}


void Foam::ktcFoam::checkWallCoeff
(
    const wallSite& site,
    const dictionary& dict,
    const char* name,
    const scalar value,
    const char* range,
    const bool ok
)
{
    if (!ok)
    {
        wallError(site, "dictionary", KTC_EPARAM, -1, {{name, value, range}}, &dict);
    }
}


const Foam::phaseModel& Foam::ktcFoam::patchPhase
(
    const fvPatchField<scalar>& pf
)
{
    return phaseOf(pf);
}


const Foam::phaseModel& Foam::ktcFoam::patchPhase
(
    const fvPatchField<vector>& pf
)
{
    return phaseOf(pf);
}


Foam::scalar Foam::ktcFoam::particleRestitution
(
    const objectRegistry& db,
    const phaseModel& phase
)
{
    const dictionary& ras =
        db.lookupObject<IOdictionary>
        (
            IOobject::groupName("turbulenceProperties", phase.name())
        ).subDict("RAS");
    const word model(ras.get<word>("RASModel"));
    return ras.subDict(model + "Coeffs").get<scalar>("e");
}


Foam::tmp<Foam::scalarField> Foam::ktcFoam::wallParticlePressure
(
    const wallSite& site,
    const fvPatch& patch,
    const phaseModel& phase,
    const scalarField& Theta,
    const scalar e
)
{
    const fvPatchScalarField& alpha =
        ktcFoam::phasePatchField<scalar>(patch, "alpha", phase);
    const fvPatchScalarField& gs0 =
        ktcFoam::phasePatchField<scalar>(patch, "gs0", phase);
    const scalarField& rho = phase.rho().boundaryField()[patch.index()];

    tmp<scalarField> tPs(new scalarField(Theta.size(), Zero));
    scalarField& Ps = tPs.ref();
    forAll(Ps, facei)
    {
        if (gs0[facei] == 0)
        {
            // gs0 not evaluated yet (start-up): the caller skips the face
            continue;
        }
        double coeff = 0;
        const int st = ktc_pressure_coeff
        (
            KTC_PRESSURE_LUN, alpha[facei], gs0[facei], 0.0, rho[facei], e,
            &coeff, nullptr
        );
        if (st != KTC_OK)
        {
            wallError
            (
                site, "ktc_pressure_coeff (the wall particle pressure)", st,
                facei,
                {
                    {"alpha", alpha[facei], "[0, 1)"},
                    {"gs0", gs0[facei], ">= 1"},
                    {"rho", rho[facei], "> 0"},
                    {"e", e, "(0, 1]"}
                }
            );
        }
        Ps[facei] = coeff*Theta[facei];
    }
    return tPs;
}


// ************************************************************************* //
