/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Class
    Foam::dragModels::ktcFilteredDrag

Description
    The filtered (mesoscale) drag of Igci & Sundaresan (2011, Ind. Eng. Chem.
    Res. 50, 13190) with the wall correction of Igci, Pannala, Benyahia &
    Sundaresan (2012, Ind. Eng. Chem. Res. 51, 2094), riser1d's
    model.filteredDrag igciSundaresan: the drag of a suspension whose
    clusters lie below the filter size Delta is F times the drag of a base
    (homogeneous) model,

        CdRe = F CdRe_base,   F = (1 - f h G) F_w   (closures-c
        ktc_filtered_drag_factor, drag.h),

    with Delta* = Delta g / v_t^2, the wall distance y* = y g / v_t^2 of the
    cell (wallDist; F_w = 1 with wallCorrection off) and the Stokes
    settling velocity v_t = g d^2 (rho_s - rho_g)/(18 mu)
    (ktc_stokes_settling_velocity). The swarm correction is the outer
    dictionary's; the base model's own is not used.

    \verbatim
    drag
    (
        (particles in air)
        {
            type            ktcFilteredDrag;
            swarmCorrection { type none; }
            filterSize      0.054;   // [m] > 0: Delta (riser1d model.filterSize;
                                     // its default, 2 R, the pipe diameter)
            g               9.81;    // [m/s2] > 0, |g| (periodic cases carry
                                     // gravity in an fvOption, not in constant/g)
            wallCorrection  on;      // F_w of Igci et al. (2012)
            baseDrag
            {
                type            WenYu;
                residualRe      1e-3;
                swarmCorrection { type none; }
            }
        }
    );
    \endverbatim

    No closure formula lives here.

SourceFiles
    ktcFilteredDrag.C

\*---------------------------------------------------------------------------*/

#ifndef ktcFilteredDrag_H
#define ktcFilteredDrag_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class phasePair;

namespace dragModels
{

/*---------------------------------------------------------------------------*\
                       Class ktcFilteredDrag Declaration
\*---------------------------------------------------------------------------*/

class ktcFilteredDrag
:
    public dragModel
{
    // Private data

        //- The homogeneous drag the correction multiplies
        autoPtr<dragModel> base_;

        //- Filter size Delta [m]
        scalar filterSize_;

        //- Gravity's magnitude [m/s2]
        scalar g_;

        //- Igci et al.'s (2012) wall correction
        bool wallCorrection_;


public:

    //- Runtime type information
    TypeName("ktcFilteredDrag");


    // Constructors

        ktcFilteredDrag
        (
            const dictionary& dict,
            const phasePair& pair,
            const bool registerObject
        );


    //- Destructor
    virtual ~ktcFilteredDrag() = default;


    // Member Functions

        //- The filtered drag's F [-] per cell and face (closures-c)
        tmp<volScalarField> factor() const;

        //- F times the base model's CdRe
        virtual tmp<volScalarField> CdRe() const;
};


} // End namespace dragModels
} // End namespace Foam

#endif

// ************************************************************************* //
