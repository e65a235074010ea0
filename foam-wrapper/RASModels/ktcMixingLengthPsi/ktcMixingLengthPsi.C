/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcMixingLengthPsi.H"
#include "twoPhaseSystem.H"
#include "wallDist.H"
#include "ktcFoamFields.H"
#include "ktcCoeffs.H"
#include "ktc/turbulence.h"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::RASModels::ktcMixingLengthPsi::ktcMixingLengthPsi
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const phaseModel& phase,
    const word& propertiesName,
    const word& type
)
:
    eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
    (
        type,
        alpha,
        rho,
        U,
        alphaRhoPhi,
        phi,
        phase,
        propertiesName
    ),
    phase_(phase),
    R_("R", dimLength, 1),
    psi_(true)
{
    readCoeffs();

    if (type == typeName)
    {
        printCoeffs(type);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::RASModels::ktcMixingLengthPsi::readCoeffs()
{
    R_ = ktcFoam::readCoeff(coeffDict_, "R", dimLength, ktcFoam::positive());
    psi_ = ktcFoam::readSwitch(coeffDict_, "psi", true);
}


void Foam::RASModels::ktcMixingLengthPsi::correctNut()
{
    const twoPhaseSystem& fluid = refCast<const twoPhaseSystem>(phase_.fluid());
    const volScalarField& y = wallDist::New(mesh_).y();

    const volScalarField strain
    (
        "strain",
        sqrt(2.0)*mag(symm(fvc::grad(U_)))
    );
    const volScalarField alphaS
    (
        "alphaSolids",
        min(max(fluid.otherPhase(phase_), scalar(0)), scalar(1))
    );

    volScalarField mut(ktcFoam::newField("mut", y, rho_.dimensions()*dimViscosity));

    const double R = R_.value();
    const bool usePsi = psi_;

    ktcFoam::evaluate
    (
        typeName + "::mixingLength",
        {&y, &rho_, &strain, &alphaS},
        {},
        {&mut},
        [R, usePsi]
        (
            std::size_t n, const double* const* in, const double*,
            double* const* out, std::size_t* ibad
        )
        {
            return ktc_mixing_length_psi_array
            (
                n, in[0], R, in[1], in[2], usePsi ? in[3] : nullptr,
                out[0], nullptr, nullptr, ibad
            );
        }
    );

    // Kinematic eddy viscosity of the phase. Wall functions keep their own
    // patch values under assignment; evaluate them from the new field.
    nut_ = mut/rho_;
    nut_.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::RASModels::ktcMixingLengthPsi::read()
{
    if
    (
        eddyViscosity
        <
            RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
        >::read()
    )
    {
        readCoeffs();
        return true;
    }
    return false;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcMixingLengthPsi::k() const
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            IOobject
            (
                IOobject::groupName("k", U_.group()),
                runTime_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(sqr(dimVelocity), Zero)
        )
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcMixingLengthPsi::epsilon() const
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            IOobject
            (
                IOobject::groupName("epsilon", U_.group()),
                runTime_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(sqr(dimVelocity)/dimTime, Zero)
        )
    );
}


void Foam::RASModels::ktcMixingLengthPsi::correct()
{
    eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >::correct();

    if (!turbulence_)
    {
        return;
    }

    correctNut();
}


// ************************************************************************* //
