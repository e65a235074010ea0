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

//- Names of the inputs, built only when a status has to be reported
typedef std::function<void(wordList& names)> nameFunction;

//- Most inputs and outputs of one call (each list): the pointers live on
//  the stack, so a call allocates nothing but its result fields
constexpr std::size_t maxArgs = 16;

//- The raw pointers of one part (internal field or one patch)
struct partPointers
{
    const scalar* in[maxArgs];
    scalar* out[maxArgs];
    std::size_t nIn = 0, nOut = 0;
};


//- FatalError unless every list of a call fits partPointers
void checkArgCounts(const word& what, std::size_t nIn, std::size_t nOut)
{
    if (nIn > maxArgs || nOut > maxArgs)
    {
        FatalErrorInFunction
            << what << ": " << nIn << " inputs, " << nOut << " outputs; at most "
            << maxArgs << " each" << nl
            << exit(FatalError);
    }
}


// One part (internal field or one patch) with raw pointers: one libktc call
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

    std::size_t ibad = 0;
    const int status = k(std::size_t(n), p.in, p.out, &ibad);

    if (status != KTC_OK)
    {
        const label cell = label(ibad);
        wordList nm;
        names(nm);
        scalarList values(p.nIn);
        for (std::size_t i = 0; i < p.nIn; ++i)
        {
            values[i] = p.in[i][cell];
        }
        ktcFoam::fatalStatus(status, what, part(), cell, nm, values);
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
    tmp<volScalarField> tf(newResultField(name, ref, dims));
    tf.ref() = dimensionedScalar(dims, Zero);
    return tf;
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
    std::initializer_list<volScalarField*> out,
    const kernel& k
)
{
    checkArgCounts(what, in.size(), out.size());

    // Names of the inputs, only for an error message
    const nameFunction names = [&in](wordList& nm)
    {
        for (const volScalarField* f : in) nm.append(f->name());
    };

    partPointers p;
    p.nIn = in.size();
    p.nOut = out.size();

    // Internal field
    {
        std::size_t i = 0;
        for (const volScalarField* f : in) p.in[i++] = f->primitiveField().cdata();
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
    std::initializer_list<scalarField*> out,
    const kernel& k
)
{
    checkArgCounts(what, in.size(), out.size());

    const std::size_t nIn = in.size();
    const nameFunction names = [nIn](wordList& nm)
    {
        for (std::size_t i = 0; i < nIn; ++i) nm.append("in" + Foam::name(label(i)));
    };

    partPointers p;
    p.nIn = nIn;
    p.nOut = out.size();
    std::size_t i = 0;
    for (const scalarField* f : in) p.in[i++] = f->cdata();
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
