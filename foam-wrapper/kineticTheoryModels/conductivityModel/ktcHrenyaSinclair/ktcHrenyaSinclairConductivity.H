/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::conductivityModels::ktcHrenyaSinclair

Description
    C twin of OpenFOAM v1912's HrenyaSinclair conductivity model (ktc_foam_conductivity_array, KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR).
    Reads L [m] (required, > 0) from ktcHrenyaSinclairCoeffs.

SourceFiles
    ktcHrenyaSinclairConductivity.C

\*---------------------------------------------------------------------------*/

#ifndef conductivityModels_ktcHrenyaSinclair_H
#define conductivityModels_ktcHrenyaSinclair_H

#include "ktcFoamConductivityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{

class ktcHrenyaSinclair
:
    public ktcFoamConductivityModel
{
public:

    //- Runtime type information
    TypeName("ktcHrenyaSinclair");


    // Constructors

        ktcHrenyaSinclair(const dictionary& dict);


    //- Destructor
    virtual ~ktcHrenyaSinclair() = default;
};


} // End namespace conductivityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
