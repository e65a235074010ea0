/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::radialModels::ktcRadialModel

Description
    Base of the C-backed radial distribution models: g0 and g0prime come
    from ktc_radial_g0_array (closures-c radial.h) on the fields' own memory,
    for the internal field and every patch. Concrete models only choose the
    ktc_radial_model and, if they like, their own alphaMax.

SourceFiles
    ktcRadialModel.C

\*---------------------------------------------------------------------------*/

#ifndef ktcRadialModel_H
#define ktcRadialModel_H

#include "radialModel.H"
#include "ktc/radial.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

class ktcRadialModel
:
    public radialModel
{
protected:

    // Protected data

        //- libktc model selector
        const ktc_radial_model model_;

        //- Own alphaMax overriding the kinetic-theory one (if > 0)
        scalar ownAlphaMax_;


    // Protected Member Functions

        //- Parameters for one call
        ktc_radial_params params
        (
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const;

        //- g0 (derivative = false) or g0prime (true)
        tmp<volScalarField> eval
        (
            const volScalarField& alpha,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax,
            const bool derivative
        ) const;


public:

    // Constructors

        ktcRadialModel(const dictionary& dict, const ktc_radial_model model);


    //- Destructor
    virtual ~ktcRadialModel() = default;


    // Member Functions

        tmp<volScalarField> g0
        (
            const volScalarField& alpha,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const;

        tmp<volScalarField> g0prime
        (
            const volScalarField& alpha,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const;
};


} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
