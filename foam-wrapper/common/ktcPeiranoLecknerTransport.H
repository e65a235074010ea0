/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcFoam::PeiranoLecknerTransport

Description
    Shared evaluation of the seed paper's Peirano-Leckner stresses and
    conductivity (A2)-(A7) with k12 = 0, in OpenFOAM's conventions, via
    ktc_pl_foam_array (closures-c transport.h):
        nu    = nu_t + nu_c                       (viscosityModel::nu)
        kappa = (3/2) alpha rho (kappa_t + kappa_c) (conductivityModel::kappa)

    The particle relaxation time t12_x (A4) comes from the case's drag model
    (t12_x = alpha rho / K, K from phaseProperties, alpha floored at the
    phase's residualAlpha), or is infinite (Jenkins-Richman / Lun et al. 1984
    limit, singular at alpha = 0):

    \verbatim
    ktcPeiranoLecknerCoeffs
    {
        relaxationTime  drag;   // drag (default) | none
        phase           particles;  // optional: the dispersed phase
    }
    \endverbatim

    If no twoPhaseSystem is registered (e.g. a test application) "drag"
    falls back to "none" with a warning.

SourceFiles
    ktcPeiranoLecknerTransport.C

\*---------------------------------------------------------------------------*/

#ifndef ktcPeiranoLecknerTransport_H
#define ktcPeiranoLecknerTransport_H

#include "volFields.H"
#include "dictionary.H"
#include "ktcTransportInputs.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

class PeiranoLecknerTransport
{
public:

    //- Source of t12_x
    enum class relaxation { drag, none };

private:

    relaxation relaxation_;

    word phaseName_;

public:

    // Constructors

        //- Construct from the <TypeName>Coeffs dictionary
        explicit PeiranoLecknerTransport(const dictionary& coeffDict);


    // Member Functions

        //- Re-read the coefficients
        void read(const dictionary& coeffDict);

        //- Evaluate; nu or kappa may be nullptr
        void evaluate
        (
            const word& what,
            const transportInputs& args,
            volScalarField* nu,
            volScalarField* kappa
        ) const;
};


} // End namespace ktcFoam
} // End namespace Foam

#endif
