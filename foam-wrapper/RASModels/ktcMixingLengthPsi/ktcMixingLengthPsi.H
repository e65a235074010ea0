/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::RASModels::ktcMixingLengthPsi

Description
    Gas-phase RAS model for a riser: mixing-length eddy viscosity from the
    wall distance (Nikuradse length for a pipe of radius R, or a channel of
    half-width R), reduced by the seed paper's psi(alpha_s) = (1 -
    alpha_s^(1/3))^2, eq. (13), of the local solids fraction:

        mu_t = psi(alpha_s) rho l(y)^2 |S|,   |S| = sqrt(2) |symm(grad U)|,

    from ktc_mixing_length_psi_array (closures-c turbulence.h); nut = mu_t/rho.
    No transport equation, so a riser case needs no k-epsilon. k() and
    epsilon() are not modelled and return zero fields.

    Needs the wall distance (fvSchemes: wallDist { method meshWave; }).
    Wall patches of nut.<phase>: "calculated" gives nut = 0 at the wall (a
    resolved wall, the wall cell inside the viscous sublayer), or a wall
    function that needs only U, e.g. nutUSpaldingWallFunction (Spalding's
    law; k is not modelled), for wall cells in the buffer or log layer.

    \verbatim
    RASModel ktcMixingLengthPsi;
    ktcMixingLengthPsiCoeffs
    {
        R       0.027;     // [m] pipe radius / channel half-width, > 0
        psi     on;        // reduce by psi(alpha_s) of the other phase
    }
    \endverbatim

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


    // Private Member Functions

        void readCoeffs();

        void correctNut();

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
