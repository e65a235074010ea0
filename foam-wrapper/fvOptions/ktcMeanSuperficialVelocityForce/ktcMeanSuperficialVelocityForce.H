/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::fv::ktcMeanSuperficialVelocityForce

Description
    Driving force for a periodic (cyclic) multiphase pipe or channel: a
    uniform mean pressure gradient G [Pa/m] along flowDir, applied to every
    listed phase as a pressure gradient acts, alpha_k G per unit volume,
    adjusted every time step so that the volume-averaged superficial
    velocity of one phase,

        Vs = sum(alpha U . flowDir V) / sum(V),

    stays at the target (twoPhaseEulerFoam's momentum equations call the
    phase-fraction form of addSup). The controller is proportional-integral
    with one time constant tau: with the mixture density rho_m (volume mean)
    and the error e = Vs_target - Vs,

        G = G_I + (rho_m/tau) e,    dG_I/dt = (rho_m/tau) e / (4 tau)

    (critically damped for a first-order response of inertia rho_m). With
    cyclic p_rgh the suspension's weight is carried by the hydrostatic part
    of p, so the time-mean G is the frictional pressure gradient and

        -dP/dz = <G> + rho_m g.

    Every step the log gets one line
        ktcMeanSuperficialVelocityForce: Vs <Vs> target <Vs_t> gradP <G>
    and at write times G_I goes to <time>/uniform/<name>Properties, from
    where a restart continues.

    \verbatim
    riserDrive
    {
        type            ktcMeanSuperficialVelocityForce;
        fields          (U.air U.particles);  // phases the gradient acts on
        phase           air;                  // phase whose Vs is held
        Vs              10;                   // [m/s], target superficial velocity
        flowDir         (0 1 0);              // unit vector is taken
        tau             0.1;                  // [s], > 0, controller time constant
        gradP0          50;                   // [Pa/m], initial G_I
    }
    \endverbatim

SourceFiles
    ktcMeanSuperficialVelocityForce.C

\*---------------------------------------------------------------------------*/

#ifndef ktcMeanSuperficialVelocityForce_H
#define ktcMeanSuperficialVelocityForce_H

#include "fvOption.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
               Class ktcMeanSuperficialVelocityForce Declaration
\*---------------------------------------------------------------------------*/

class ktcMeanSuperficialVelocityForce
:
    public option
{
    // Private data

        //- Phase whose superficial velocity is held
        word phaseName_;

        //- Target superficial velocity [m/s]
        scalar Vs_;

        //- Unit flow direction
        vector flowDir_;

        //- Controller time constant [s]
        scalar tau_;

        //- Integral part of the gradient [Pa/m]
        scalar gradPI_;

        //- Gradient applied in the current time step [Pa/m]
        scalar gradP_;

        //- Time index of the last update
        label timeIndex_;


    // Private Member Functions

        //- Update the gradient once per time step
        void update();

        //- Write G_I at write times
        void writeProps() const;

        //- No copy construct
        ktcMeanSuperficialVelocityForce
        (
            const ktcMeanSuperficialVelocityForce&
        ) = delete;

        //- No copy assignment
        void operator=(const ktcMeanSuperficialVelocityForce&) = delete;


public:

    //- Runtime type information
    TypeName("ktcMeanSuperficialVelocityForce");


    // Constructors

        //- Construct from explicit source name and mesh
        ktcMeanSuperficialVelocityForce
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~ktcMeanSuperficialVelocityForce() = default;


    // Member Functions

        //- Phase-fraction form (twoPhaseEulerFoam): alpha G flowDir
        virtual void addSup
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Without a phase fraction the force has no meaning: fatal
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Without a phase fraction the force has no meaning: fatal
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Read the coefficients
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
