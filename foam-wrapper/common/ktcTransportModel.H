/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::ktcTransportModel

Description
    The C-backed viscosity and conductivity models of OpenFOAM v1912's
    kineticTheory differ only in the quantity they return (viscosityModel::nu,
    conductivityModel::kappa). Both are one class template over the
    sub-model family ModelBase (viscosityModel or conductivityModel) and a
    Transport, which holds the closure's coefficients and makes the libktc
    call:

        Transport(const dictionary& coeffDict)   // from <TypeName>Coeffs
        void read(const dictionary& coeffDict)
        void evaluate(const word& what, const transportInputs& args,
                      volScalarField* nu, volScalarField* kappa) const
                                      // fills every cell and patch face of
                                      // the non-null outputs

    The template keeps the <TypeName>Coeffs dictionary (re-read by read())
    and the Transport, and defines both nu and kappa: an instance over
    viscosityModel overrides viscosityModel::nu, one over conductivityModel
    conductivityModel::kappa (the other function is not virtual there and is
    never instantiated). A selectable model is one instance, made in
    ktcTransportModels.C by

        makeKtcTransportModel(ModelBase, CppName, "TypeName", Transport);

    which names it, gives it its debug switch and adds it to ModelBase's
    run-time selection table, as OpenFOAM's makePatchTypeField does for
    patch fields. The Transports are ktcFoam::FoamTransportOf<model> (the
    twins of OpenFOAM's Gidaspow, Syamlal, HrenyaSinclair) and
    ktcFoam::PeiranoLecknerTransport (the seed paper's).

SourceFiles
    ktcTransportModels.C

\*---------------------------------------------------------------------------*/

#ifndef ktcTransportModel_H
#define ktcTransportModel_H

#include "viscosityModel.H"
#include "conductivityModel.H"
#include "ktcFoamFields.H"
#include "ktcTransportInputs.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{

template<class ModelBase, class Transport>
class ktcTransportModel
:
    public ModelBase
{
    // Private data

        //- Coefficients dictionary (<TypeName>Coeffs)
        dictionary coeffDict_;

        //- The closure's coefficients and its libktc call
        Transport transport_;


    // Private Member Functions

        //- A new field name (nu or kappa) of dimensions dims, evaluated
        tmp<volScalarField> quantity
        (
            const word& name,
            const dimensionSet& dims,
            const bool isNu,
            const ktcFoam::transportInputs& args
        ) const
        {
            tmp<volScalarField> tres
            (
                ktcFoam::newResultField(name, args.alpha1, dims)
            );
            transport_.evaluate
            (
                typeName + "::" + name, args,
                isNu ? &tres.ref() : nullptr,
                isNu ? nullptr : &tres.ref()
            );
            return tres;
        }


public:

    //- Runtime type information (each instance's own:
    //  makeKtcTransportModel)
    TypeName("ktcTransportModel");


    // Constructors

        //- Construct from the model dictionary
        ktcTransportModel(const dictionary& dict)
        :
            ModelBase(dict),
            coeffDict_(dict.optionalSubDict(typeName + "Coeffs")),
            transport_(coeffDict_)
        {}


    //- Destructor
    virtual ~ktcTransportModel() = default;


    // Member Functions

        virtual bool read()
        {
            coeffDict_ <<= this->dict_.optionalSubDict(typeName + "Coeffs");
            transport_.read(coeffDict_);
            return true;
        }

        //- viscosityModel::nu [m2/s]
        tmp<volScalarField> nu
        (
            const volScalarField& alpha1,
            const volScalarField& Theta,
            const volScalarField& g0,
            const volScalarField& rho1,
            const volScalarField& da,
            const dimensionedScalar& e
        ) const
        {
            return quantity
            (
                "nu", da.dimensions()*sqrt(Theta.dimensions()), true,
                {alpha1, Theta, g0, rho1, da, e}
            );
        }

        //- conductivityModel::kappa [kg/m/s]
        tmp<volScalarField> kappa
        (
            const volScalarField& alpha1,
            const volScalarField& Theta,
            const volScalarField& g0,
            const volScalarField& rho1,
            const volScalarField& da,
            const dimensionedScalar& e
        ) const
        {
            return quantity
            (
                "kappa",
                rho1.dimensions()*da.dimensions()*sqrt(Theta.dimensions()),
                false, {alpha1, Theta, g0, rho1, da, e}
            );
        }
};


} // End namespace kineticTheoryModels
} // End namespace Foam


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The ModelBase model CppName over Transport, selected as Name: type name,
//  debug switch and run-time selection (inside namespace kineticTheoryModels)
#define makeKtcTransportModel(ModelBase, CppName, Name, Transport)            \
    typedef ktcTransportModel<ModelBase, Transport> CppName;                  \
    defineTemplateTypeNameAndDebugWithName(CppName, Name, 0);                 \
    addToRunTimeSelectionTable(ModelBase, CppName, dictionary)


#endif

// ************************************************************************* //
