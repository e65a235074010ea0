/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Description
    The C twins of OpenFOAM v1912's granular pressure models, selectable as
    granularPressureModel in its kineticTheory (ktc_pressure_coeff_array;
    bit-identical results):
        ktcLun                   Lun, the seed paper's eq. (4)   (KTC_PRESSURE_LUN)
        ktcSyamlalRogersOBrien   SyamlalRogersOBrien   (KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN)
    No coefficients.

\*---------------------------------------------------------------------------*/

#include "ktcGranularPressureModel.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{
    makeKtcGranularPressureModel(ktcLun, KTC_PRESSURE_LUN);
    makeKtcGranularPressureModel
    (
        ktcSyamlalRogersOBrien,
        KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN
    );
}
}
}


// ************************************************************************* //
