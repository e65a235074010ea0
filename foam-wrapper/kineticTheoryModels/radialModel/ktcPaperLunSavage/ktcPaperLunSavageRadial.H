/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::radialModels::ktcPaperLunSavage

Description
    The seed paper's radial distribution, eq. (8) (Lun & Savage 1986),
        g0 = (1 - alpha/alphaMax)^(-2.5 alphaMax),
    from ktc_radial_g0_array (KTC_RADIAL_LUN_SAVAGE), with the paper's own
    maximum packing (Table 1: 0.645) instead of the kinetic theory's alphaMax.

    \verbatim
    radialModel         ktcPaperLunSavage;
    ktcPaperLunSavageCoeffs
    {
        alphaMax        0.645;   // optional, (0, 1), default Table 1
    }
    \endverbatim

    g0 is singular at alphaMax: a cell at or above it stops with a FatalError
    naming the cell (no clipping).

SourceFiles
    ktcPaperLunSavageRadial.C

\*---------------------------------------------------------------------------*/

#ifndef radialModels_ktcPaperLunSavage_H
#define radialModels_ktcPaperLunSavage_H

#include "ktcRadialModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

class ktcPaperLunSavage
:
    public ktcRadialModel
{
    // Private data

        dictionary coeffDict_;

public:

    //- Runtime type information
    TypeName("ktcPaperLunSavage");


    // Constructors

        ktcPaperLunSavage(const dictionary& dict);


    //- Destructor
    virtual ~ktcPaperLunSavage() = default;


    // Member Functions

        virtual bool read();
};


} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
