/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::granularPressureModels::ktcLun

Description
    C twin of OpenFOAM v1912's Lun granular pressure model, identical to the seed paper's eq. (4) (ktc_pressure_coeff_array, KTC_PRESSURE_LUN).

SourceFiles
    ktcLunPressure.C

\*---------------------------------------------------------------------------*/

#ifndef granularPressureModels_ktcLun_H
#define granularPressureModels_ktcLun_H

#include "ktcGranularPressureModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{

class ktcLun
:
    public ktcGranularPressureModel
{
public:

    //- Runtime type information
    TypeName("ktcLun");


    // Constructors

        ktcLun(const dictionary& dict);


    //- Destructor
    virtual ~ktcLun() = default;
};


} // End namespace granularPressureModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
