/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::granularPressureModels::ktcGranularPressureModel

Description
    Base of the C-backed granular pressure models: the coefficient in front
    of Theta and its alpha-derivative come from ktc_pressure_coeff_array
    (closures-c pressure.h) on the fields' own memory.

SourceFiles
    ktcGranularPressureModel.C

\*---------------------------------------------------------------------------*/

#ifndef ktcGranularPressureModel_H
#define ktcGranularPressureModel_H

#include "granularPressureModel.H"
#include "ktc/pressure.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{

class ktcGranularPressureModel
:
    public granularPressureModel
{
protected:

    // Protected data

        const ktc_pressure_model model_;

        //- "<type>::granularPressureCoeff" and "...Prime", the names an
        //  error message gives (built once, not at every call)
        const word coeffName_;
        const word coeffPrimeName_;


public:

    // Constructors

        ktcGranularPressureModel
        (
            const dictionary& dict,
            const word& type,
            const ktc_pressure_model model
        );


    //- Destructor
    virtual ~ktcGranularPressureModel() = default;


    // Member Functions

        tmp<volScalarField> granularPressureCoeff
        (
            const volScalarField& alpha1,
            const volScalarField& g0,
            const volScalarField& rho1,
            const dimensionedScalar& e
        ) const;

        tmp<volScalarField> granularPressureCoeffPrime
        (
            const volScalarField& alpha1,
            const volScalarField& g0,
            const volScalarField& g0prime,
            const volScalarField& rho1,
            const dimensionedScalar& e
        ) const;
};


} // End namespace granularPressureModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
