/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Typedef
    Foam::kineticTheoryModels::conductivityModels::ktcFoamConductivityModel

Description
    Base of the C twins of OpenFOAM v1912's conductivity models: the shared
    conductivity/conductivity template (ktcTransportModel.H) over the twins'
    Transport (ktcFoamTransport.H). A twin derives from it and passes its
    typeName and its ktc_foam_transport_model to the constructor.

\*---------------------------------------------------------------------------*/

#ifndef ktcFoamConductivityModel_H
#define ktcFoamConductivityModel_H

#include "ktcTransportModel.H"
#include "ktcFoamTransport.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{

typedef ktcFoam::conductivityModelOf<ktcFoam::FoamTransport> ktcFoamConductivityModel;

} // End namespace conductivityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif

// ************************************************************************* //
