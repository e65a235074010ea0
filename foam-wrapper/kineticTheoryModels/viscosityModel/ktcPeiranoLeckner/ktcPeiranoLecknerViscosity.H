/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::viscosityModels::ktcPeiranoLeckner

Description
    The seed paper's Peirano-Leckner particle viscosity (appendix (A2)-(A7),
    k12 = 0) as a viscosityModel of OpenFOAM's kineticTheory, from
    ktc_pl_foam_array (closures-c transport.h). See
    ktcPeiranoLecknerTransport.H for the coefficients:

    \verbatim
    viscosityModel  ktcPeiranoLeckner;
    ktcPeiranoLecknerCoeffs
    {
        relaxationTime  drag;   // drag (t12_x from the case's drag) | none
    }
    \endverbatim

SourceFiles
    ktcPeiranoLecknerViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_ktcPeiranoLeckner_H
#define viscosityModels_ktcPeiranoLeckner_H

#include "ktcTransportModel.H"
#include "ktcPeiranoLecknerTransport.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{

class ktcPeiranoLeckner
:
    public ktcFoam::viscosityModelOf<ktcFoam::PeiranoLecknerTransport>
{
public:

    //- Runtime type information
    TypeName("ktcPeiranoLeckner");


    // Constructors

        ktcPeiranoLeckner(const dictionary& dict);


    //- Destructor
    virtual ~ktcPeiranoLeckner() = default;
};


} // End namespace viscosityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
