/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcFoamFields.H"
#include "calculatedFvPatchFields.H"
#include "ktc/status.h"
#include <cstdint>
#include <cstring>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Names of the inputs, built only when a status has to be reported
typedef std::function<void(wordList& names)> nameFunction;

//- True if every x[i] has the bit pattern of x[0]: then every x[i] equals
//  x[0], so a run that passes is exact. Stricter than == only for -0.0
//  against 0.0 (split into runs, still exact) and for NaNs of one pattern
//  (passed on as the value, which libktc then rejects). Integer XOR and OR
//  with no early exit, into eight independent accumulators: the compiler
//  vectorises it, and the OR chains do not wait on each other (the bool
//  accumulation of == it replaces was not vectorised; docs/foam-wrapper.md,
//  "Current figures", has the timings).
bool allEqual(const scalar* x, const label n)
{
    constexpr label nAcc = 8;
    std::uint64_t x0;
    std::memcpy(&x0, x, sizeof x0);
    std::uint64_t acc[nAcc] = {};
    label i = 0;
    for (; i + nAcc <= n; i += nAcc)
    {
        for (label j = 0; j < nAcc; ++j)
        {
            std::uint64_t xi;
            std::memcpy(&xi, x + i + j, sizeof xi);
            acc[j] |= xi ^ x0;
        }
    }
    std::uint64_t diff = 0;
    for (; i < n; ++i)
    {
        std::uint64_t xi;
        std::memcpy(&xi, x + i, sizeof xi);
        diff |= xi ^ x0;
    }
    for (label j = 0; j < nAcc; ++j)
    {
        diff |= acc[j];
    }
    return diff == 0;
}


//- Most inputs, "uniform" fields and outputs of one call (each list): the
//  pointers live on the stack, so a call allocates nothing but its result
//  fields
constexpr std::size_t maxArgs = 16;

//- The raw pointers of one part (internal field or one patch)
struct partPointers
{
    const scalar* in[maxArgs];
    const scalar* uni[maxArgs];
    scalar* out[maxArgs];
    std::size_t nIn = 0, nUni = 0, nOut = 0;
};


//- FatalError unless every list of a call fits partPointers
void checkArgCounts(const word& what, std::size_t nIn, std::size_t nUni, std::size_t nOut)
{
    if (nIn > maxArgs || nUni > maxArgs || nOut > maxArgs)
    {
        FatalErrorInFunction
            << what << ": " << nIn << " inputs, " << nUni << " uniform fields, "
            << nOut << " outputs; at most " << maxArgs << " each" << nl
            << exit(FatalError);
    }
}


// One part (internal field or one patch) with raw pointers
void evaluatePart
(
    const word& what,
    const std::function<word()>& part,
    const partPointers& p,
    const nameFunction& names,
    const label n,
    const ktcFoam::kernel& k
)
{
    if (n == 0) return;

    const std::size_t nIn = p.nIn;
    const std::size_t nUni = p.nUni;
    const std::size_t nOut = p.nOut;
    const scalar* const* in = p.in;
    const scalar* const* uni = p.uni;
    scalar* const* out = p.out;

    const double* pin[maxArgs];
    double* pout[maxArgs];
    double vuni[maxArgs];

    // The usual case, every "uniform" field constant over the part: one call
    bool allUniform = true;
    for (std::size_t u = 0; u < nUni && allUniform; ++u)
    {
        allUniform = allEqual(uni[u], n);
    }

    label start = 0;
    while (start < n)
    {
        // Run [start, end) over which every "uniform" field is constant
        label end = start + 1;
        if (allUniform)
        {
            end = n;
        }
        else
        {
            while (end < n)
            {
                bool same = true;
                for (std::size_t u = 0; u < nUni; ++u)
                {
                    if (uni[u][end] != uni[u][start]) { same = false; break; }
                }
                if (!same) break;
                ++end;
            }
        }

        for (std::size_t i = 0; i < nIn; ++i) pin[i] = in[i] + start;
        for (std::size_t i = 0; i < nOut; ++i) pout[i] = out[i] + start;
        for (std::size_t u = 0; u < nUni; ++u) vuni[u] = uni[u][start];

        std::size_t ibad = 0;
        const int status =
            k(std::size_t(end - start), pin, vuni, pout, &ibad);

        if (status != KTC_OK)
        {
            const label cell = start + label(ibad);
            wordList nm;
            names(nm);
            scalarList values(nIn + nUni);
            for (std::size_t i = 0; i < nIn; ++i)
            {
                values[i] = in[i][cell];
            }
            for (std::size_t u = 0; u < nUni; ++u)
            {
                values[nIn + u] = uni[u][cell];
            }
            ktcFoam::fatalStatus(status, what, part(), cell, nm, values);
        }

        start = end;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::string Foam::ktcFoam::statusText(int status)
{
    return std::string(ktc_status_name(status)) + ": " + ktc_strerror(status);
}


void Foam::ktcFoam::fatalStatus
(
    int status,
    const word& what,
    const word& part,
    label index,
    const wordList& names,
    const scalarList& values
)
{
    OStringStream os;
    forAll(names, i)
    {
        os  << ' ' << names[i] << '=' << values[i];
    }

    FatalErrorInFunction
        << what << ": libktc returned " << status << " ("
        << statusText(status).c_str() << ")" << nl
        << "    at " << part << " index " << index << nl
        << "    inputs:" << os.str().c_str() << nl
        << exit(FatalError);
}


Foam::tmp<Foam::volScalarField> Foam::ktcFoam::newField
(
    const word& name,
    const volScalarField& ref,
    const dimensionSet& dims
)
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            IOobject
            (
                name,
                ref.mesh().time().timeName(),
                ref.mesh(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            ref.mesh(),
            dimensionedScalar(dims, Zero),
            calculatedFvPatchScalarField::typeName
        )
    );
}


Foam::tmp<Foam::volScalarField> Foam::ktcFoam::newResultField
(
    const word& name,
    const volScalarField& ref,
    const dimensionSet& dims
)
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            IOobject
            (
                name,
                ref.mesh().time().timeName(),
                ref.mesh(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            ref.mesh(),
            dims,
            calculatedFvPatchScalarField::typeName
        )
    );
}


void Foam::ktcFoam::evaluate
(
    const word& what,
    std::initializer_list<const volScalarField*> in,
    std::initializer_list<const volScalarField*> uniform,
    std::initializer_list<volScalarField*> out,
    const kernel& k
)
{
    checkArgCounts(what, in.size(), uniform.size(), out.size());

    // Names of the inputs, only for an error message
    const nameFunction names = [&in, &uniform](wordList& nm)
    {
        for (const volScalarField* f : in) nm.append(f->name());
        for (const volScalarField* f : uniform) nm.append(f->name());
    };

    partPointers p;
    p.nIn = in.size();
    p.nUni = uniform.size();
    p.nOut = out.size();

    // Internal field
    {
        std::size_t i = 0;
        for (const volScalarField* f : in) p.in[i++] = f->primitiveField().cdata();
        i = 0;
        for (const volScalarField* f : uniform) p.uni[i++] = f->primitiveField().cdata();
        i = 0;
        label n = -1;
        for (volScalarField* f : out)
        {
            p.out[i++] = f->primitiveFieldRef().data();
            n = f->primitiveField().size();
        }
        evaluatePart(what, []{ return word("cell"); }, p, names, n, k);
    }

    // Every non-coupled patch, with the patch values of the inputs; coupled
    // patches get their values from the internal field below
    const volScalarField& out0 = **out.begin();
    const label nPatches = out0.boundaryField().size();
    bool anyCoupled = false;
    for (label patchi = 0; patchi < nPatches; ++patchi)
    {
        if (out0.boundaryField()[patchi].coupled())
        {
            anyCoupled = true;
            continue;
        }
        std::size_t i = 0;
        for (const volScalarField* f : in)
        {
            p.in[i++] = f->boundaryField()[patchi].cdata();
        }
        i = 0;
        for (const volScalarField* f : uniform)
        {
            p.uni[i++] = f->boundaryField()[patchi].cdata();
        }
        i = 0;
        label n = 0;
        for (volScalarField* f : out)
        {
            scalarField& pf = f->boundaryFieldRef()[patchi];
            p.out[i++] = pf.data();
            n = pf.size();
        }
        evaluatePart
        (
            what,
            [&out0, patchi]
            {
                return word("patch " + out0.mesh().boundary()[patchi].name() + " face");
            },
            p, names, n, k
        );
    }

    if (anyCoupled)
    {
        for (volScalarField* f : out)
        {
            f->boundaryFieldRef().evaluate();
        }
    }
}


void Foam::ktcFoam::evaluateInternal
(
    const word& what,
    std::initializer_list<const scalarField*> in,
    std::initializer_list<const scalarField*> uniform,
    std::initializer_list<scalarField*> out,
    const kernel& k
)
{
    checkArgCounts(what, in.size(), uniform.size(), out.size());

    const std::size_t nIn = in.size(), nUni = uniform.size();
    const nameFunction names = [nIn, nUni](wordList& nm)
    {
        for (std::size_t i = 0; i < nIn; ++i) nm.append("in" + Foam::name(label(i)));
        for (std::size_t i = 0; i < nUni; ++i) nm.append("param" + Foam::name(label(i)));
    };

    partPointers p;
    p.nIn = nIn;
    p.nUni = nUni;
    p.nOut = out.size();
    std::size_t i = 0;
    for (const scalarField* f : in) p.in[i++] = f->cdata();
    i = 0;
    for (const scalarField* f : uniform) p.uni[i++] = f->cdata();
    i = 0;
    label n = 0;
    for (scalarField* f : out)
    {
        p.out[i++] = f->data();
        n = f->size();
    }
    evaluatePart(what, []{ return word("cell"); }, p, names, n, k);
}


// ************************************************************************* //
