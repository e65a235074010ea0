/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::conductivityModels::ktcFoamConductivityModel

Description
    Base of the C twins of OpenFOAM v1912's conductivity models: kappa comes
    from ktc_foam_conductivity_array (closures-c transport.h) on the fields' own
    memory. HrenyaSinclair's length L is read from <TypeName>Coeffs.

SourceFiles
    ktcFoamConductivityModel.C

\*---------------------------------------------------------------------------*/

#ifndef ktcFoamConductivityModel_H
#define ktcFoamConductivityModel_H

#include "conductivityModel.H"
#include "dimensionedScalar.H"
#include "ktc/transport.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{

class ktcFoamConductivityModel
:
    public conductivityModel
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

        ktcFoamConductivityModel
        (
            const dictionary& dict,
            const word& type,
            const ktc_foam_transport_model model
        );


    //- Destructor
    virtual ~ktcFoamConductivityModel() = default;


    // Member Functions

        tmp<volScalarField> kappa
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


} // End namespace conductivityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
