/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::conductivityModels::ktcPeiranoLeckner

Description
    The seed paper's Peirano-Leckner particle conductivity (appendix (A2)-(A7),
    k12 = 0) as a conductivityModel of OpenFOAM's kineticTheory, from
    ktc_pl_foam_array (closures-c transport.h). See
    ktcPeiranoLecknerTransport.H for the coefficients:

    \verbatim
    conductivityModel  ktcPeiranoLeckner;
    ktcPeiranoLecknerCoeffs
    {
        relaxationTime  drag;   // drag (t12_x from the case's drag) | none
    }
    \endverbatim

SourceFiles
    ktcPeiranoLecknerConductivity.C

\*---------------------------------------------------------------------------*/

#ifndef conductivityModels_ktcPeiranoLeckner_H
#define conductivityModels_ktcPeiranoLeckner_H

#include "ktcTransportModel.H"
#include "ktcPeiranoLecknerTransport.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{

class ktcPeiranoLeckner
:
    public ktcFoam::conductivityModelOf<ktcFoam::PeiranoLecknerTransport>
{
public:

    //- Runtime type information
    TypeName("ktcPeiranoLeckner");


    // Constructors

        ktcPeiranoLeckner(const dictionary& dict);


    //- Destructor
    virtual ~ktcPeiranoLeckner() = default;
};


} // End namespace conductivityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
