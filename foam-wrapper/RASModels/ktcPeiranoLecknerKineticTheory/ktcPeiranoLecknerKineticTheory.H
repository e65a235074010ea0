/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::RASModels::ktcPeiranoLecknerKineticTheory

Description
    Particle-phase RAS model of the seed paper (Zhang & Reese 2003): the
    granular energy equation (5),

        (3/2) [d(alpha rho Theta)/dt + div(alpha rho U Theta)]
          = div(kappa grad Theta)                      conduction, flux (6)
          + tau : grad U                               shear production, (3)
          - P_s div U                                  particle-pressure work, (4)
          - gamma Theta                                collisional dissipation, (7)
          - 3 beta Theta                               drag dissipation
          + S                                          gas-turbulence source, (10)-(11)

    with the Peirano-Leckner stresses (A1)-(A7) (k12 = 0, t12_x from the
    drag), the Lun-Savage radial distribution (8) and the Lun pressure (4).
    Every coefficient comes from closures-c array calls on the fields' own
    memory; this class only gathers fields and assembles the fvMatrix.

    Positivity of Theta by the discretisation: sinks are implicit
    (fvm::Sp with a non-negative coefficient; the pressure work and the
    continuity correction through fvm::SuSp), sources are explicit and
    non-negative. The safety clip to [0, ThetaMax] after the solve, the clip
    of a negative discrete shear production and the Theta floor used to
    evaluate the gas-turbulence source (singular as 1/sqrt(Theta)) are
    counted and reported every step ("limiters:").

    Fields registered (for the stock JohnsonJacksonParticleSlip/Theta wall
    conditions and for output): Theta.<phase> (read), gs0.<phase>,
    kappa.<phase>, nuFric.<phase>, lambda.<phase>, and the base nut.<phase>.
    The wall conditions read alphaMax from the subdictionary
    kineticTheoryCoeffs: if any patch of Theta or U uses them, that entry
    must exist and equal this model's alphaMax (checked at start-up).

    \verbatim
    RASModel ktcPeiranoLecknerKineticTheory;
    ktcPeiranoLecknerKineticTheoryCoeffs
    {
        e                   0.98;      // (0, 1], required
        alphaMax            0.645;     // (0, 1), default Table 1
        radialModel         LunSavage; // closures-c name: LunSavage,
                                       // CarnahanStarling, foamLunSavage,
                                       // SinclairJackson
        alphaMinFriction    0.5;       // (0, alphaMax), SinclairJackson only
        relaxationTime      drag;      // drag | none (Jenkins-Richman limit)
        frictionalStressModel none;    // none | an OpenFOAM model (not C-backed)
        maxNut              1000;      // [m2/s], as OpenFOAM's kineticTheory
        ThetaMax            100;       // [m2/s2] safety clip, counted
        ThetaSmall          1e-6;      // [m2/s2] floor for the source S
        gasSourceCoeff      1;         // c_source, >= 0 (1 = the paper)
        gasSourceFluctuations on;      // include 8 Theta/pi in (11)

        // terms of eq. (5), all on by default
        conduction              on;
        shearProduction         on;
        pressureWork            on;
        collisionalDissipation  on;
        dragDissipation         on;
        gasTurbulenceSource     on;

        // momentum: twoPhaseEulerFoam applies grad P_s only as
        // pPrime() grad(alpha); on adds the Theta part (P_s/Theta) grad(Theta)
        thetaPressureGradient   on;
    }
    kineticTheoryCoeffs { alphaMax 0.645; }   // only for the JJ wall conditions
    \endverbatim

SourceFiles
    ktcPeiranoLecknerKineticTheory.C

\*---------------------------------------------------------------------------*/

#ifndef ktcPeiranoLecknerKineticTheory_H
#define ktcPeiranoLecknerKineticTheory_H

#include "RASModel.H"
#include "eddyViscosity.H"
#include "phaseCompressibleTurbulenceModel.H"
#include "EddyDiffusivity.H"
#include "phaseModel.H"
#include "frictionalStressModel.H"
#include "ktc/radial.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

class ktcPeiranoLecknerKineticTheory
:
    public eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
{
    // Private data

        const phaseModel& phase_;

        // Coefficients

            dimensionedScalar e_;
            dimensionedScalar alphaMax_;
            dimensionedScalar alphaMinFriction_;
            dimensionedScalar maxNut_;
            dimensionedScalar ThetaMax_;
            dimensionedScalar ThetaSmall_;
            scalar gasSourceCoeff_;
            bool gasSourceFluctuations_;
            bool thetaPressureGradient_;
            ktc_radial_model radial_;
            bool relaxationFromDrag_;

            bool conduction_;
            bool shearProduction_;
            bool pressureWork_;
            bool collisionalDissipation_;
            bool dragDissipation_;
            bool gasTurbulenceSource_;

        //- Optional OpenFOAM frictional stress model (not C-backed)
        autoPtr<kineticTheoryModels::frictionalStressModel>
            frictionalStressModel_;

        // Fields

            volScalarField Theta_;
            volScalarField lambda_;
            volScalarField gs0_;
            volScalarField kappa_;
            volScalarField nuFric_;

        // Limiter counters (totals over the run)

            label nClipLow_;
            label nClipHigh_;
            label nProdClip_;
            label nSourceFloor_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs();

        //- Check the JJ wall-condition dictionary
        void checkWallConditionDict() const;

        //- Radial parameters for libktc
        ktc_radial_params radialParams() const;

        //- g0 and g0prime of alpha (either pointer may be nullptr)
        void radial
        (
            const volScalarField& alpha,
            volScalarField* g0,
            volScalarField* g0prime
        ) const;

        //- P_s/Theta of alpha (Lun, paper eq. 4)
        tmp<volScalarField> PsCoeff() const;

        //- Drag coefficient K of the case
        tmp<volScalarField> dragK() const;

        //- nut_ and kappa_ (Peirano-Leckner) and lambda_ at the current Theta
        void transport(const volScalarField& alpha, const volScalarField& beta);

        //- nut is set in correct()
        void correctNut()
        {}

        //- Disallow copy
        ktcPeiranoLecknerKineticTheory(const ktcPeiranoLecknerKineticTheory&) = delete;
        void operator=(const ktcPeiranoLecknerKineticTheory&) = delete;


public:

    //- Runtime type information
    TypeName("ktcPeiranoLecknerKineticTheory");


    // Constructors

        ktcPeiranoLecknerKineticTheory
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            const volVectorField& U,
            const surfaceScalarField& alphaRhoPhi,
            const surfaceScalarField& phi,
            const phaseModel& transport,
            const word& propertiesName = turbulenceModel::propertiesName,
            const word& type = typeName
        );


    //- Destructor
    virtual ~ktcPeiranoLecknerKineticTheory() = default;


    // Member Functions

        virtual bool read();

        virtual tmp<volScalarField> nuEff() const
        {
            return this->nut();
        }

        virtual tmp<scalarField> nuEff(const label patchi) const
        {
            return this->nut(patchi);
        }

        virtual tmp<volScalarField> k() const;

        virtual tmp<volScalarField> epsilon() const;

        virtual tmp<volSymmTensorField> R() const;

        virtual tmp<volScalarField> pPrime() const;

        virtual tmp<surfaceScalarField> pPrimef() const;

        virtual tmp<volSymmTensorField> devRhoReff() const;

        virtual tmp<fvVectorMatrix> divDevRhoReff(volVectorField& U) const;

        virtual void correct();
};


} // End namespace RASModels
} // End namespace Foam

#endif
