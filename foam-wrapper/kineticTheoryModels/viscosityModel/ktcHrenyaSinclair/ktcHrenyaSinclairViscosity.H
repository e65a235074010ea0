/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::viscosityModels::ktcHrenyaSinclair

Description
    C twin of OpenFOAM v1912's HrenyaSinclair viscosity model (ktc_foam_viscosity_array, KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR).
    Reads L [m] (required, > 0) from ktcHrenyaSinclairCoeffs.

SourceFiles
    ktcHrenyaSinclairViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_ktcHrenyaSinclair_H
#define viscosityModels_ktcHrenyaSinclair_H

#include "ktcFoamViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{

class ktcHrenyaSinclair
:
    public ktcFoamViscosityModel
{
public:

    //- Runtime type information
    TypeName("ktcHrenyaSinclair");


    // Constructors

        ktcHrenyaSinclair(const dictionary& dict);


    //- Destructor
    virtual ~ktcHrenyaSinclair() = default;
};


} // End namespace viscosityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
