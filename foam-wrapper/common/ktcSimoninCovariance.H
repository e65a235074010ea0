/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Namespace
    Foam::ktcFoam

Description
    Simonin's gas-particle covariance with the transported k of the gas's
    ktcOneEquationKL (Simonin's model in full, riser1d's model.eddyViscosity
    kl with model.sourceForm simonin): k12 [m2/s2] and the eddy-particle
    interaction time t12_t [s] per cell from closures-c
    ktc_simonin_kl_array (energy.h), the one call both sides of the exchange
    make: ktcPeiranoLecknerKineticTheory's source beta k12 and its k12 in
    (A3), (A7), and ktcOneEquationKL's particle term beta (2k - k12). Nikuradse's
    mixing length of the wall distance over R, the k-l model's Lagrangian
    time, Csanady's correction with the mean slip (cos theta = 1, slip and
    particle velocity aligned as in fully developed upflow).

    No closure formula lives here.

SourceFiles
    ktcSimoninCovariance.C

\*---------------------------------------------------------------------------*/

#ifndef ktcSimoninCovariance_H
#define ktcSimoninCovariance_H

#include "volFields.H"
#include "phaseModel.H"
#include "ktc/energy.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

//- k12 and t12t (may be nullptr) of the particles in the gas, with the gas's
//  transported k, the particles' Theta, the drag coefficient beta, the k-l
//  parameters kp and the pipe radius R [m]; a closures-c status other than
//  KTC_OK is a FatalError naming the caller, the cell and its inputs
void simoninKlCovariance
(
    const word& caller,
    const phaseModel& particles,
    const phaseModel& gas,
    const volScalarField& k,
    const volScalarField& Theta,
    const volScalarField& beta,
    const ktc_kl_params& kp,
    const scalar R,
    volScalarField& k12,
    volScalarField* t12t
);

} // End namespace ktcFoam
} // End namespace Foam

#endif
