/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcMixingLengthPsi.H"
#include "twoPhaseSystem.H"
#include "wallDist.H"
#include "wallFvPatch.H"
#include "patchDataWave.H"
#include "wallPointData.H"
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
    psi_(true),
    model_(KTC_EDDY_MIXING_LENGTH),
    kappa_(0.41),
    vanDriest_(false),
    Aplus_(26)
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

    const word model
    (
        coeffDict_.getOrDefault<word>("eddyViscosity", "mixingLength")
    );
    if (model == "mixingLength")
    {
        model_ = KTC_EDDY_MIXING_LENGTH;
    }
    else if (model == "mixingLengthFloor")
    {
        model_ = KTC_EDDY_MIXING_LENGTH_FLOOR;
    }
    else if (model == "reichardt")
    {
        model_ = KTC_EDDY_REICHARDT;
    }
    else
    {
        FatalIOErrorInFunction(coeffDict_)
            << "Coefficient 'eddyViscosity' = " << model
            << " in dictionary " << coeffDict_.name()
            << " is not one of the allowed values"
            << " (mixingLength mixingLengthFloor reichardt)"
            << exit(FatalIOError);
    }
    kappa_ = ktcFoam::readCoeffOrDefault
    (
        coeffDict_, "kappa", dimless, 0.41, ktcFoam::openUnit()
    ).value();

    vanDriest_ = ktcFoam::readSwitch(coeffDict_, "vanDriest", false);
    Aplus_ = ktcFoam::readCoeffOrDefault
    (
        coeffDict_, "Aplus", dimless, 26, ktcFoam::positive()
    ).value();

    if (model_ != KTC_EDDY_MIXING_LENGTH || vanDriest_)
    {
        bool anyWall = false;
        forAll(mesh_.boundary(), patchi)
        {
            anyWall = anyWall || isA<wallFvPatch>(mesh_.boundary()[patchi]);
        }
        if (!anyWall)
        {
            FatalIOErrorInFunction(coeffDict_)
                << "Coefficient 'eddyViscosity' = " << model
                << " in dictionary " << coeffDict_.name()
                << " needs the friction velocity of a wall, and the mesh"
                << " has no wall patch" << exit(FatalIOError);
        }
    }
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcMixingLengthPsi::nearestWallUTau() const
{
    tmp<volScalarField> tuTau
    (
        ktcFoam::newField("uTau", rho_, dimVelocity)
    );
    volScalarField& uTau = tuTau.ref();

    // u_tau on the wall faces: sqrt(tau_w/rho) = sqrt((nu + nut_w)|dU/dn|)
    const tmp<volScalarField> tnu(this->nu());
    labelHashSet wallIDs;
    List<scalarField> wallData(mesh_.boundary().size());
    UPtrList<scalarField> patchData(mesh_.boundary().size());
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& p = mesh_.boundary()[patchi];
        wallData[patchi].setSize(p.size(), Zero);
        if (isA<wallFvPatch>(p))
        {
            wallIDs.insert(patchi);
            wallData[patchi] = sqrt
            (
                (tnu().boundaryField()[patchi] + nut_.boundaryField()[patchi])
               *mag(U_.boundaryField()[patchi].snGrad())
            );
        }
        patchData.set(patchi, &wallData[patchi]);
    }

    // Carry each wall face's value to the cells (and faces) nearest to it
    patchDataWave<wallPointData<scalar>> wave
    (
        mesh_, wallIDs, patchData, true
    );
    uTau.primitiveFieldRef() = wave.cellData();
    volScalarField::Boundary& ubf = uTau.boundaryFieldRef();
    forAll(ubf, patchi)
    {
        if (ubf[patchi].size())
        {
            ubf[patchi] == wave.patchData()[patchi];
        }
    }
    return tuTau;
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

    if (vanDriest_)
    {
        const volScalarField uTau(nearestWallUTau());
        const volScalarField nu(this->nu());
        const ktc_eddy_model model = ktc_eddy_model(model_);
        const double kappa = kappa_;
        const double Aplus = Aplus_;
        ktcFoam::evaluate
        (
            typeName + "::eddyViscosityVanDriest",
            {&y, &rho_, &nu, &strain, &uTau, &alphaS},
            {&mut},
            [R, usePsi, model, kappa, Aplus]
            (
                std::size_t n, const double* const* in, double* const* out,
                std::size_t* ibad
            )
            {
                return ktc_gas_eddy_viscosity_vd_array
                (
                    model, n, in[0], R, kappa, Aplus, in[1], in[2], in[3],
                    in[4], usePsi ? in[5] : nullptr, out[0], ibad
                );
            }
        );
    }
    else if (model_ == KTC_EDDY_MIXING_LENGTH)
    {
        ktcFoam::evaluate
        (
            typeName + "::mixingLength",
            {&y, &rho_, &strain, &alphaS},
            {&mut},
            [R, usePsi]
            (
                std::size_t n, const double* const* in, double* const* out,
                std::size_t* ibad
            )
            {
                return ktc_mixing_length_psi_array
                (
                    n, in[0], R, in[1], in[2], usePsi ? in[3] : nullptr,
                    out[0], nullptr, nullptr, ibad
                );
            }
        );
    }
    else
    {
        const volScalarField uTau(nearestWallUTau());
        const ktc_eddy_model model = ktc_eddy_model(model_);
        const double kappa = kappa_;
        ktcFoam::evaluate
        (
            typeName + "::eddyViscosity",
            {&y, &rho_, &strain, &uTau, &alphaS},
            {&mut},
            [R, usePsi, model, kappa]
            (
                std::size_t n, const double* const* in, double* const* out,
                std::size_t* ibad
            )
            {
                return ktc_gas_eddy_viscosity_array
                (
                    model, n, in[0], R, kappa, in[1], in[2], in[3],
                    usePsi ? in[4] : nullptr, out[0], ibad
                );
            }
        );
    }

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
    // a zero-equation model: zero, calculated patches
    return ktcFoam::newField
    (
        IOobject::groupName("k", U_.group()), nut_, sqr(dimVelocity)
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ktcMixingLengthPsi::epsilon() const
{
    // a zero-equation model: zero, calculated patches
    return ktcFoam::newField
    (
        IOobject::groupName("epsilon", U_.group()), nut_, sqr(dimVelocity)/dimTime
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
