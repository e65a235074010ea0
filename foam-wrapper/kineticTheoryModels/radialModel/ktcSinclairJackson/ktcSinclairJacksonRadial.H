/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::radialModels::ktcSinclairJackson

Description
    C twin of OpenFOAM v1912's SinclairJackson radial model (ktc_radial_g0_array, KTC_RADIAL_FOAM_SINCLAIR_JACKSON).

SourceFiles
    ktcSinclairJacksonRadial.C

\*---------------------------------------------------------------------------*/

#ifndef radialModels_ktcSinclairJackson_H
#define radialModels_ktcSinclairJackson_H

#include "ktcRadialModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

class ktcSinclairJackson
:
    public ktcRadialModel
{
public:

    //- Runtime type information
    TypeName("ktcSinclairJackson");


    // Constructors

        ktcSinclairJackson(const dictionary& dict);


    //- Destructor
    virtual ~ktcSinclairJackson() = default;
};


} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
