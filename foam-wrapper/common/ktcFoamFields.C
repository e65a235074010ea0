/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcFoamFields.H"
#include "calculatedFvPatchFields.H"
#include "ktc/status.h"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// One part (internal field or one patch) with raw pointers
void evaluatePart
(
    const word& what,
    const word& part,
    const std::vector<const scalar*>& in,
    const wordList& inNames,
    const std::vector<const scalar*>& uni,
    const wordList& uniNames,
    const std::vector<scalar*>& out,
    const label n,
    const ktcFoam::kernel& k
)
{
    if (n == 0) return;

    const std::size_t nIn = in.size();
    const std::size_t nUni = uni.size();
    const std::size_t nOut = out.size();

    std::vector<const double*> pin(nIn);
    std::vector<double*> pout(nOut);
    std::vector<double> vuni(nUni);

    label start = 0;
    while (start < n)
    {
        // Run over which every "uniform" field is constant
        label end = start + 1;
        if (nUni)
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
        else
        {
            end = n;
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
            wordList names(nIn + nUni);
            scalarList values(nIn + nUni);
            for (std::size_t i = 0; i < nIn; ++i)
            {
                names[i] = inNames[i];
                values[i] = in[i][cell];
            }
            for (std::size_t u = 0; u < nUni; ++u)
            {
                names[nIn + u] = uniNames[u];
                values[nIn + u] = uni[u][cell];
            }
            ktcFoam::fatalStatus(status, what, part, cell, names, values);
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


void Foam::ktcFoam::evaluate
(
    const word& what,
    std::initializer_list<const volScalarField*> in,
    std::initializer_list<const volScalarField*> uniform,
    std::initializer_list<volScalarField*> out,
    const kernel& k
)
{
    wordList inNames;
    for (const volScalarField* f : in) inNames.append(f->name());
    wordList uniNames;
    for (const volScalarField* f : uniform) uniNames.append(f->name());

    // Internal field: the fields' own memory
    {
        std::vector<const scalar*> pin;
        for (const volScalarField* f : in) pin.push_back(f->primitiveField().cdata());
        std::vector<const scalar*> puni;
        for (const volScalarField* f : uniform) puni.push_back(f->primitiveField().cdata());
        std::vector<scalar*> pout;
        label n = -1;
        for (volScalarField* f : out)
        {
            pout.push_back(f->primitiveFieldRef().data());
            n = f->primitiveField().size();
        }
        evaluatePart(what, "cell", pin, inNames, puni, uniNames, pout, n, k);
    }

    // Non-coupled patches from the inputs' patch values; coupled patches
    // (processor, cyclic) take the neighbour cells' values afterwards, as an
    // internal face does in a serial run
    const label nPatches = (*out.begin())->boundaryField().size();
    bool anyCoupled = false;
    for (label patchi = 0; patchi < nPatches; ++patchi)
    {
        if ((*out.begin())->boundaryField()[patchi].coupled())
        {
            anyCoupled = true;
            continue;
        }

        std::vector<const scalar*> pin;
        for (const volScalarField* f : in)
        {
            pin.push_back(f->boundaryField()[patchi].cdata());
        }
        std::vector<const scalar*> puni;
        for (const volScalarField* f : uniform)
        {
            puni.push_back(f->boundaryField()[patchi].cdata());
        }
        std::vector<scalar*> pout;
        label n = 0;
        for (volScalarField* f : out)
        {
            scalarField& pf = f->boundaryFieldRef()[patchi];
            pout.push_back(pf.data());
            n = pf.size();
        }
        const word part
        (
            "patch " + (*out.begin())->mesh().boundary()[patchi].name() + " face"
        );
        evaluatePart(what, part, pin, inNames, puni, uniNames, pout, n, k);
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
    wordList inNames;
    label i = 0;
    for (auto it = in.begin(); it != in.end(); ++it, ++i)
    {
        inNames.append("in" + Foam::name(i));
    }
    wordList uniNames;
    i = 0;
    for (auto it = uniform.begin(); it != uniform.end(); ++it, ++i)
    {
        uniNames.append("param" + Foam::name(i));
    }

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
    evaluatePart(what, "cell", pin, inNames, puni, uniNames, pout, n, k);
}


// ************************************************************************* //
