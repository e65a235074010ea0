/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcFoam::transportModel
    Foam::ktcFoam::viscosityModelOf
    Foam::ktcFoam::conductivityModelOf

Description
    The C-backed viscosity and conductivity models of OpenFOAM v1912's
    kineticTheory differ only in the quantity they return (viscosityModel::nu,
    conductivityModel::kappa). Both are one template over a Transport, which
    holds the closure's coefficients and makes the libktc call:

        Transport(const dictionary& coeffDict, args...)   // from <TypeName>Coeffs
        void read(const dictionary& coeffDict)
        void evaluate(const word& what, alpha1, Theta, g0, rho1, da, e,
                      volScalarField* nu, volScalarField* kappa) const
                                      // fills every cell and patch face of
                                      // the non-null outputs

    transportModel<ModelBase, Transport> keeps the <TypeName>Coeffs
    dictionary (re-read by read()) and the Transport; viscosityModelOf and
    conductivityModelOf add nu and kappa. The Transports are
    ktcFoam::FoamTransport (the twins of OpenFOAM's Gidaspow, Syamlal,
    HrenyaSinclair) and ktcFoam::PeiranoLecknerTransport (the seed paper's).

\*---------------------------------------------------------------------------*/

#ifndef ktcTransportModel_H
#define ktcTransportModel_H

#include "viscosityModel.H"
#include "conductivityModel.H"
#include "ktcFoamFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

template<class ModelBase, class Transport>
class transportModel
:
    public ModelBase
{
protected:

    // Protected data

        //- The model's type name (for <TypeName>Coeffs and messages)
        const word type_;

        //- Coefficients dictionary (<TypeName>Coeffs)
        dictionary coeffDict_;

        //- The closure's coefficients and its libktc call
        Transport transport_;


    // Protected Member Functions

        //- A new field name (nu or kappa) of dimensions dims, evaluated
        tmp<volScalarField> quantity
        (
            const word& name,
            const dimensionSet& dims,
            const bool isNu,
            const volScalarField& alpha1,
            const volScalarField& Theta,
            const volScalarField& g0,
            const volScalarField& rho1,
            const volScalarField& da,
            const dimensionedScalar& e
        ) const
        {
            tmp<volScalarField> tres(newResultField(name, alpha1, dims));
            transport_.evaluate
            (
                type_ + "::" + name, alpha1, Theta, g0, rho1, da, e,
                isNu ? &tres.ref() : nullptr,
                isNu ? nullptr : &tres.ref()
            );
            return tres;
        }


public:

    // Constructors

        //- Construct from the model dictionary, the type name and the
        //  Transport's arguments after its coefficients dictionary
        template<class... Args>
        transportModel
        (
            const dictionary& dict,
            const word& type,
            const Args&... args
        )
        :
            ModelBase(dict),
            type_(type),
            coeffDict_(dict.optionalSubDict(type + "Coeffs")),
            transport_(coeffDict_, args...)
        {}


    //- Destructor
    virtual ~transportModel() = default;


    // Member Functions

        virtual bool read()
        {
            coeffDict_ <<= this->dict_.optionalSubDict(type_ + "Coeffs");
            transport_.read(coeffDict_);
            return true;
        }
};


//- A viscosityModel: nu [m2/s]
template<class Transport>
class viscosityModelOf
:
    public transportModel<kineticTheoryModels::viscosityModel, Transport>
{
public:

    using transportModel
    <
        kineticTheoryModels::viscosityModel, Transport
    >::transportModel;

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
        return this->quantity
        (
            "nu", da.dimensions()*sqrt(Theta.dimensions()), true,
            alpha1, Theta, g0, rho1, da, e
        );
    }
};


//- A conductivityModel: kappa [kg/m/s]
template<class Transport>
class conductivityModelOf
:
    public transportModel<kineticTheoryModels::conductivityModel, Transport>
{
public:

    using transportModel
    <
        kineticTheoryModels::conductivityModel, Transport
    >::transportModel;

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
        return this->quantity
        (
            "kappa", rho1.dimensions()*da.dimensions()*sqrt(Theta.dimensions()),
            false, alpha1, Theta, g0, rho1, da, e
        );
    }
};


} // End namespace ktcFoam
} // End namespace Foam

#endif

// ************************************************************************* //
