/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcPaperLunSavageRadial.H"
#include "ktcCoeffs.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{
    defineTypeNameAndDebug(ktcPaperLunSavage, 0);
    addToRunTimeSelectionTable(radialModel, ktcPaperLunSavage, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::radialModels::ktcPaperLunSavage::ktcPaperLunSavage
(
    const dictionary& dict
)
:
    ktcRadialModel(dict, KTC_RADIAL_LUN_SAVAGE),
    coeffDict_(dict.optionalSubDict(typeName + "Coeffs"))
{
    read();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::kineticTheoryModels::radialModels::ktcPaperLunSavage::read()
{
    coeffDict_ <<= dict_.optionalSubDict(typeName + "Coeffs");

    // Table 1 of the paper
    ktc_radial_params p;
    ktc_radial_params_default(&p);

    ownAlphaMax_ = ktcFoam::readCoeffOrDefault
    (
        coeffDict_, "alphaMax", dimless, p.eps_max, ktcFoam::openUnit()
    ).value();

    return true;
}


// ************************************************************************* //
