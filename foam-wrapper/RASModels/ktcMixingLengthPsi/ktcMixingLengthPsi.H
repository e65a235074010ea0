/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::RASModels::ktcMixingLengthPsi

Description
    Gas-phase RAS model for a riser: the zero-equation eddy viscosities of
    riser1d (model.eddyViscosity, same names), optionally reduced by the
    seed paper's psi(alpha_s) = (1 - alpha_s^(1/3))^2, eq. (13), of the
    local solids fraction:

        mixingLength       mu_t = psi rho l(y)^2 |S|
        mixingLengthFloor  mu_t = psi smax(rho l(y)^2 |S|, mu_R)
        reichardt          mu_t = psi mu_R,
        mu_R = rho kappa u_tau R (1 - xi^2)(1 + 2 xi^2)/6,  xi = 1 - y/R,

    with l Nikuradse's length for a pipe of radius (or a channel of
    half-width) R at the wall distance y (clipped to R), |S| =
    sqrt(2)|symm(grad U)|, and smax the smooth maximum of closures-c's
    ktc_eddy_viscosity_floor (the finite core: Reichardt's distribution,
    finite on the axis, as the floor under the mixing length, which
    vanishes there). All from ktc_gas_eddy_viscosity_array (mixingLength:
    ktc_mixing_length_psi_array), closures-c turbulence.h; nut = mu_t/rho.

    vanDriest on (default off) damps the mixing length by van Driest's
    f = 1 - exp(-y+/A+), y+ = y u_tau/nu (A+ = Aplus, 26), as riser1d does
    for a resolved wall or Spalding's wall function: l -> f l and
    mu_R -> f^2 mu_R (ktc_gas_eddy_viscosity_vd_array). With it, the wall
    may be resolved (nut calculated, 0) or carry nutUSpaldingWallFunction.

    u_tau, the friction velocity, is local: on every wall face
    u_tau = sqrt((nu + nut_w) |dU/dn|) (the wall shear stress over the
    gas density, with the wall function's nut_w), carried to every cell
    from its nearest wall face by a mesh wave (OpenFOAM's patchDataWave, the
    wall distance's own), so each height of a developing riser has the
    u_tau of its own wall. It lags one update (the wall shear of the last
    one); at rest u_tau = 0 and mu_R = 0.

    No transport equation, so a riser case needs no k-epsilon. k() and
    epsilon() are not modelled and return zero fields.

    Needs the wall distance (fvSchemes: wallDist { method meshWave; }).
    Wall patches of nut.<phase>: "calculated" gives nut = 0 at the wall (a
    resolved wall, the wall cell inside the viscous sublayer), or a wall
    function that needs only U, e.g. nutUSpaldingWallFunction (Spalding's
    law; k is not modelled), for wall cells in the buffer or log layer.
    The mixing length is not van-Driest damped (riser1d damps it only for
    a resolved wall).

    \verbatim
    RASModel ktcMixingLengthPsi;
    ktcMixingLengthPsiCoeffs
    {
        R             0.027;          // [m] pipe radius / channel half-width, > 0
        psi           on;             // reduce by psi(alpha_s) of the other phase
        eddyViscosity mixingLength;   // mixingLength | mixingLengthFloor | reichardt
        kappa         0.41;           // von Karman constant of mu_R, (0, 1)
    }
    \endverbatim

    The recommended set of riser1d (model.preset recommended):
    eddyViscosity mixingLengthFloor; psi off.

SourceFiles
    ktcMixingLengthPsi.C

\*---------------------------------------------------------------------------*/

#ifndef ktcMixingLengthPsi_H
#define ktcMixingLengthPsi_H

#include "RASModel.H"
#include "eddyViscosity.H"
#include "phaseCompressibleTurbulenceModel.H"
#include "EddyDiffusivity.H"
#include "phaseModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

class ktcMixingLengthPsi
:
    public eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
{
    // Private data

        const phaseModel& phase_;

        dimensionedScalar R_;

        bool psi_;

        //- Which eddy viscosity (closures-c ktc_eddy_model)
        int model_;

        //- von Karman constant of Reichardt's distribution
        scalar kappa_;

        //- van Driest damping of the mixing length (and of mu_R)
        bool vanDriest_;

        //- van Driest's constant A+
        scalar Aplus_;


    // Private Member Functions

        void readCoeffs();

        void correctNut();

        //- Friction velocity of the nearest wall face, per cell and face
        tmp<volScalarField> nearestWallUTau() const;

        ktcMixingLengthPsi(const ktcMixingLengthPsi&) = delete;
        void operator=(const ktcMixingLengthPsi&) = delete;


public:

    //- Runtime type information
    TypeName("ktcMixingLengthPsi");


    // Constructors

        ktcMixingLengthPsi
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
    virtual ~ktcMixingLengthPsi() = default;


    // Member Functions

        virtual bool read();

        virtual tmp<volScalarField> k() const;

        virtual tmp<volScalarField> epsilon() const;

        virtual void correct();
};


} // End namespace RASModels
} // End namespace Foam

#endif
