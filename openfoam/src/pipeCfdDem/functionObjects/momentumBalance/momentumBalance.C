/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "momentumBalance.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcDdt.H"
#include "fvcDiv.H"
#include "fvcSnGrad.H"
#include "cellReconstruct.H"
#include "surfaceInterpolate.H"
#include "fvMatrices.H"
#include "processorPolyPatch.H"
#include "wallPolyPatch.H"
#include "gravityMeshObject.H"
#include "incompressibleTurbulenceModel.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(momentumBalance, 0);
    addToRunTimeSelectionTable(functionObject, momentumBalance, dictionary);
}
}

namespace
{
    // The columns of the output, in order (momentumBalance.H)
    const Foam::wordList columnNames
    ({
        "pressure_N", "gravity_N", "pressureOnSolids_N", "viscous_N", "wallShear_N", "exchange_N",
        "momentumFlux_N", "unsteady_N", "residual_N", "solidsVolume_m3",
        "solidsBuoyantWeight_N", "tauWall_Pa", "alphaWall", "nutWall_m2_s",
        "kWallCell_m2_s2"
    });

    enum column
    {
        cPressure, cGravity, cPressureOnSolids, cViscous, cWallShear, cExchange, cMomentumFlux,
        cUnsteady, cResidual, cSolidsVolume, cSolidsWeight, cTauWall,
        cAlphaWall, cNutWall, cKWall, nColumns
    };

    // A face is in an axial layer when its normal is within 2.6 degrees of z
    const Foam::scalar axialNormal = 0.999;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::functionObjects::momentumBalance::faceLayer
Foam::functionObjects::momentumBalance::findLayer(const scalar zWanted) const
{
    const surfaceVectorField& Sf = mesh_.Sf();
    const surfaceScalarField& magSf = mesh_.magSf();
    const surfaceVectorField& Cf = mesh_.Cf();

    auto axial = [](const vector& s, const scalar magS)
    {
        return magS > VSMALL && mag(s.z()) > axialNormal*magS;
    };

    // The nearest axial face layer over all processors
    scalar bestDist = GREAT;
    scalar bestZ = GREAT;
    forAll(Cf, facei)
    {
        if (axial(Sf[facei], magSf[facei]))
        {
            const scalar d = mag(Cf[facei].z() - zWanted);
            if (d < bestDist)
            {
                bestDist = d;
                bestZ = Cf[facei].z();
            }
        }
    }
    forAll(mesh_.boundary(), patchi)
    {
        if (!isA<processorPolyPatch>(mesh_.boundaryMesh()[patchi]))
        {
            continue;
        }
        const vectorField& pCf = Cf.boundaryField()[patchi];
        forAll(pCf, i)
        {
            const scalar d = mag(pCf[i].z() - zWanted);
            if
            (
                axial(Sf.boundaryField()[patchi][i], magSf.boundaryField()[patchi][i])
             && d < bestDist
            )
            {
                bestDist = d;
                bestZ = pCf[i].z();
            }
        }
    }
    const scalar globalDist = returnReduce(bestDist, minOp<scalar>());
    faceLayer layer;
    layer.z = returnReduce
    (
        bestDist <= globalDist*(1 + SMALL) + VSMALL ? bestZ : GREAT,
        minOp<scalar>()
    );
    if (layer.z > 0.5*GREAT)
    {
        FatalErrorInFunction
            << "momentumBalance " << name() << ": the mesh has no axial face"
            << " layer (faces normal to z) near z = " << zWanted
            << exit(FatalError);
    }

    // Faces of that layer: their centres within a micrometre of its z
    const scalar tol = 1e-6;
    DynamicList<label> faces;
    DynamicList<scalar> signs;
    forAll(Cf, facei)
    {
        if (axial(Sf[facei], magSf[facei]) && mag(Cf[facei].z() - layer.z) < tol)
        {
            faces.append(facei);
            signs.append(sign(Sf[facei].z()));
        }
    }
    DynamicList<label> patches, patchFaces;
    DynamicList<scalar> patchSigns;
    forAll(mesh_.boundary(), patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        if (!isA<processorPolyPatch>(pp) || !refCast<const processorPolyPatch>(pp).owner())
        {
            continue;
        }
        const vectorField& pCf = Cf.boundaryField()[patchi];
        forAll(pCf, i)
        {
            const vector& s = Sf.boundaryField()[patchi][i];
            if (axial(s, Foam::mag(s)) && mag(pCf[i].z() - layer.z) < tol)
            {
                patches.append(patchi);
                patchFaces.append(i);
                patchSigns.append(sign(s.z()));
            }
        }
    }
    layer.faces.transfer(faces);
    layer.signs.transfer(signs);
    layer.patches.transfer(patches);
    layer.patchFaces.transfer(patchFaces);
    layer.patchSigns.transfer(patchSigns);
    return layer;
}


Foam::scalar Foam::functionObjects::momentumBalance::layerSum
(
    const faceLayer& layer,
    const surfaceScalarField& field
) const
{
    const surfaceScalarField& magSf = mesh_.magSf();
    scalar sum = 0;
    forAll(layer.faces, i)
    {
        const label facei = layer.faces[i];
        sum += field[facei]*magSf[facei];
    }
    forAll(layer.patchFaces, i)
    {
        const label patchi = layer.patches[i];
        const label facei = layer.patchFaces[i];
        sum += field.boundaryField()[patchi][facei]*magSf.boundaryField()[patchi][facei];
    }
    return returnReduce(sum, sumOp<scalar>());
}


void Foam::functionObjects::momentumBalance::setGeometry()
{
    low_ = findLayer(zLowWanted_);
    high_ = findLayer(zHighWanted_);
    if (high_.z <= low_.z)
    {
        FatalErrorInFunction
            << "momentumBalance " << name() << ": zHigh's face layer ("
            << high_.z << " m) is not above zLow's (" << low_.z << " m)"
            << exit(FatalError);
    }

    const volVectorField& C = mesh_.C();
    DynamicList<label> cells;
    slabVolume_ = 0;
    forAll(C, celli)
    {
        if (C[celli].z() > low_.z && C[celli].z() < high_.z)
        {
            cells.append(celli);
            slabVolume_ += mesh_.V()[celli];
        }
    }
    slabCells_.transfer(cells);
    reduce(slabVolume_, sumOp<scalar>());

    DynamicList<label> walls;
    List<labelList> wallFaces(mesh_.boundary().size());
    wallArea_ = 0;
    forAll(mesh_.boundary(), patchi)
    {
        if (!isA<wallPolyPatch>(mesh_.boundaryMesh()[patchi]))
        {
            continue;
        }
        const vectorField& pCf = mesh_.Cf().boundaryField()[patchi];
        const scalarField& pMagSf = mesh_.magSf().boundaryField()[patchi];
        DynamicList<label> faces;
        forAll(pCf, i)
        {
            if (pCf[i].z() > low_.z && pCf[i].z() < high_.z)
            {
                faces.append(i);
                wallArea_ += pMagSf[i];
            }
        }
        walls.append(patchi);
        wallFaces[patchi].transfer(faces);
    }
    wallPatches_.transfer(walls);
    wallFaces_.transfer(wallFaces);
    reduce(wallArea_, sumOp<scalar>());

    const surfaceScalarField one
    (
        IOobject("one", mesh_.time().timeName(), mesh_, IOobject::NO_READ,
                 IOobject::NO_WRITE, false),
        mesh_,
        dimensionedScalar("one", dimless, 1.0)
    );
    areaLow_ = layerSum(low_, one);
    areaHigh_ = layerSum(high_, one);
}


void Foam::functionObjects::momentumBalance::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Axial momentum balance of the carrier in the slab between two face layers (N, +z up)");
    writeHeaderValue(os, "zLow_m", low_.z);
    writeHeaderValue(os, "zHigh_m", high_.z);
    writeHeaderValue(os, "areaLow_m2", areaLow_);
    writeHeaderValue(os, "areaHigh_m2", areaHigh_);
    writeHeaderValue(os, "wallArea_m2", wallArea_);
    writeHeaderValue(os, "slabVolume_m3", slabVolume_);
    writeHeaderValue(os, "rho_kg_m3", rho_);
    writeHeaderValue(os, "rhoParticle_kg_m3", rhoParticle_);
    writeCommented(os, "Time");
    for (const word& column : columnNames)
    {
        writeTabbed(os, column);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::momentumBalance::momentumBalance
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    values_(nColumns, Zero)
{
    read(dict);
    setGeometry();
    if (Pstream::master() && writeToFile())
    {
        writeFileHeader(file());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::momentumBalance::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    phase_ = dict.get<word>("phase");
    cloud_ = dict.getOrDefault<word>("cloud", "kinematicCloud");
    rho_ = dict.get<scalar>("rho");
    rhoParticle_ = dict.get<scalar>("rhoParticle");
    zLowWanted_ = dict.get<scalar>("zLow");
    zHighWanted_ = dict.get<scalar>("zHigh");
    return true;
}


bool Foam::functionObjects::momentumBalance::execute()
{
    // Outside the solver (e.g. the postProcess utility) there is no carrier
    // turbulence model: nothing to balance
    const word turbulenceName
    (
        IOobject::groupName(turbulenceModel::propertiesName, phase_)
    );
    if (!foundObject<incompressibleTurbulenceModel>(turbulenceName))
    {
        if (!warned_)
        {
            WarningInFunction
                << type() << " " << name() << ": no " << turbulenceName
                << " in the database (not run by the solver): skipped" << endl;
            warned_ = true;
        }
        return false;
    }
    const volVectorField& U =
        lookupObject<volVectorField>(IOobject::groupName("U", phase_));
    const volScalarField& alpha =
        lookupObject<volScalarField>(IOobject::groupName("alpha", phase_));
    const volScalarField& p = lookupObject<volScalarField>("p");
    const incompressibleTurbulenceModel& turbulence =
        lookupObject<incompressibleTurbulenceModel>(turbulenceName);
    const vector g = meshObjects::gravity::New(mesh_.time()).value();
    const scalar dt = mesh_.time().deltaTValue();
    const scalarField& V = mesh_.V();

    // The convecting flux of the momentum equation (createFields.H,
    // cloudMomentumSource.H; DPMFoam registers it under the same name)
    const surfaceScalarField& alphaPhi =
        lookupObject<surfaceScalarField>(IOobject::groupName("alphaPhi", phase_));

    // Static pressure on the face layers: p_s = rho (p + g.x)
    const surfaceScalarField pStatic
    (
        rho_*(fvc::interpolate(p) + (dimensionedVector("g", dimAcceleration, g) & mesh_.Cf()))
    );
    values_[cPressure] = layerSum(low_, pStatic) - layerSum(high_, pStatic);
    values_[cGravity] = rho_*g.z()*slabVolume_;

    // The solids' part of the pressure force, with the solver's operator
    // (UcEqn.H): the water takes s grad p, s = carrierPressureShare
    scalar onSolids = 0;
    const surfaceScalarField* share =
        mesh_.findObject<surfaceScalarField>("carrierPressureShare");
    if (share)
    {
        const volVectorField solidsGradient
        (
            pipeCfdDem::reconstruct((1 - *share)*fvc::snGrad(p)*mesh_.magSf())
        );
        for (const label celli : slabCells_)
        {
            onSolids -= solidsGradient[celli].z()*V[celli];
        }
    }
    values_[cPressureOnSolids] = rho_*returnReduce(onSolids, sumOp<scalar>());

    // The solver's operators, evaluated at the step's final velocity
    volVectorField& Uref = const_cast<volVectorField&>(U);
    const volVectorField viscousPerVolume(turbulence.divDevReff(Uref) & U);
    const volVectorField convection(fvc::div(alphaPhi, U) - fvc::div(alphaPhi)*U);
    const volVectorField unsteady(fvc::ddt(alpha, U) - fvc::ddt(alpha)*U);

    const word UTransName(cloud_ + ":UTrans");
    const word UCoeffName(cloud_ + ":UCoeff");
    const volVectorField::Internal* UTrans =
        mesh_.findObject<volVectorField::Internal>(UTransName);
    const volScalarField::Internal* UCoeff =
        mesh_.findObject<volScalarField::Internal>(UCoeffName);
    const vectorField& U0 = U.oldTime().primitiveField();

    scalar viscous = 0, exchange = 0, flux = 0, ddt = 0, solids = 0;
    for (const label celli : slabCells_)
    {
        viscous -= viscousPerVolume[celli].z()*V[celli];
        flux += convection[celli].z()*V[celli];
        ddt += unsteady[celli].z()*V[celli];
        solids += (1 - alpha[celli])*V[celli];
        if (UTrans && UCoeff)
        {
            exchange +=
                ((*UTrans)[celli].z() + (*UCoeff)[celli]*(U0[celli].z() - U[celli].z()))/dt;
        }
    }
    values_[cViscous] = rho_*returnReduce(viscous, sumOp<scalar>());
    values_[cMomentumFlux] = rho_*returnReduce(flux, sumOp<scalar>());
    values_[cUnsteady] = rho_*returnReduce(ddt, sumOp<scalar>());
    values_[cExchange] = returnReduce(exchange, sumOp<scalar>());
    values_[cSolidsVolume] = returnReduce(solids, sumOp<scalar>());
    values_[cSolidsWeight] = (rhoParticle_ - rho_)*g.z()*values_[cSolidsVolume];

    // The wall's traction on the water: -Sf.R with R = devReff (alpha-weighted)
    const volSymmTensorField R(turbulence.devReff());
    const volScalarField nut(turbulence.nut());
    const volScalarField k(turbulence.k());
    scalar wall = 0, alphaWall = 0, nutWall = 0, kWall = 0;
    for (const label patchi : wallPatches_)
    {
        const vectorField& Sf = mesh_.Sf().boundaryField()[patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        const symmTensorField& Rp = R.boundaryField()[patchi];
        const labelUList& faceCells = mesh_.boundary()[patchi].faceCells();
        for (const label i : wallFaces_[patchi])
        {
            wall -= (Sf[i] & Rp[i]).z();
            alphaWall += alpha.boundaryField()[patchi][i]*magSf[i];
            nutWall += nut.boundaryField()[patchi][i]*magSf[i];
            kWall += k[faceCells[i]]*magSf[i];
        }
    }
    values_[cWallShear] = rho_*returnReduce(wall, sumOp<scalar>());
    values_[cTauWall] = -values_[cWallShear]/wallArea_;
    values_[cAlphaWall] = returnReduce(alphaWall, sumOp<scalar>())/wallArea_;
    values_[cNutWall] = returnReduce(nutWall, sumOp<scalar>())/wallArea_;
    values_[cKWall] = returnReduce(kWall, sumOp<scalar>())/wallArea_;

    values_[cResidual] =
        values_[cPressure] + values_[cGravity] - values_[cPressureOnSolids]
      + values_[cViscous]
      + values_[cExchange] - values_[cMomentumFlux] - values_[cUnsteady];

    computed_ = true;
    return true;
}


bool Foam::functionObjects::momentumBalance::write()
{
    if (!computed_ || !Pstream::master() || !writeToFile())
    {
        return true;
    }
    writeCurrentTime(file());
    for (const scalar value : values_)
    {
        file() << tab << value;
    }
    file() << endl;
    return true;
}


// ************************************************************************* //
