/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcCoeffs.H"
#include "Switch.H"
#include "OStringStream.H"
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::ktcFoam::range::contains(const scalar v) const
{
    if (!(v == v)) return false;
    const bool okLo = loOpen ? v > lo : v >= lo;
    const bool okHi = hiOpen ? v < hi : v <= hi;
    return okLo && okHi;
}


std::string Foam::ktcFoam::range::str() const
{
    std::ostringstream os;
    os  << (loOpen ? '(' : '[') << lo << ", ";
    if (hi == std::numeric_limits<scalar>::infinity()) os << "inf";
    else os << hi;
    os  << (hiOpen ? ')' : ']');
    return os.str();
}


Foam::ktcFoam::range Foam::ktcFoam::openUnit()
{
    return range{0, 1, true, true};
}

Foam::ktcFoam::range Foam::ktcFoam::halfOpenUnit()
{
    return range{0, 1, true, false};
}

Foam::ktcFoam::range Foam::ktcFoam::positive()
{
    return range{0, std::numeric_limits<scalar>::infinity(), true, true};
}

Foam::ktcFoam::range Foam::ktcFoam::nonNegative()
{
    return range{0, std::numeric_limits<scalar>::infinity(), false, true};
}


void Foam::ktcFoam::checkRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const range& r
)
{
    if (!r.contains(value))
    {
        FatalIOErrorInFunction(dict)
            << "Coefficient '" << key << "' = " << value
            << " in dictionary " << dict.name()
            << " is outside the allowed range " << r.str().c_str()
            << exit(FatalIOError);
    }
}


Foam::dimensionedScalar Foam::ktcFoam::readCoeff
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& r
)
{
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << "Missing coefficient '" << key << "' [" << dims << "]"
            << " in dictionary " << dict.name()
            << " (allowed range " << r.str().c_str() << ")"
            << exit(FatalIOError);
    }
    dimensionedScalar v(key, dims, dict);
    checkRange(dict, key, v.value(), r);
    return v;
}


Foam::dimensionedScalar Foam::ktcFoam::readCoeffOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const scalar deflt,
    const range& r
)
{
    dimensionedScalar v(key, dims, deflt);
    v.readIfPresent(dict);
    checkRange(dict, key, v.value(), r);
    return v;
}


bool Foam::ktcFoam::readSwitch
(
    const dictionary& dict,
    const word& key,
    const bool deflt
)
{
    return dict.getOrDefault<Switch>(key, Switch(deflt));
}


Foam::word Foam::ktcFoam::readChoice
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& allowed
)
{
    const word value(dict.getOrDefault<word>(key, deflt));
    if (!allowed.found(value))
    {
        OStringStream os;
        forAll(allowed, i)
        {
            os  << (i ? " " : "") << allowed[i];
        }
        FatalIOErrorInFunction(dict)
            << "Coefficient '" << key << "' = " << value
            << " in dictionary " << dict.name()
            << " is not one of the allowed values (" << os.str().c_str() << ")"
            << exit(FatalIOError);
    }
    return value;
}


// ************************************************************************* //
