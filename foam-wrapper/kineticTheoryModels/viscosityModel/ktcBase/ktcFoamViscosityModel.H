/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Typedef
    Foam::kineticTheoryModels::viscosityModels::ktcFoamViscosityModel

Description
    Base of the C twins of OpenFOAM v1912's viscosity models: the shared
    template of the viscosity and conductivity models (ktcTransportModel.H) over the twins'
    Transport (ktcFoamTransport.H). A twin derives from it and passes its
    typeName and its ktc_foam_transport_model to the constructor.

\*---------------------------------------------------------------------------*/

#ifndef ktcFoamViscosityModel_H
#define ktcFoamViscosityModel_H

#include "ktcTransportModel.H"
#include "ktcFoamTransport.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{

typedef ktcFoam::viscosityModelOf<ktcFoam::FoamTransport> ktcFoamViscosityModel;

} // End namespace viscosityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif

// ************************************************************************* //
