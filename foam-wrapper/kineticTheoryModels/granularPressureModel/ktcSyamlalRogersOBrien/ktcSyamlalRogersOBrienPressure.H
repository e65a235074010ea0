/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::granularPressureModels::ktcSyamlalRogersOBrien

Description
    C twin of OpenFOAM v1912's SyamlalRogersOBrien granular pressure model (ktc_pressure_coeff_array, KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN).

SourceFiles
    ktcSyamlalRogersOBrienPressure.C

\*---------------------------------------------------------------------------*/

#ifndef granularPressureModels_ktcSyamlalRogersOBrien_H
#define granularPressureModels_ktcSyamlalRogersOBrien_H

#include "ktcGranularPressureModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{

class ktcSyamlalRogersOBrien
:
    public ktcGranularPressureModel
{
public:

    //- Runtime type information
    TypeName("ktcSyamlalRogersOBrien");


    // Constructors

        ktcSyamlalRogersOBrien(const dictionary& dict);


    //- Destructor
    virtual ~ktcSyamlalRogersOBrien() = default;
};


} // End namespace granularPressureModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
