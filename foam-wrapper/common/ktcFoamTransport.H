/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcFoam::FoamTransport
    Foam::ktcFoam::FoamTransportOf

Description
    The Transport (ktcTransportModel.H) of the C twins of OpenFOAM v1912's
    kinetic-theory viscosity and conductivity models (Gidaspow, Syamlal,
    HrenyaSinclair): nu from ktc_foam_viscosity_array, kappa from
    ktc_foam_conductivity_array (closures-c transport.h), on the fields' own
    memory. HrenyaSinclair's length L is read from <TypeName>Coeffs.
    FoamTransportOf<model> is the Transport of one model (constructed from
    the coefficients dictionary alone, as ktcTransportModel.H expects).

SourceFiles
    ktcFoamTransport.C

\*---------------------------------------------------------------------------*/

#ifndef ktcFoamTransport_H
#define ktcFoamTransport_H

#include "volFields.H"
#include "dictionary.H"
#include "ktcTransportInputs.H"
#include "ktc/transport.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

class FoamTransport
{
    // Private data

        //- The OpenFOAM model this is the twin of
        const ktc_foam_transport_model model_;

        //- Length scale (HrenyaSinclair only)
        dimensionedScalar L_;


public:

    // Constructors

        //- Construct from the <TypeName>Coeffs dictionary and the model
        FoamTransport
        (
            const dictionary& coeffDict,
            const ktc_foam_transport_model model
        );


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


//- The FoamTransport of one OpenFOAM model
template<ktc_foam_transport_model Model>
class FoamTransportOf
:
    public FoamTransport
{
public:

    //- Construct from the <TypeName>Coeffs dictionary
    explicit FoamTransportOf(const dictionary& coeffDict)
    :
        FoamTransport(coeffDict, Model)
    {}
};


} // End namespace ktcFoam
} // End namespace Foam

#endif

// ************************************************************************* //
