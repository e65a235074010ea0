/*---------------------------------------------------------------------------*\
    foam-wrapper test: Test-ktcSubModels

Description
    Cell-by-cell comparison of every C-backed kinetic-theory sub-model
    (libktcFoamModels, closures-c) with the OpenFOAM v1912 built-in of the
    same name, on the same fields, internal field and every patch:
      - the case's own alpha.<phase> and Theta.<phase> at the latest time;
      - a synthetic sweep alpha in [0, 0.6], Theta in [1e-8, 1] m2/s2 over the
        cells (exercises the whole range, not only the case's values).
    Also checks each C-backed g0prime against a centred finite difference of
    its g0.

    Prints one line per check: "PASS <name> maxRel=..." or
    "FAIL <name> <reason>"; exits 1 if any check failed.

    With -benchmark N, times N calls of each closure both ways instead
    ("BENCH" lines), and two floors ("FLOOR" lines): a C twin's result
    field alone, and one product of two fields as a built-in expression
    makes it (tests/foam/benchmark/Allrun-benchmark reads both).

Usage
    Test-ktcSubModels -case <case> [-phase particles] [-tol 1e-13]
    Test-ktcSubModels -case <case> -benchmark N

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "radialModel.H"
#include "viscosityModel.H"
#include "conductivityModel.H"
#include "granularPressureModel.H"
#include "ktcFoamFields.H"
#include <chrono>

using namespace Foam;
using namespace Foam::kineticTheoryModels;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

label nFail = 0;

//- Largest |a - b| / max(max|a|, max|b|) over internal field and patches
scalar maxRelDiff(const volScalarField& a, const volScalarField& b)
{
    scalar maxDiff = 0, maxAbs = 0;

    auto scan = [&](const scalarField& fa, const scalarField& fb)
    {
        forAll(fa, i)
        {
            const scalar d = mag(fa[i] - fb[i]);
            if (!(d == d)) { maxDiff = GREAT; }
            maxDiff = max(maxDiff, d);
            maxAbs = max(maxAbs, max(mag(fa[i]), mag(fb[i])));
        }
    };

    scan(a.primitiveField(), b.primitiveField());
    forAll(a.boundaryField(), patchi)
    {
        scan(a.boundaryField()[patchi], b.boundaryField()[patchi]);
    }

    return maxAbs > 0 ? maxDiff/maxAbs : maxDiff;
}


void report(const word& name, const scalar rel, const scalar tol)
{
    if (rel <= tol)
    {
        Info<< "PASS " << name.c_str() << " maxRel=" << rel << endl;
    }
    else
    {
        Info<< "FAIL " << name.c_str() << " maxRel=" << rel
            << " > tol=" << tol << endl;
        ++nFail;
    }
}


dictionary modelDict(const word& key, const word& name)
{
    dictionary d;
    d.add(key, name);
    dictionary L;
    L.add("L", 5e-4);
    d.add("HrenyaSinclairCoeffs", L);
    d.add("ktcHrenyaSinclairCoeffs", L);
    return d;
}


void compareAll
(
    const word& label,
    const volScalarField& alpha,
    const volScalarField& Theta,
    const volScalarField& rho,
    const volScalarField& da,
    const dimensionedScalar& e,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax,
    const scalar tol
)
{
    const wordList radials({"CarnahanStarling", "LunSavage", "SinclairJackson"});
    const wordList transports({"Gidaspow", "Syamlal", "HrenyaSinclair"});
    const wordList pressures({"Lun", "SyamlalRogersOBrien"});

    // Reference g0 for the transport and pressure comparisons
    autoPtr<radialModel> refRadial
    (
        radialModel::New(modelDict("radialModel", "SinclairJackson"))
    );
    const volScalarField g0(refRadial->g0(alpha, alphaMinFriction, alphaMax));
    const volScalarField g0prime
    (
        refRadial->g0prime(alpha, alphaMinFriction, alphaMax)
    );

    for (const word& m : radials)
    {
        autoPtr<radialModel> a(radialModel::New(modelDict("radialModel", m)));
        autoPtr<radialModel> b
        (
            radialModel::New(modelDict("radialModel", "ktc" + m))
        );
        report
        (
            label + "/radial/" + m + "/g0",
            maxRelDiff
            (
                a->g0(alpha, alphaMinFriction, alphaMax),
                b->g0(alpha, alphaMinFriction, alphaMax)
            ),
            tol
        );
        report
        (
            label + "/radial/" + m + "/g0prime",
            maxRelDiff
            (
                a->g0prime(alpha, alphaMinFriction, alphaMax),
                b->g0prime(alpha, alphaMinFriction, alphaMax)
            ),
            tol
        );

        // Finite-difference check of the C-backed derivative, internal field,
        // away from OpenFOAM's own limiters (SinclairJackson: 1e-3 and
        // alphaMinFriction)
        {
            const scalar h = 1e-6;
            volScalarField ap(alpha + dimensionedScalar("h", dimless, h));
            volScalarField am(max(alpha - dimensionedScalar("h", dimless, h), scalar(0)));
            const volScalarField gp(b->g0(ap, alphaMinFriction, alphaMax));
            const volScalarField gm(b->g0(am, alphaMinFriction, alphaMax));
            const volScalarField gd(b->g0prime(alpha, alphaMinFriction, alphaMax));
            scalar worst = 0;
            forAll(alpha, celli)
            {
                const scalar x = alpha[celli];
                if (x < 1e-3 + 2*h) continue;
                if (x > alphaMinFriction.value() - 2*h) continue;
                const scalar fd = (gp[celli] - gm[celli])/(ap[celli] - am[celli]);
                worst = max(worst, mag(fd - gd[celli])/max(mag(gd[celli]), SMALL));
            }
            report(label + "/radial/ktc" + m + "/g0prime-vs-finiteDifference", worst, 1e-6);
        }
    }

    // The paper's Lun-Savage with the kinetic theory's alphaMax equals LunSavage
    {
        dictionary d(modelDict("radialModel", "ktcPaperLunSavage"));
        dictionary c;
        c.add("alphaMax", alphaMax.value());
        d.add("ktcPaperLunSavageCoeffs", c);
        autoPtr<radialModel> a(radialModel::New(modelDict("radialModel", "LunSavage")));
        autoPtr<radialModel> b(radialModel::New(d));
        report
        (
            label + "/radial/ktcPaperLunSavage(alphaMax=kt)/g0",
            maxRelDiff
            (
                a->g0(alpha, alphaMinFriction, alphaMax),
                b->g0(alpha, alphaMinFriction, alphaMax)
            ),
            1e-12
        );
    }

    for (const word& m : transports)
    {
        autoPtr<viscosityModel> a
        (
            viscosityModel::New(modelDict("viscosityModel", m))
        );
        autoPtr<viscosityModel> b
        (
            viscosityModel::New(modelDict("viscosityModel", "ktc" + m))
        );
        report
        (
            label + "/viscosity/" + m,
            maxRelDiff
            (
                a->nu(alpha, Theta, g0, rho, da, e),
                b->nu(alpha, Theta, g0, rho, da, e)
            ),
            tol
        );

        autoPtr<conductivityModel> c
        (
            conductivityModel::New(modelDict("conductivityModel", m))
        );
        autoPtr<conductivityModel> k
        (
            conductivityModel::New(modelDict("conductivityModel", "ktc" + m))
        );
        report
        (
            label + "/conductivity/" + m,
            maxRelDiff
            (
                c->kappa(alpha, Theta, g0, rho, da, e),
                k->kappa(alpha, Theta, g0, rho, da, e)
            ),
            tol
        );
    }

    for (const word& m : pressures)
    {
        autoPtr<granularPressureModel> a
        (
            granularPressureModel::New(modelDict("granularPressureModel", m))
        );
        autoPtr<granularPressureModel> b
        (
            granularPressureModel::New
            (
                modelDict("granularPressureModel", "ktc" + m)
            )
        );
        report
        (
            label + "/granularPressure/" + m + "/coeff",
            maxRelDiff
            (
                a->granularPressureCoeff(alpha, g0, rho, e),
                b->granularPressureCoeff(alpha, g0, rho, e)
            ),
            tol
        );
        report
        (
            label + "/granularPressure/" + m + "/coeffPrime",
            maxRelDiff
            (
                a->granularPressureCoeffPrime(alpha, g0, g0prime, rho, e),
                b->granularPressureCoeffPrime(alpha, g0, g0prime, rho, e)
            ),
            tol
        );
    }
}


//- Seconds per call of f, best of a few batches of nRep calls
template<class F>
scalar timeIt(const label nRep, F f)
{
    scalar best = GREAT;
    for (int batch = 0; batch < 3; ++batch)
    {
        const auto t0 = std::chrono::steady_clock::now();
        for (label i = 0; i < nRep; ++i)
        {
            f();
        }
        const auto t1 = std::chrono::steady_clock::now();
        best = min(best, std::chrono::duration<double>(t1 - t0).count()/nRep);
    }
    return best;
}


void benchmark
(
    const label nRep,
    const volScalarField& alpha,
    const volScalarField& Theta,
    const volScalarField& rho,
    const volScalarField& da,
    const dimensionedScalar& e,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
)
{
    const label nCells = alpha.size();
    const wordList radials({"CarnahanStarling", "LunSavage", "SinclairJackson"});
    const wordList transports({"Gidaspow", "Syamlal", "HrenyaSinclair"});
    const wordList pressures({"Lun", "SyamlalRogersOBrien"});

    autoPtr<radialModel> refRadial
    (
        radialModel::New(modelDict("radialModel", "SinclairJackson"))
    );
    const volScalarField g0(refRadial->g0(alpha, alphaMinFriction, alphaMax));
    const volScalarField g0prime(refRadial->g0prime(alpha, alphaMinFriction, alphaMax));

    Info<< nl << "BENCH columns: closure, built-in [s/call], C twin [s/call],"
        << " built-in [Mcells/s], C twin [Mcells/s], speed-up; " << nCells
        << " cells, best of 3 x " << nRep << " calls" << endl;

    auto line = [&](const word& name, scalar tb, scalar tk)
    {
        Info<< "BENCH " << name.c_str() << ' ' << tb << ' ' << tk << ' '
            << nCells/tb/1e6 << ' ' << nCells/tk/1e6 << ' ' << tb/tk << endl;
    };

    scalar sumB = 0, sumK = 0;
    for (const word& m : radials)
    {
        autoPtr<radialModel> a(radialModel::New(modelDict("radialModel", m)));
        autoPtr<radialModel> b(radialModel::New(modelDict("radialModel", "ktc" + m)));
        const scalar tb = timeIt(nRep, [&]{ a->g0(alpha, alphaMinFriction, alphaMax); });
        const scalar tk = timeIt(nRep, [&]{ b->g0(alpha, alphaMinFriction, alphaMax); });
        line("radial/" + m + "/g0", tb, tk);
        const scalar tbp = timeIt(nRep, [&]{ a->g0prime(alpha, alphaMinFriction, alphaMax); });
        const scalar tkp = timeIt(nRep, [&]{ b->g0prime(alpha, alphaMinFriction, alphaMax); });
        line("radial/" + m + "/g0prime", tbp, tkp);
        if (m == "SinclairJackson") { sumB += tb + tbp; sumK += tk + tkp; }
    }
    for (const word& m : transports)
    {
        autoPtr<viscosityModel> a(viscosityModel::New(modelDict("viscosityModel", m)));
        autoPtr<viscosityModel> b(viscosityModel::New(modelDict("viscosityModel", "ktc" + m)));
        const scalar tb = timeIt(nRep, [&]{ a->nu(alpha, Theta, g0, rho, da, e); });
        const scalar tk = timeIt(nRep, [&]{ b->nu(alpha, Theta, g0, rho, da, e); });
        line("viscosity/" + m, tb, tk);
        autoPtr<conductivityModel> c(conductivityModel::New(modelDict("conductivityModel", m)));
        autoPtr<conductivityModel> k(conductivityModel::New(modelDict("conductivityModel", "ktc" + m)));
        const scalar tbc = timeIt(nRep, [&]{ c->kappa(alpha, Theta, g0, rho, da, e); });
        const scalar tkc = timeIt(nRep, [&]{ k->kappa(alpha, Theta, g0, rho, da, e); });
        line("conductivity/" + m, tbc, tkc);
        // kineticTheory::correct calls nu twice and kappa once per step
        if (m == "Gidaspow") { sumB += 2*tb + tbc; sumK += 2*tk + tkc; }
    }
    for (const word& m : pressures)
    {
        autoPtr<granularPressureModel> a(granularPressureModel::New(modelDict("granularPressureModel", m)));
        autoPtr<granularPressureModel> b(granularPressureModel::New(modelDict("granularPressureModel", "ktc" + m)));
        const scalar tb = timeIt(nRep, [&]{ a->granularPressureCoeff(alpha, g0, rho, e); });
        const scalar tk = timeIt(nRep, [&]{ b->granularPressureCoeff(alpha, g0, rho, e); });
        line("granularPressure/" + m + "/coeff", tb, tk);
        const scalar tbp = timeIt(nRep, [&]{ a->granularPressureCoeffPrime(alpha, g0, g0prime, rho, e); });
        const scalar tkp = timeIt(nRep, [&]{ b->granularPressureCoeffPrime(alpha, g0, g0prime, rho, e); });
        line("granularPressure/" + m + "/coeffPrime", tbp, tkp);
        if (m == "Lun") { sumB += tb + tbp; sumK += tk + tkp; }
    }
    line("fluidisedBed-set-per-step(SinclairJackson,Gidaspow,Gidaspow,Lun)", sumB, sumK);

    // Floors: what every C twin pays before its arithmetic (its one result
    // field, allocated and freed), and what one operation of a built-in
    // expression pays (a product of two fields, into a new registered field)
    const scalar tField = timeIt(nRep, [&]
    {
        ktcFoam::newResultField("granularPressureCoeff", alpha, rho.dimensions());
    });
    const scalar tProduct = timeIt(nRep, [&]{ tmp<volScalarField> t(rho*alpha); });
    Info<< "FLOOR newResultField " << tField << nl
        << "FLOOR product " << tProduct << endl;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addOption("phase", "name", "dispersed phase (default particles)");
    argList::addOption("tol", "value", "relative tolerance (default 1e-13)");
    argList::addOption("benchmark", "N", "time N calls of each closure, both ways");

    #include "setRootCase.H"
    #include "createTime.H"

    instantList times = runTime.times();
    runTime.setTime(times.last(), times.size() - 1);

    #include "createMesh.H"

    const word phase(args.getOrDefault<word>("phase", "particles"));
    const scalar tol(args.getOrDefault<scalar>("tol", 1e-13));

    Info<< "Time = " << runTime.timeName() << ", phase " << phase << nl << endl;

    volScalarField alphaRead
    (
        IOobject
        (
            "alpha." + phase, runTime.timeName(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        ),
        mesh
    );
    volScalarField ThetaRead
    (
        IOobject
        (
            "Theta." + phase, runTime.timeName(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        ),
        mesh
    );

    // As kineticTheoryModel::correct: alpha = max(alpha, 0)
    const volScalarField alpha("alpha", max(alphaRead, scalar(0)));
    const volScalarField Theta("Theta", max(ThetaRead, dimensionedScalar(ThetaRead.dimensions(), Zero)));

    const volScalarField rho
    (
        IOobject("rho", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("rho", dimDensity, 2500)
    );
    const volScalarField da
    (
        IOobject("d", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("d", dimLength, 3e-4)
    );
    const dimensionedScalar e("e", dimless, 0.8);
    const dimensionedScalar alphaMinFriction("alphaMinFriction", dimless, 0.5);
    const dimensionedScalar alphaMax("alphaMax", dimless, 0.62);

    if (args.found("benchmark"))
    {
        benchmark
        (
            args.get<label>("benchmark"),
            alpha, Theta, rho, da, e, alphaMinFriction, alphaMax
        );
        return 0;
    }

    compareAll("case", alpha, Theta, rho, da, e, alphaMinFriction, alphaMax, tol);

    // Synthetic sweep over the whole range, and a non-uniform density and
    // diameter (per cell in the libktc calls, ktc_cell_props)
    {
        volScalarField alphaS("alphaSweep", alpha);
        volScalarField ThetaS("ThetaSweep", Theta);
        volScalarField rhoS("rhoSweep", rho);
        volScalarField daS("dSweep", da);
        const label n = mesh.nCells();
        forAll(alphaS, celli)
        {
            const scalar f = scalar(celli)/max(n - 1, 1);
            alphaS[celli] = 0.6*f;
            ThetaS[celli] = std::pow(10.0, -8.0 + 8.0*scalar((celli*7919) % n)/n);
            rhoS[celli] = (celli % 100 < 50) ? 2500 : 1000;
            daS[celli] = (celli % 333 < 111) ? 3e-4 : 1e-4;
        }
        compareAll
        (
            "sweep", alphaS, ThetaS, rhoS, daS, e, alphaMinFriction, alphaMax, tol
        );
    }

    Info<< nl << (nFail ? "FAILED " : "ALL PASSED ") << nFail << " failure(s)"
        << nl << endl;

    return nFail ? 1 : 0;
}


// ************************************************************************* //
