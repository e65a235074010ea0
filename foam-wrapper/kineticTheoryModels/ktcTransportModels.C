/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Description
    The C-backed viscosity and conductivity models, selectable as
    viscosityModel and conductivityModel in OpenFOAM v1912's kineticTheory
    (ktcTransportModel.H), each name in both tables:

    - ktcGidaspow, ktcSyamlal, ktcHrenyaSinclair: C twins of OpenFOAM's
      Gidaspow, Syamlal and HrenyaSinclair models (ktc_foam_viscosity_array,
      ktc_foam_conductivity_array, KTC_FOAM_TRANSPORT_*; bit-identical
      results). ktcHrenyaSinclair reads L [m] (required, > 0) from
      ktcHrenyaSinclairCoeffs:

      \verbatim
      viscosityModel    ktcHrenyaSinclair;
      conductivityModel ktcHrenyaSinclair;
      ktcHrenyaSinclairCoeffs { L 0.027; }
      \endverbatim

    - ktcPeiranoLeckner: the seed paper's Peirano-Leckner particle viscosity
      and conductivity (appendix (A2)-(A7), k12 = 0), from ktc_pl_foam_array
      (closures-c transport.h). See ktcPeiranoLecknerTransport.H for the
      coefficients:

      \verbatim
      viscosityModel    ktcPeiranoLeckner;
      conductivityModel ktcPeiranoLeckner;
      ktcPeiranoLecknerCoeffs
      {
          relaxationTime  drag;   // drag (t12_x from the case's drag) | none
      }
      \endverbatim

\*---------------------------------------------------------------------------*/

#include "ktcTransportModel.H"
#include "ktcFoamTransport.H"
#include "ktcPeiranoLecknerTransport.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
    using ktcFoam::FoamTransportOf;
    using ktcFoam::PeiranoLecknerTransport;

    typedef FoamTransportOf<KTC_FOAM_TRANSPORT_GIDASPOW> ktcGidaspowTransport;
    typedef FoamTransportOf<KTC_FOAM_TRANSPORT_SYAMLAL> ktcSyamlalTransport;
    typedef FoamTransportOf<KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR>
        ktcHrenyaSinclairTransport;

    // viscosityModel
    makeKtcTransportModel
    (
        viscosityModel, ktcGidaspowViscosity, "ktcGidaspow",
        ktcGidaspowTransport
    );
    makeKtcTransportModel
    (
        viscosityModel, ktcSyamlalViscosity, "ktcSyamlal",
        ktcSyamlalTransport
    );
    makeKtcTransportModel
    (
        viscosityModel, ktcHrenyaSinclairViscosity, "ktcHrenyaSinclair",
        ktcHrenyaSinclairTransport
    );
    makeKtcTransportModel
    (
        viscosityModel, ktcPeiranoLecknerViscosity, "ktcPeiranoLeckner",
        PeiranoLecknerTransport
    );

    // conductivityModel
    makeKtcTransportModel
    (
        conductivityModel, ktcGidaspowConductivity, "ktcGidaspow",
        ktcGidaspowTransport
    );
    makeKtcTransportModel
    (
        conductivityModel, ktcSyamlalConductivity, "ktcSyamlal",
        ktcSyamlalTransport
    );
    makeKtcTransportModel
    (
        conductivityModel, ktcHrenyaSinclairConductivity, "ktcHrenyaSinclair",
        ktcHrenyaSinclairTransport
    );
    makeKtcTransportModel
    (
        conductivityModel, ktcPeiranoLecknerConductivity, "ktcPeiranoLeckner",
        PeiranoLecknerTransport
    );
}
}


// ************************************************************************* //
