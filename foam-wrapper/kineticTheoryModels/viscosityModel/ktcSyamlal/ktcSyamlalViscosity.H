/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::kineticTheoryModels::viscosityModels::ktcSyamlal

Description
    C twin of OpenFOAM v1912's Syamlal viscosity model (ktc_foam_viscosity_array, KTC_FOAM_TRANSPORT_SYAMLAL).

SourceFiles
    ktcSyamlalViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_ktcSyamlal_H
#define viscosityModels_ktcSyamlal_H

#include "ktcFoamViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{

class ktcSyamlal
:
    public ktcFoamViscosityModel
{
public:

    //- Runtime type information
    TypeName("ktcSyamlal");


    // Constructors

        ktcSyamlal(const dictionary& dict);


    //- Destructor
    virtual ~ktcSyamlal() = default;
};


} // End namespace viscosityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

#endif
