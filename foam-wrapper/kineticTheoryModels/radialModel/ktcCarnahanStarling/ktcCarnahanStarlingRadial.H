/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::radialModels::ktcCarnahanStarling

Description
    C twin of OpenFOAM v1912's CarnahanStarling radial model (ktc_radial_g0_array, KTC_RADIAL_FOAM_CARNAHAN_STARLING).

SourceFiles
    ktcCarnahanStarlingRadial.C

\*---------------------------------------------------------------------------*/

#ifndef radialModels_ktcCarnahanStarling_H
#define radialModels_ktcCarnahanStarling_H

#include "ktcRadialModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

class ktcCarnahanStarling
:
    public ktcRadialModel
{
public:

    //- Runtime type information
    TypeName("ktcCarnahanStarling");


    // Constructors

        ktcCarnahanStarling(const dictionary& dict);


    //- Destructor
    virtual ~ktcCarnahanStarling() = default;
};


} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
