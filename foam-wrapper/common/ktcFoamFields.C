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
//  vectorises it, and the OR chains do not wait on each other. The bool
//  accumulation of == it replaces ran one cell at a time, about 2.6 us for
//  6000 cells, as long as the pressure kernel itself; one accumulator,
//  vectorised, 1.6 us; eight, 0.47 us.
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


// One part (internal field or one patch) with raw pointers
void evaluatePart
(
    const word& what,
    const std::function<word()>& part,
    const std::vector<const scalar*>& in,
    const std::vector<const scalar*>& uni,
    const nameFunction& names,
    const std::vector<scalar*>& out,
    const label n,
    const ktcFoam::kernel& k,
    std::vector<const double*>& pin,
    std::vector<double*>& pout,
    std::vector<double>& vuni
)
{
    if (n == 0) return;

    const std::size_t nIn = in.size();
    const std::size_t nUni = uni.size();
    const std::size_t nOut = out.size();

    pin.resize(nIn);
    pout.resize(nOut);
    vuni.resize(nUni);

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
            k(std::size_t(end - start), pin.data(), vuni.data(), pout.data(), &ibad);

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
    // Names of the inputs, only for an error message
    const nameFunction names = [&in, &uniform](wordList& nm)
    {
        for (const volScalarField* f : in) nm.append(f->name());
        for (const volScalarField* f : uniform) nm.append(f->name());
    };

    // Buffers reused by every part
    std::vector<const scalar*> pin, puni;
    std::vector<scalar*> pout;
    std::vector<const double*> bin;
    std::vector<double*> bout;
    std::vector<double> buni;
    pin.reserve(in.size());
    puni.reserve(uniform.size());
    pout.reserve(out.size());

    // Internal field
    {
        for (const volScalarField* f : in) pin.push_back(f->primitiveField().cdata());
        for (const volScalarField* f : uniform) puni.push_back(f->primitiveField().cdata());
        label n = -1;
        for (volScalarField* f : out)
        {
            pout.push_back(f->primitiveFieldRef().data());
            n = f->primitiveField().size();
        }
        evaluatePart
        (
            what, []{ return word("cell"); }, pin, puni, names, pout, n, k,
            bin, bout, buni
        );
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
        pin.clear();
        puni.clear();
        pout.clear();
        for (const volScalarField* f : in)
        {
            pin.push_back(f->boundaryField()[patchi].cdata());
        }
        for (const volScalarField* f : uniform)
        {
            puni.push_back(f->boundaryField()[patchi].cdata());
        }
        label n = 0;
        for (volScalarField* f : out)
        {
            scalarField& pf = f->boundaryFieldRef()[patchi];
            pout.push_back(pf.data());
            n = pf.size();
        }
        evaluatePart
        (
            what,
            [&out0, patchi]
            {
                return word("patch " + out0.mesh().boundary()[patchi].name() + " face");
            },
            pin, puni, names, pout, n, k, bin, bout, buni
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
    const std::size_t nIn = in.size(), nUni = uniform.size();
    const nameFunction names = [nIn, nUni](wordList& nm)
    {
        for (std::size_t i = 0; i < nIn; ++i) nm.append("in" + Foam::name(label(i)));
        for (std::size_t i = 0; i < nUni; ++i) nm.append("param" + Foam::name(label(i)));
    };

    std::vector<const scalar*> pin;
    for (const scalarField* f : in) pin.push_back(f->cdata());
    std::vector<const scalar*> puni;
    for (const scalarField* f : uniform) puni.push_back(f->cdata());
    std::vector<scalar*> pout;
    label n = 0;
    for (scalarField* f : out)
    {
        pout.push_back(f->data());
        n = f->size();
    }
    std::vector<const double*> bin;
    std::vector<double*> bout;
    std::vector<double> buni;
    evaluatePart
    (
        what, []{ return word("cell"); }, pin, puni, names, pout, n, k, bin, bout, buni
    );
}


// ************************************************************************* //
