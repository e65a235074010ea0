/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Namespace
    Foam::ktcFoam

Description
    Helpers that gather volScalarFields, hand their own memory to a libktc
    array call (internal field and then every patch), and turn a non-OK
    ktc status into a FatalError naming the model, the cell (or patch face)
    index and every input value there.

    No closure formula lives here.

    The particle density and diameter are inputs like any other field: the
    libktc array forms take them per cell (ktc_cell_props, stride 1), so a
    non-uniform density or diameter needs no special handling and every
    part (internal field, patch) is one libktc call.

SourceFiles
    ktcFoamFields.C

\*---------------------------------------------------------------------------*/

#ifndef ktcFoamFields_H
#define ktcFoamFields_H

#include "volFields.H"
#include "ktc/particle.h"
#include <functional>
#include <initializer_list>
#include <cstddef>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

//- Kernel: one libktc array call over the n entries of one part.
//  in:  pointers to the inputs (same order as the input list)
//  out: pointers to the outputs
//  Returns the ktc status; sets *ibad to the first failing index.
typedef std::function
<
    int
    (
        std::size_t n,
        const double* const* in,
        double* const* out,
        std::size_t* ibad
    )
> kernel;


//- The cell properties (ktc_cell_props) of a kernel's inputs: diameter
//  in[iD] and density in[iRho], one value per entry
inline ktc_cell_props cellProps
(
    const double* const* in,
    const std::size_t iD,
    const std::size_t iRho
)
{
    return ktc_cell_props{in[iD], in[iRho], 1};
}


//- Evaluate a kernel over the internal field and all patches
void evaluate
(
    const word& what,
    std::initializer_list<const volScalarField*> in,
    std::initializer_list<volScalarField*> out,
    const kernel& k
);


//- Internal field only (outputs are scalarFields of the mesh size)
void evaluateInternal
(
    const word& what,
    std::initializer_list<const scalarField*> in,
    std::initializer_list<scalarField*> out,
    const kernel& k
);


//- A new calculated volScalarField named name, like ref's mesh
tmp<volScalarField> newField
(
    const word& name,
    const volScalarField& ref,
    const dimensionSet& dims
);


//- As newField, but with the values left unset (no zero fill): only for a
//  field that ktcFoam::evaluate then fills completely (every cell, every
//  patch face, coupled patches evaluated)
tmp<volScalarField> newResultField
(
    const word& name,
    const volScalarField& ref,
    const dimensionSet& dims
);


//- FatalError for a non-OK status
void fatalStatus
(
    int status,
    const word& what,
    const word& part,
    label index,
    const wordList& names,
    const scalarList& values
);


//- Text of a ktc status ("KTC_EEPS: ...")
std::string statusText(int status);


} // End namespace ktcFoam
} // End namespace Foam

#endif
