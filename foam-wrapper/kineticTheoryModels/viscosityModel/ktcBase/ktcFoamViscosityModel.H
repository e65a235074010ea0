/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::viscosityModels::ktcFoamViscosityModel

Description
    Base of the C twins of OpenFOAM v1912's viscosity models: nu comes from
    ktc_foam_viscosity_array (closures-c transport.h) on the fields' own
    memory. HrenyaSinclair's length L is read from <TypeName>Coeffs.

SourceFiles
    ktcFoamViscosityModel.C

\*---------------------------------------------------------------------------*/

#ifndef ktcFoamViscosityModel_H
#define ktcFoamViscosityModel_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "ktc/transport.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{

class ktcFoamViscosityModel
:
    public viscosityModel
{
protected:

    // Protected data

        const ktc_foam_transport_model model_;

        //- Coefficients dictionary (<TypeName>Coeffs)
        dictionary coeffDict_;

        //- Length scale (HrenyaSinclair only)
        dimensionedScalar L_;


public:

    // Constructors

        ktcFoamViscosityModel
        (
            const dictionary& dict,
            const word& type,
            const ktc_foam_transport_model model
        );


    //- Destructor
    virtual ~ktcFoamViscosityModel() = default;


    // Member Functions

        tmp<volScalarField> nu
        (
            const volScalarField& alpha1,
            const volScalarField& Theta,
            const volScalarField& g0,
            const volScalarField& rho1,
            const volScalarField& da,
            const dimensionedScalar& e
        ) const;

        virtual bool read();

private:

        const word type_;
};


} // End namespace viscosityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
