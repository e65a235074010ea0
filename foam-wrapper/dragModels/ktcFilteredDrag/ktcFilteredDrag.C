/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcFilteredDrag.H"
#include "phasePair.H"
#include "wallDist.H"
#include "addToRunTimeSelectionTable.H"
#include "ktcCoeffs.H"
#include "ktcFoamFields.H"
#include "ktc/drag.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(ktcFilteredDrag, 0);
    addToRunTimeSelectionTable(dragModel, ktcFilteredDrag, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::ktcFilteredDrag::ktcFilteredDrag
(
    const dictionary& dict,
    const phasePair& pair,
    const bool registerObject
)
:
    dragModel(dict, pair, registerObject),
    base_(),
    filterSize_
    (
        ktcFoam::readCoeff
        (
            dict, "filterSize", dimLength, ktcFoam::positive()
        ).value()
    ),
    g_
    (
        ktcFoam::readCoeff
        (
            dict, "g", dimAcceleration, ktcFoam::positive()
        ).value()
    ),
    wallCorrection_(ktcFoam::readSwitch(dict, "wallCorrection", true))
{
    // the base model unregistered: this model is the pair's drag
    const dictionary& baseDict = dict.subDict("baseDrag");
    const word baseType(baseDict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(baseType);
    if (!cstrIter.found() || baseType == typeName)
    {
        FatalIOErrorInFunction(baseDict)
            << "Coefficient 'type' = " << baseType << " in dictionary "
            << baseDict.name() << " is not a homogeneous drag model"
            << " (allowed: " << dictionaryConstructorTablePtr_->sortedToc()
            << " except " << typeName << ")" << exit(FatalIOError);
    }
    base_ = cstrIter()(baseDict, pair, false);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::dragModels::ktcFilteredDrag::factor() const
{
    const phaseModel& particles = pair_.dispersed();
    const phaseModel& gas = pair_.continuous();
    const volScalarField& y = wallDist::New(particles.mesh()).y();
    const volScalarField alpha("alpha", max(particles, scalar(0)));
    const volScalarField rhoS("rhoS", particles.rho());
    const volScalarField rhoG("rhoG", gas.rho());
    const volScalarField muG("muG", gas.rho()*gas.nu());
    tmp<volScalarField> tda(particles.d());
    tmp<volScalarField> tF(ktcFoam::newField("filteredDragFactor", alpha, dimless));
    const double g = g_, Delta = filterSize_;
    const int wall = wallCorrection_ ? 1 : 0;
    ktcFoam::evaluate
    (
        typeName + "::factor",
        {&alpha, &y, &rhoS, &rhoG, &muG, &tda()},
        {&tF.ref()},
        [g, Delta, wall]
        (
            std::size_t n, const double* const* in, double* const* out,
            std::size_t* ibad
        )
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                double vt = 0;
                int st = ktc_stokes_settling_velocity
                (
                    g, in[5][i], in[2][i], in[3][i], in[4][i], &vt
                );
                const double lg = vt > 0 ? g/(vt*vt) : 0;
                if (st == KTC_OK)
                {
                    st = ktc_filtered_drag_factor
                    (
                        in[0][i], Delta*lg, in[1][i]*lg, wall, out[0] + i
                    );
                }
                if (st != KTC_OK)
                {
                    *ibad = i;
                    return st;
                }
            }
            return int(KTC_OK);
        }
    );
    return tF;
}


Foam::tmp<Foam::volScalarField>
Foam::dragModels::ktcFilteredDrag::CdRe() const
{
    return factor()*base_->CdRe();
}


// ************************************************************************* //
