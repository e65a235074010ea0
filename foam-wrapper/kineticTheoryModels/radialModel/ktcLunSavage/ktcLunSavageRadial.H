/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::radialModels::ktcLunSavage

Description
    C twin of OpenFOAM v1912's LunSavage radial model (ktc_radial_g0_array, KTC_RADIAL_FOAM_LUN_SAVAGE); uses the kinetic theory's alphaMax.

SourceFiles
    ktcLunSavageRadial.C

\*---------------------------------------------------------------------------*/

#ifndef radialModels_ktcLunSavage_H
#define radialModels_ktcLunSavage_H

#include "ktcRadialModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

class ktcLunSavage
:
    public ktcRadialModel
{
public:

    //- Runtime type information
    TypeName("ktcLunSavage");


    // Constructors

        ktcLunSavage(const dictionary& dict);


    //- Destructor
    virtual ~ktcLunSavage() = default;
};


} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
