/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::radialModels::ktcRadialModel
    Foam::kineticTheoryModels::radialModels::ktcRadialModelOf

Description
    Base of the C-backed radial distribution models: g0 and g0prime come
    from ktc_radial_g0_array (closures-c radial.h) on the fields' own memory,
    for the internal field and every patch. Concrete models only choose the
    ktc_radial_model and, if they like, their own alphaMax.

    ktcRadialModelOf<model> is a model that only chooses its
    ktc_radial_model; ktcRadialModels.C makes each selectable one with

        makeKtcRadialModel(Name, model);

    (its TypeName Name and its entry in radialModel's run-time selection
    table, as OpenFOAM's makePatchTypeField does for patch fields).

SourceFiles
    ktcRadialModel.C
    ktcRadialModels.C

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


//- A radial model that only chooses its ktc_radial_model
template<ktc_radial_model Model>
class ktcRadialModelOf
:
    public ktcRadialModel
{
public:

    //- Runtime type information (each instance's own: makeKtcRadialModel)
    TypeName("ktcRadialModelOf");


    // Constructors

        ktcRadialModelOf(const dictionary& dict)
        :
            ktcRadialModel(dict, Model)
        {}


    //- Destructor
    virtual ~ktcRadialModelOf() = default;
};


} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The radial model Name of ktc_radial_model Model: type name, debug switch
//  and run-time selection (inside namespace radialModels)
#define makeKtcRadialModel(Name, Model)                                       \
    typedef ktcRadialModelOf<Model> Name;                                     \
    defineTemplateTypeNameAndDebugWithName(Name, #Name, 0);                   \
    addToRunTimeSelectionTable(radialModel, Name, dictionary)


#endif
