/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::granularPressureModels::ktcGranularPressureModel
    Foam::kineticTheoryModels::granularPressureModels::ktcGranularPressureModelOf

Description
    Base of the C-backed granular pressure models: the coefficient in front
    of Theta and its alpha-derivative come from ktc_pressure_coeff_array
    (closures-c pressure.h) on the fields' own memory.

    ktcGranularPressureModelOf<model> is the model of one ktc_pressure_model;
    ktcGranularPressureModels.C makes each selectable one with

        makeKtcGranularPressureModel(Name, model);

    (its TypeName Name and its entry in granularPressureModel's run-time
    selection table, as OpenFOAM's makePatchTypeField does for patch fields).

SourceFiles
    ktcGranularPressureModel.C
    ktcGranularPressureModels.C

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


    // Protected Member Functions

        //- The coefficient (g0prime nullptr) or its alpha-derivative
        tmp<volScalarField> coeff
        (
            const volScalarField& alpha1,
            const volScalarField& g0,
            const volScalarField* g0prime,
            const volScalarField& rho1,
            const dimensionedScalar& e
        ) const;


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


//- The granular pressure model of one ktc_pressure_model
template<ktc_pressure_model Model>
class ktcGranularPressureModelOf
:
    public ktcGranularPressureModel
{
public:

    //- Runtime type information (each instance's own:
    //  makeKtcGranularPressureModel)
    TypeName("ktcGranularPressureModelOf");


    // Constructors

        ktcGranularPressureModelOf(const dictionary& dict)
        :
            ktcGranularPressureModel(dict, typeName, Model)
        {}


    //- Destructor
    virtual ~ktcGranularPressureModelOf() = default;
};


} // End namespace granularPressureModels
} // End namespace kineticTheoryModels
} // End namespace Foam


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The granular pressure model Name of ktc_pressure_model Model: type name,
//  debug switch and run-time selection (inside namespace
//  granularPressureModels)
#define makeKtcGranularPressureModel(Name, Model)                             \
    typedef ktcGranularPressureModelOf<Model> Name;                           \
    defineTemplateTypeNameAndDebugWithName(Name, #Name, 0);                   \
    addToRunTimeSelectionTable(granularPressureModel, Name, dictionary)


#endif
