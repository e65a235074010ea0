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

    (critically damped for a first-order response of inertia rho_m).

    Gravity in a periodic column: with constant/g non-zero and cyclic p_rgh,
    p = p_rgh + rho g h carries the weight with the local mixture density,
    so the axial pressure gradient differs across the section (larger where
    the suspension is denser) instead of being uniform as in fully developed
    flow. Set constant/g to zero and give the gravity here (entry g): the
    option adds the weight alpha_k rho_k g to each phase, the pressure
    gradient G is the same at every radius, and

        -dP/dz = <G>.

    With constant/g non-zero and no g here, -dP/dz = <G> + rho_m |g| (and the
    caveat above); both non-zero is a FatalIOError.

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
        g               (0 -9.81 0);          // [m/s2], optional (default 0)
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

        //- Gravity applied here as the phases' weight alpha rho g [m/s2]
        vector g_;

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


    // Access (the particle model's energy budget)

        //- Gradient applied in the current time step [Pa/m]
        scalar gradP() const
        {
            return gradP_;
        }

        //- Unit flow direction
        const vector& flowDir() const
        {
            return flowDir_;
        }

        //- Gravity the option applies [m/s2] (zero unless given)
        const vector& g() const
        {
            return g_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
