/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::conductivityModels::ktcSyamlal

Description
    C twin of OpenFOAM v1912's Syamlal conductivity model (ktc_foam_conductivity_array, KTC_FOAM_TRANSPORT_SYAMLAL).

SourceFiles
    ktcSyamlalConductivity.C

\*---------------------------------------------------------------------------*/

#ifndef conductivityModels_ktcSyamlal_H
#define conductivityModels_ktcSyamlal_H

#include "ktcFoamConductivityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{

class ktcSyamlal
:
    public ktcFoamConductivityModel
{
public:

    //- Runtime type information
    TypeName("ktcSyamlal");


    // Constructors

        ktcSyamlal(const dictionary& dict);


    //- Destructor
    virtual ~ktcSyamlal() = default;
};


} // End namespace conductivityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
