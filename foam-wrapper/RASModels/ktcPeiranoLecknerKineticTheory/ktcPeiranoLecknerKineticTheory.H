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
        sourceForm          paper;     // paper | koch: the constant of (10);
                                       // simonin: Simonin's covariance
                                       // source beta k12 from the gas's
                                       // eddy viscosity (needs R)
                                       // (riser1d model.sourceForm)
        R                   0.027;     // [m] > 0, pipe radius of the mixing
                                       // length; sourceForm simonin only
        freePath            unbounded; // unbounded | hrenyaSinclair |
                                       // hrenyaSinclairAllKinetic: the
                                       // dilute term (Hrenya & Sinclair), or
                                       // all of the kinetic parts, of (A3),
                                       // (A7) divided by 1 + d/(6 sqrt2 alpha L)
                                       // (riser1d model.freePath)
        L                   0.027;     // [m] > 0, the bound's length (the
                                       // riser radius); not for unbounded

        // terms of eq. (5), all on by default
        conduction              on;
        shearProduction         on;
        pressureWork            on;
        collisionalDissipation  on;
        dragDissipation         on;
        gasTurbulenceSource     on;
        collisionalStresses     on;     // nu_c (A2) and kappa_c (A6)

        reducedModel            full;   // full | jenkinsRichman |
                                        // kineticStresses | algebraicT |
                                        // noGasSource (as riser1d)
        writeDiagnostics        off;    // regime fields at write times

        // momentum: twoPhaseEulerFoam applies grad P_s only as
        // pPrime() grad(alpha); on adds the Theta part (P_s/Theta) grad(Theta)
        thetaPressureGradient   on;
        // gradient: the whole grad P_s in the momentum equation (one Gauss
        // gradient, zero for a uniform P_s on any mesh) and pPrime() only
        // the frictional part; split: pPrime() = Theta d(P_s/Theta)/d(alpha)
        // in the pressure equation (implicit in the phase fraction) and, with
        // thetaPressureGradient on, the Theta part in the momentum equation
        particlePressureForce   gradient;
    }
    kineticTheoryCoeffs { alphaMax 0.645; }   // only for the JJ wall conditions
    \endverbatim

    Reduced models (the 1D solver's model.reduced, same names and meaning):
    a reduced model sets switches: jenkinsRichman relaxationTime none
    (1/t12_x = 0 in (A3), (A7)); kineticStresses collisionalStresses off (no
    (A2), (A6); the pressure (4) and bulk viscosity (A1) stay); algebraicT
    conduction off; noGasSource gasTurbulenceSource off. An explicit entry
    with the same value is accepted, one that contradicts the reduced model
    is a FatalIOError naming the key, its value and the allowed value.

    Diagnostics (writeDiagnostics on; nothing is computed when off): at
    every write time, after the Theta solve, the volScalarFields
        t12x.<phase>    gas-particle relaxation time t12_x (A4)     [s]
        t2c.<phase>     collision time t2_c (A5)                    [s]
        tEddy.<phase>   gas eddy time 1/|grad U_gas|                [s]
        St.<phase>      Stokes number t12x/tEddy                    [-]
        Rep.<phase>     (1 - alpha) rho_gas |U - U_gas| d / mu_gas  [-]
        nucByNut.<phase> collisional/kinetic viscosity (A2)/(A3)    [-]
    (time scales capped at GREAT = 1e15 s where the rate is 0; nucByNut 0
    where Theta = 0), and the terms of eq. (5) per unit volume [W/m3], each
    its contribution to the right-hand side (sources > 0, sinks < 0; 0 for a
    term switched off):
        ThetaProduction.<phase>, ThetaConduction.<phase>,
        ThetaPressureWork.<phase>, ThetaCollisionalDissipation.<phase>,
        ThetaDragDissipation.<phase>, ThetaGasSource.<phase>;
    one log line "ktc energy shares: ..." with each term's share of
    sum_terms integral |term| dV (closures-c ktc_energy_shares); and one
    "ktc energy budget (integral dV, W): ..." with the two-phase budget of
    riser1d's summary.json energy_budget_W_per_m: pressure work (a
    ktcMeanSuperficialVelocityForce drive's gradient included) = lifting +
    drag work + gas-stress work + solids shear + solids wall work, their
    imbalance, and the granular source against what the gas has to give
    (docs/foam-wrapper.md). The closure values come from closures-c calls
    (regime.h, transport.h, energy.h, pressure.h).

SourceFiles
    ktcPeiranoLecknerKineticTheory.C              constructor, correct, stresses
    ktcPeiranoLecknerKineticTheoryCoeffs.C        the Coeffs: reading, checks,
                                                  closure options
    ktcPeiranoLecknerKineticTheoryEnergy.C        the terms of eq. (5)
    ktcPeiranoLecknerKineticTheoryDiagnostics.C   writeDiagnostics

\*---------------------------------------------------------------------------*/

#ifndef ktcPeiranoLecknerKineticTheory_H
#define ktcPeiranoLecknerKineticTheory_H

#include "ktcOneEquationKL.H"

#include "RASModel.H"
#include "eddyViscosity.H"
#include "phaseCompressibleTurbulenceModel.H"
#include "EddyDiffusivity.H"
#include "phaseModel.H"
#include "frictionalStressModel.H"
#include "ktc/radial.h"
#include "ktc/transport.h"
#include "ktc/energy.h"
#include "PtrList.H"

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
            //- sourceForm koch (else paper)
            bool sourceKoch_;
            //- sourceForm simonin: Simonin's covariance source beta k12
            bool sourceSimonin_;
            //- R of Nikuradse's mixing length for sourceForm simonin [m]
            scalar sourceR_;
            //- L of the Hrenya-Sinclair mean-free-path bound [m]; 0: unbounded
            scalar freePathLength_;
            //- which terms the bound divides (ktc_free_path_form)
            int freePathForm_;
            bool thetaPressureGradient_;
            //- particlePressureForce gradient: grad P_s whole in the
            //  momentum equation, pPrime() only the frictional part
            bool pressureGradientWhole_;
            ktc_radial_model radial_;
            bool relaxationFromDrag_;

            //- The terms of eq. (5) kept (conduction, shearProduction,
            //  pressureWork, collisionalDissipation, dragDissipation,
            //  gasTurbulenceSource) and the production clip
            ktc_energy_options terms_;
            bool collisionalStresses_;

            //- Named reduced model (full, jenkinsRichman, ...)
            word reducedModel_;

            //- Write the regime diagnostic fields at write times
            bool writeDiagnostics_;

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

        //- Diagnostic fields (allocated on the first write time when on)
        PtrList<volScalarField> diagnostics_;

        //- Time index of the last "ktc energy shares" log line
        label diagnosticsTimeIndex_;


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

        //- Drag coefficient K of the case
        tmp<volScalarField> dragK() const;

        //- nut_ and kappa_ (Peirano-Leckner) and lambda_ at the current Theta
        void transport(const volScalarField& alpha, const volScalarField& beta);

        //- The gas model when it transports k (ktcOneEquationKL) and the
        //  source is Simonin's: Simonin's model in full, k12 from that k in
        //  the source and in (A3), (A7); else nullptr
        const ktcOneEquationKL* transportedK() const;

        //- k12 and t12t of (A3), (A7): filled, and true, when Simonin's
        //  model in full applies to the stresses (transportedK() and
        //  relaxationTime drag); else the fields are left and false
        bool stressCovariance
        (
            const volScalarField& beta,
            volScalarField& k12,
            volScalarField& t12t
        ) const;

        //- Simonin's k12 and t12t with the transported k (ktcSimoninCovariance)
        void transportedCovariance
        (
            const volScalarField& beta,
            volScalarField& k12,
            volScalarField* t12t
        ) const;

        //- Set the switches of the named reduced model, check explicit
        //  entries against it
        void readReducedModel(const dictionary& d);

        //- Options of the Peirano-Leckner stresses (reduced models)
        ktc_pl_foam_options stressOptions() const;

        //- P_s/Theta (Lun, eq. 4)
        tmp<volScalarField> PsCoeff
        (
            const volScalarField& alpha,
            const volScalarField& g0
        ) const;

        //- Options of the gas-turbulence source (10)-(11)
        ktc_gas_source_params gasSourceParams() const;

        //- Dimensions of a term of eq. (5) [W/m3]
        dimensionSet dimEnergyRate() const;

        //- Shear work tau : grad U (the stress (3) with nut_, lambda_)
        tmp<volScalarField> shearWork(const volTensorField& gradU) const;

        //- Gas-turbulence source S at max(Theta, ThetaSmall) (cells below
        //  ThetaSmall counted in nFloor)
        tmp<volScalarField> gasSource
        (
            const volScalarField& alpha,
            label& nFloor
        ) const;

        //- Outputs of energyTerms: the terms of eq. (5) (contributions to
        //  the right-hand side, W/m3; 0 where a term is off) and the
        //  implicit sink coefficients gamma (7) and J1 = 3 beta [kg/m3/s]
        struct energyTermOutputs
        {
            volScalarField& production;
            volScalarField& source;
            volScalarField& conduction;
            volScalarField& pressureWork;
            volScalarField& collisional;
            volScalarField& drag;
            volScalarField& gamma;
            volScalarField& J1;
        };

        //- The terms of eq. (5) per cell with this model's switches
        //  (closures-c ktc_energy_balance_array), from the parts the
        //  discretisation gives (shear work, gas source, conduction -div q,
        //  pressure work -P_s div U: zero fields where a term is off);
        //  internalOnly: the cells only, negative shear work clipped and
        //  counted in nClip (for the matrix), else every patch too (for
        //  the written diagnostics)
        void energyTerms
        (
            const volScalarField& alpha,
            const volScalarField& beta,
            const volScalarField& shearWork,
            const volScalarField& source,
            const volScalarField& conduction,
            const volScalarField& pressureWork,
            const energyTermOutputs& out,
            const bool internalOnly,
            label& nClip
        ) const;

        //- Diagnostic field i (created on first use)
        volScalarField& diagnosticField
        (
            const label i,
            const word& name,
            const dimensionSet& dims
        );

        //- Compute the diagnostic fields and log the energy shares
        void diagnostics
        (
            const volScalarField& alpha,
            const volScalarField& beta,
            const volTensorField& gradU
        );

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

        //- Simonin's covariance source beta k12 (sourceForm simonin)
        bool simoninSource() const
        {
            return sourceSimonin_;
        }

        //- R of the covariance's mixing length [m] (sourceForm simonin)
        scalar simoninR() const
        {
            return sourceR_;
        }

        //- The granular temperature [m2/s2]
        const volScalarField& Theta() const
        {
            return Theta_;
        }

        virtual tmp<surfaceScalarField> pPrimef() const;

        virtual tmp<volSymmTensorField> devRhoReff() const;

        virtual tmp<fvVectorMatrix> divDevRhoReff(volVectorField& U) const;

        virtual void correct();
};


} // End namespace RASModels
} // End namespace Foam

#endif
