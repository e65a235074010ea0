/*---------------------------------------------------------------------------*\
    foam-wrapper: OpenFOAM shim over closures-c (libktc)
\*---------------------------------------------------------------------------*/

#include "ktcMeanSuperficialVelocityForce.H"
#include "fvMatrices.H"
#include "volFields.H"
#include "IFstream.H"
#include "uniformDimensionedFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(ktcMeanSuperficialVelocityForce, 0);

    addToRunTimeSelectionTable
    (
        option,
        ktcMeanSuperficialVelocityForce,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fv::ktcMeanSuperficialVelocityForce::update()
{
    if (timeIndex_ == mesh_.time().timeIndex())
    {
        return;
    }
    if (timeIndex_ == -1 && mag(g_) > 0)
    {
        // constant/g is read after the options: check at the first update
        const uniformDimensionedVectorField* gSolver =
            mesh_.findObject<uniformDimensionedVectorField>("g");
        if (gSolver && mag(gSolver->value()) > 0)
        {
            FatalIOErrorInFunction(coeffs_)
                << "g " << g_ << " given here and constant/g = "
                << gSolver->value() << " is not zero: the weight would count"
                << " twice; allowed: one of them zero" << exit(FatalIOError);
        }
    }
    timeIndex_ = mesh_.time().timeIndex();

    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>
        (
            IOobject::groupName("alpha", phaseName_)
        );
    const volVectorField& U =
        mesh_.lookupObject<volVectorField>
        (
            IOobject::groupName("U", phaseName_)
        );

    // Mixture density: sum over the listed phases of alpha rho
    scalarField rhoMix(mesh_.nCells(), Zero);
    forAll(fieldNames_, i)
    {
        const word phase(IOobject::group(fieldNames_[i]));
        rhoMix +=
            mesh_.lookupObject<volScalarField>
            (
                IOobject::groupName("alpha", phase)
            ).primitiveField()
           *mesh_.lookupObject<volScalarField>
            (
                IOobject::groupName("thermo:rho", phase)
            ).primitiveField();
    }

    const scalarField& V = mesh_.V();
    const scalar Vtot = gSum(V);
    const scalar Vs =
        gSum(alpha.primitiveField()*(flowDir_ & U.primitiveField())*V)/Vtot;
    const scalar rhoM = gSum(rhoMix*V)/Vtot;

    const scalar gain = rhoM/tau_;
    const scalar e = Vs_ - Vs;
    const scalar dt = mesh_.time().deltaTValue();

    gradPI_ += gain*e*dt/(4*tau_);
    gradP_ = gradPI_ + gain*e;

    if (!std::isfinite(gradP_))
    {
        FatalErrorInFunction
            << name_ << ": the driving gradient is not finite (Vs = " << Vs
            << ", mixture density " << rhoM << ")" << exit(FatalError);
    }

    Info<< type() << ": Vs " << Vs << " target " << Vs_
        << " gradP " << gradP_ << " gradPI " << gradPI_
        << " rhoMix " << rhoM << endl;

    writeProps();
}


void Foam::fv::ktcMeanSuperficialVelocityForce::writeProps() const
{
    if (mesh_.time().writeTime())
    {
        IOdictionary propsDict
        (
            IOobject
            (
                name_ + "Properties",
                mesh_.time().timeName(),
                "uniform",
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            )
        );
        propsDict.add("gradientIntegral", gradPI_);
        propsDict.regIOobject::write();
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::ktcMeanSuperficialVelocityForce::ktcMeanSuperficialVelocityForce
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(sourceName, modelType, dict, mesh),
    phaseName_(),
    Vs_(0),
    flowDir_(Zero),
    tau_(0),
    g_(Zero),
    gradPI_(0),
    gradP_(0),
    timeIndex_(-1)
{
    read(dict);

    // A restart continues from the stored integral part
    IFstream propsFile
    (
        mesh_.time().timePath()/"uniform"/(name_ + "Properties")
    );
    if (propsFile.good())
    {
        dictionary propsDict(dictionary::null, propsFile);
        propsDict.readEntry("gradientIntegral", gradPI_);
        Info<< "    " << name_ << ": gradient integral read from file" << nl;
    }
    gradP_ = gradPI_;
    Info<< "    " << name_ << ": initial gradient " << gradPI_ << " Pa/m"
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::ktcMeanSuperficialVelocityForce::addSup
(
    const volScalarField& alpha,
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    update();

    DimensionedField<vector, volMesh> Su
    (
        IOobject
        (
            name_ + fieldNames_[fieldi] + "Sup",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh_,
        dimensionedVector(eqn.dimensions()/dimVolume, Zero)
    );
    Su.field() =
        alpha.primitiveField()
       *(gradP_*flowDir_ + rho.primitiveField()*g_);

    eqn += Su;
}


void Foam::fv::ktcMeanSuperficialVelocityForce::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    FatalErrorInFunction
        << name_ << ": " << type() << " needs the phase-fraction form of the"
        << " momentum source (twoPhaseEulerFoam); field "
        << fieldNames_[fieldi] << exit(FatalError);
}


void Foam::fv::ktcMeanSuperficialVelocityForce::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    addSup(eqn, fieldi);
}


bool Foam::fv::ktcMeanSuperficialVelocityForce::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }

    coeffs_.readEntry("fields", fieldNames_);
    if (fieldNames_.empty())
    {
        FatalIOErrorInFunction(coeffs_)
            << "fields: empty list; give the phase velocities, e.g."
            << " (U.air U.particles)" << exit(FatalIOError);
    }
    applied_.setSize(fieldNames_.size(), false);

    phaseName_ = coeffs_.get<word>("phase");
    Vs_ = coeffs_.get<scalar>("Vs");
    tau_ = coeffs_.get<scalar>("tau");
    gradPI_ = coeffs_.getOrDefault<scalar>("gradP0", 0);
    g_ = coeffs_.getOrDefault<vector>("g", Zero);

    const vector dir(coeffs_.get<vector>("flowDir"));
    if (!(mag(dir) > SMALL))
    {
        FatalIOErrorInFunction(coeffs_)
            << "flowDir " << dir << ": must be a non-zero vector"
            << exit(FatalIOError);
    }
    flowDir_ = dir/mag(dir);

    if (!(tau_ > 0) || !std::isfinite(tau_))
    {
        FatalIOErrorInFunction(coeffs_)
            << "tau " << tau_ << ": must be in (0, inf) [s]"
            << exit(FatalIOError);
    }
    if (!std::isfinite(Vs_) || !std::isfinite(gradPI_) || !std::isfinite(mag(g_)))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Vs " << Vs_ << ", gradP0 " << gradPI_ << ", g " << g_
            << ": must be finite" << exit(FatalIOError);
    }


    return true;
}


// ************************************************************************* //
