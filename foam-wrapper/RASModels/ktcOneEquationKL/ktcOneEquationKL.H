/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::RASModels::ktcOneEquationKL

Description
    Gas-phase one-equation k-l RAS model of riser1d (model.eddyViscosity
    kl), every closure from closures-c turbulence.h:

        d(alpha rho k)/dt + div(alpha rho U k)
          = div(alpha rho (nu + nut/sigma_k) grad k)
          + alpha mu_t |S|^2 - alpha D(k) - Pi(k),

        mu_t = psi rho C_mu^(1/4) l sqrt(k) f_mu     (ktc_kl_viscosity, psi (13)),
        D    = rho C_mu^(3/4) k^(3/2)/(l f_eps)      (ktc_kl_dissipation),
        Pi   = 2 beta k/(1 + eta)                    (ktc_kl_particle_sink, Simonin),
        eta  = (3/2) C_mu^(1/4) l / sqrt(k) / t12_x,

    with l Nikuradse's length at the wall distance y (clipped to R), |S| =
    sqrt(2)|symm(grad U)|, f_mu, f_eps Wolfshtein's damping, beta the drag
    coefficient K of the case's drag model and 1/t12_x = beta/(alpha_s
    rho_s) (alpha_s floored at the particle phase's residualAlpha). D and Pi
    are implicit (fvm::Sp of D/k, Pi/k), the production explicit.

    Wall treatment, by the patch type of k.<phase> on the walls:
    - kqRWallFunction: the log-law wall function of riser1d. In every wall
      cell k = u_tau^2/sqrt(C_mu) (ktc_kl_wall_k), u_tau from the log law
      u+ = ln(y+)/kappa + B (linear below y+_lam) at the wall cell's
      tangential velocity and distance (ktc_loglaw_utau); use
      nutkWallFunction with kappa and E = exp(kappa B) on nut.<phase>, so
      the wall shear is rho u_tau^2. The damping constants default to 0
      (riser1d: no damping with a wall function).
    - anything else (e.g. fixedValue 0): a resolved wall; the damping
      constants default to Wolfshtein's.

    \verbatim
    RASModel ktcOneEquationKL;
    ktcOneEquationKLCoeffs
    {
        R            0.027;   // [m] pipe radius / channel half-width, > 0
        psi          off;     // reduce mu_t by psi(alpha_s) of the other phase
        particleSink on;      // Pi in the k equation (riser1d model.klParticleSink)
        Cmu          0.09;    // (0, 1)
        sigmak       1;       // > 0
        Amu          0;       // >= 0; default 0 with wall functions, else 70
        Aeps         0;       // >= 0; default 0 with wall functions, else 5.08
        kappa        0.41;    // log law (wall function), (0, 1)
        B            5.2;     // log law intercept, >= 0
    }
    \endverbatim

    Needs the wall distance (fvSchemes: wallDist { method meshWave; }) and
    k.<phase> (read from the time directory).

SourceFiles
    ktcOneEquationKL.C

\*---------------------------------------------------------------------------*/

#ifndef ktcOneEquationKL_H
#define ktcOneEquationKL_H

#include "RASModel.H"
#include "eddyViscosity.H"
#include "phaseCompressibleTurbulenceModel.H"
#include "EddyDiffusivity.H"
#include "phaseModel.H"

#include "ktc/turbulence.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

class ktcPeiranoLecknerKineticTheory;

class ktcOneEquationKL
:
    public eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
{
    // Private data

        const phaseModel& phase_;

        volScalarField k_;

        dimensionedScalar R_;
        bool psi_;
        bool particleSink_;
        ktc_kl_params kl_;
        ktc_loglaw_params loglaw_;

        //- Wall patches whose k is a wall function
        labelList wallFunctionPatches_;


    // Private Member Functions

        void readCoeffs();

        //- Eddy viscosity from k (psi-reduced), dynamic [Pa s]
        tmp<volScalarField> muT() const;

        //- Nikuradse length at the wall distance
        tmp<volScalarField> mixingLength() const;

        //- The wall-function values of k in the wall cells
        void wallFunctionK(labelList& cells, scalarList& values) const;

        ktcOneEquationKL(const ktcOneEquationKL&) = delete;
        void operator=(const ktcOneEquationKL&) = delete;


protected:

        //- nut = mu_t/rho from k, then the nut boundary conditions
        virtual void correctNut();


public:

    //- Runtime type information
    TypeName("ktcOneEquationKL");


    // Constructors

        ktcOneEquationKL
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
    virtual ~ktcOneEquationKL() = default;


    // Member Functions

        virtual bool read();

        virtual tmp<volScalarField> k() const
        {
            return k_;
        }

        //- Dissipation rate D/(rho) [m2/s3] (from ktc_kl_dissipation)
        virtual tmp<volScalarField> epsilon() const;

        //- Effective diffusivity of k
        tmp<volScalarField> DkEff() const
        {
            return tmp<volScalarField>
            (
                new volScalarField("DkEff", this->nut_/kl_.sigma_k + this->nu())
            );
        }

        //- The particles' ktcPeiranoLecknerKineticTheory when its source is
        //  Simonin's (the k equation's particle term is then beta (2k - k12)),
        //  else nullptr
        const ktcPeiranoLecknerKineticTheory* simoninPartner() const;

        //- The particle term of the k equation [W/m3] (internal field): beta
        //  (2k - k12) with a ktcPeiranoLecknerKineticTheory of sourceForm
        //  simonin, else ktc_kl_particle_sink; 0 with particleSink off
        tmp<volScalarField> particleTerm() const;

        //- The k-l parameters (closures-c ktc_kl_params)
        const ktc_kl_params& klParams() const
        {
            return kl_;
        }

        virtual void correct();
};


} // End namespace RASModels
} // End namespace Foam

#endif

// ************************************************************************* //
