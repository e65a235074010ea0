/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)

Namespace
    Foam::ktcFoam

Description
    Reading coefficients with dimensions and a checked range. A missing
    key (without default), a wrong dimension or a value outside the allowed
    interval stops with FatalIOError naming the key and the range.

\*---------------------------------------------------------------------------*/

#ifndef ktcCoeffs_H
#define ktcCoeffs_H

#include "dimensionedScalar.H"
#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ktcFoam
{

//- Allowed interval of a coefficient
struct range
{
    scalar lo;
    scalar hi;
    bool loOpen;   //- lo excluded
    bool hiOpen;   //- hi excluded

    bool contains(const scalar v) const;

    //- Text such as "(0, 1]"
    std::string str() const;
};

//- Common ranges
range openUnit();        // (0, 1)
range halfOpenUnit();    // (0, 1]
range positive();        // (0, inf)
range nonNegative();     // [0, inf)

//- Check a value read from dict under key
void checkRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const range& r
);

//- Read a dimensioned coefficient (required) and check its range
dimensionedScalar readCoeff
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& r
);

//- Read a dimensioned coefficient with a default and check its range
dimensionedScalar readCoeffOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const scalar deflt,
    const range& r
);

//- Read a switch with a default (FatalIOError on a non-bool entry)
bool readSwitch(const dictionary& dict, const word& key, const bool deflt);

//- A word entry that must be one of allowed (default deflt); any other
//  value is a FatalIOError naming the key, the value and the allowed values
word readChoice
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& allowed
);


} // End namespace ktcFoam
} // End namespace Foam

#endif
