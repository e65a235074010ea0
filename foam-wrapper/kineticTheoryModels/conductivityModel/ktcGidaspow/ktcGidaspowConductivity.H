/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::conductivityModels::ktcGidaspow

Description
    C twin of OpenFOAM v1912's Gidaspow conductivity model (ktc_foam_conductivity_array, KTC_FOAM_TRANSPORT_GIDASPOW).

SourceFiles
    ktcGidaspowConductivity.C

\*---------------------------------------------------------------------------*/

#ifndef conductivityModels_ktcGidaspow_H
#define conductivityModels_ktcGidaspow_H

#include "ktcFoamConductivityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{

class ktcGidaspow
:
    public ktcFoamConductivityModel
{
public:

    //- Runtime type information
    TypeName("ktcGidaspow");


    // Constructors

        ktcGidaspow(const dictionary& dict);


    //- Destructor
    virtual ~ktcGidaspow() = default;
};


} // End namespace conductivityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
