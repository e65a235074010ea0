/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::viscosityModels::ktcGidaspow

Description
    C twin of OpenFOAM v1912's Gidaspow viscosity model (ktc_foam_viscosity_array, KTC_FOAM_TRANSPORT_GIDASPOW).

SourceFiles
    ktcGidaspowViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_ktcGidaspow_H
#define viscosityModels_ktcGidaspow_H

#include "ktcFoamViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{

class ktcGidaspow
:
    public ktcFoamViscosityModel
{
public:

    //- Runtime type information
    TypeName("ktcGidaspow");


    // Constructors

        ktcGidaspow(const dictionary& dict);


    //- Destructor
    virtual ~ktcGidaspow() = default;
};


} // End namespace viscosityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
