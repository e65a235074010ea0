/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Description
    The C twins of OpenFOAM v1912's radial models, selectable as radialModel
    in its kineticTheory (ktc_radial_g0_array; bit-identical results; the
    kinetic theory's alphaMax):
        ktcCarnahanStarling   CarnahanStarling   (KTC_RADIAL_FOAM_CARNAHAN_STARLING)
        ktcLunSavage          LunSavage          (KTC_RADIAL_FOAM_LUN_SAVAGE)
        ktcSinclairJackson    SinclairJackson    (KTC_RADIAL_FOAM_SINCLAIR_JACKSON)
    No coefficients. The seed paper's own form with its own alphaMax is
    ktcPaperLunSavage (ktcPaperLunSavage/).

\*---------------------------------------------------------------------------*/

#include "ktcRadialModel.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{
    makeKtcRadialModel(ktcCarnahanStarling, KTC_RADIAL_FOAM_CARNAHAN_STARLING);
    makeKtcRadialModel(ktcLunSavage, KTC_RADIAL_FOAM_LUN_SAVAGE);
    makeKtcRadialModel(ktcSinclairJackson, KTC_RADIAL_FOAM_SINCLAIR_JACKSON);
}
}
}


// ************************************************************************* //
