/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::ktcFoam::transportInputs

Description
    The arguments of OpenFOAM v1912's viscosityModel::nu and
    conductivityModel::kappa (the solids fraction, granular temperature,
    radial distribution, density, diameter and restitution coefficient),
    which every Transport of ktcTransportModel.H evaluates.

\*---------------------------------------------------------------------------*/

#ifndef ktcTransportInputs_H
#define ktcTransportInputs_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

struct transportInputs
{
    const volScalarField& alpha1;
    const volScalarField& Theta;
    const volScalarField& g0;
    const volScalarField& rho1;
    const volScalarField& da;
    const dimensionedScalar& e;
};

} // End namespace ktcFoam
} // End namespace Foam

#endif

// ************************************************************************* //
