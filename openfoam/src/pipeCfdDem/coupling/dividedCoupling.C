/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dividedCoupling.H"
#include "processorPolyPatch.H"
#include "mathematicalConstants.H"
#include "PstreamBuffers.H"
#include "syncTools.H"
#include "readChoice.H"
#include "fvm.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"

namespace Foam
{
namespace pipeCfdDem
{
    defineTypeNameAndDebug(dividedCoupling, 0);
}
}

const Foam::word Foam::pipeCfdDem::dividedCoupling::objectName
(
    "pipeCfdDem::dividedCoupling"
);


const Foam::List<Foam::vector>& Foam::pipeCfdDem::dividedCoupling::unitParts()
{
    // 4 shells of equal volume (r^3 = 0, 1/4, 1/2, 3/4, 1), 4 polar bands of
    // equal area (cos theta = 1, 1/2, 0, -1/2, -1), 4 azimuthal quarters;
    // each part at its volume centroid:
    //   V   = (r_b^3 - r_a^3)/3 (cos t_a - cos t_b) (p_b - p_a)
    //   x V = (r_b^4 - r_a^4)/4 [(t - sin t cos t)/2] [sin p]
    //   y V = (r_b^4 - r_a^4)/4 [(t - sin t cos t)/2] [-cos p]
    //   z V = (r_b^4 - r_a^4)/4 [sin^2 t / 2] (p_b - p_a)
    static List<vector> parts;
    if (parts.empty())
    {
        using constant::mathematical::pi;
        parts.setSize(nParts);
        label parti = 0;
        for (label i = 0; i < 4; ++i)
        {
            const scalar ra = Foam::cbrt(i/4.0), rb = Foam::cbrt((i + 1)/4.0);
            for (label j = 0; j < 4; ++j)
            {
                const scalar ta = Foam::acos(1 - j/2.0), tb = Foam::acos(1 - (j + 1)/2.0);
                for (label k = 0; k < 4; ++k)
                {
                    const scalar pa = k*pi/2, pb = (k + 1)*pi/2;
                    const scalar V =
                        (pow3(rb) - pow3(ra))/3*(Foam::cos(ta) - Foam::cos(tb))*(pb - pa);
                    const scalar radial = (pow4(rb) - pow4(ra))/4;
                    auto polarSin2 = [](scalar t) { return (t - Foam::sin(t)*Foam::cos(t))/2; };
                    const scalar sinSin = polarSin2(tb) - polarSin2(ta);
                    const scalar sinCos = (sqr(Foam::sin(tb)) - sqr(Foam::sin(ta)))/2;
                    parts[parti++] = radial/V*vector
                    (
                        sinSin*(Foam::sin(pb) - Foam::sin(pa)),
                        sinSin*(Foam::cos(pa) - Foam::cos(pb)),
                        sinCos*(pb - pa)
                    );
                }
            }
        }
    }
    return parts;
}


Foam::scalar Foam::pipeCfdDem::dividedCoupling::outermostPart()
{
    static const scalar outermost = max(mag(unitParts()));
    return outermost;
}


Foam::pipeCfdDem::dividedCoupling::dividedCoupling
(
    const fvMesh& mesh,
    const dictionary& cloudProperties
)
:
    regIOobject
    (
        IOobject
        (
            objectName,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    mesh_(mesh),
    axialSpline_(false),
    smoothingLengthSqr_(0),
    modulationMeanSlip_
    (
        readModulationMeanSlip(cloudProperties.subOrEmptyDict("solution"))
    ),
    fluidForcesPerCfdStep_
    (
        readFluidForcesPerCfdStep(cloudProperties.subOrEmptyDict("solution"))
    ),
    axis_(0, 0, 1),
    solidVolume_(mesh.nCells(), 0),
    kEnergy_(mesh.nCells(), 0),
    epsEnergy_(mesh.nCells(), 0),
    remoteSolid_(mesh.boundaryMesh().size()),
    remoteUTrans_(mesh.boundaryMesh().size()),
    remoteUCoeff_(mesh.boundaryMesh().size()),
    remoteK_(mesh.boundaryMesh().size()),
    remoteEps_(mesh.boundaryMesh().size())
{
    // Two slots per processor face: the cell across it, and the cell beyond
    // that one (the spline's far share)
    forAll(mesh.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        if (isA<processorPolyPatch>(pp))
        {
            remoteSolid_[patchi].setSize(2*pp.size(), 0);
            remoteUTrans_[patchi].setSize(2*pp.size(), Zero);
            remoteUCoeff_[patchi].setSize(2*pp.size(), 0);
            remoteK_[patchi].setSize(2*pp.size(), 0);
            remoteEps_[patchi].setSize(2*pp.size(), 0);
        }
    }
    setPlanes();
    setSpread(cloudProperties);
    setSmoothing(cloudProperties);
}


void Foam::pipeCfdDem::dividedCoupling::setPlanes()
{
    const vectorField normals(mesh_.faceAreas()/mag(mesh_.faceAreas()));
    const scalarField offsets(mesh_.faceCentres() & normals);
    const labelList& owner = mesh_.faceOwner();
    const labelList& neighbour = mesh_.faceNeighbour();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const cellList& cells = mesh_.cells();

    planeStart_.setSize(cells.size() + 1);
    label slots = 0;
    forAll(cells, celli)
    {
        planeStart_[celli] = slots;
        slots += cells[celli].size();
    }
    planeStart_[cells.size()] = slots;
    planeNormals_.setSize(slots);
    planeOffsets_.setSize(slots);
    planeAcross_.setSize(slots);
    forAll(cells, celli)
    {
        label slot = planeStart_[celli];
        for (const label facei : cells[celli])
        {
            const bool own = (owner[facei] == celli);
            planeNormals_[slot] = (own ? normals[facei] : -normals[facei]);
            planeOffsets_[slot] = (own ? offsets[facei] : -offsets[facei]);
            if (mesh_.isInternalFace(facei))
            {
                planeAcross_[slot] = (own ? neighbour[facei] : owner[facei]);
            }
            else if
            (
                isA<processorPolyPatch>(patches[patches.whichPatch(facei)])
            )
            {
                planeAcross_[slot] = -1 - facei;
            }
            else
            {
                planeAcross_[slot] = outside_;
            }
            ++slot;
        }
    }
}


void Foam::pipeCfdDem::dividedCoupling::setSpread
(
    const dictionary& cloudProperties
)
{
    const dictionary& dict = cloudProperties.subOrEmptyDict("volumeSpread");
    const word method(dict.getOrDefault<word>("method", "divided"));
    if (method == "axialSpline")
    {
        axialSpline_ = true;
    }
    else if (method != "divided")
    {
        FatalIOErrorInFunction(dict)
            << "volumeSpread method " << method << " is not known; "
            << "allowed: divided (each of a particle's 64 parts in the cell "
            << "holding it), axialSpline (and shared with the axial "
            << "neighbours by the quadratic B-spline)" << exit(FatalIOError);
    }
    axis_ = dict.getOrDefault<vector>("axis", vector(0, 0, 1));
    if (mag(axis_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "volumeSpread axis " << axis_ << " has no direction"
            << exit(FatalIOError);
    }
    axis_ /= mag(axis_);

    const label nCells = mesh_.nCells();
    lowerNbr_ = identity(nCells);
    upperNbr_ = identity(nCells);
    hasAxialFaces_.setSize(nCells, false);
    axialCentre_.setSize(nCells, 0);
    axialLength_.setSize(nCells, 0);
    acrossLength_.setSize(mesh_.nBoundaryFaces(), 0);
    farCells_.setSize(mesh_.boundaryMesh().size());
    forAll(mesh_.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        if (isA<processorPolyPatch>(pp))
        {
            farCells_[patchi] = pp.faceCells();   // no far share: unused
        }
    }
    Info<< "dividedCoupling: volumeSpread " << method;
    if (!axialSpline_)
    {
        Info<< endl;
        return;
    }
    Info<< " along " << axis_ << endl;

    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelList& owner = mesh_.faceOwner();
    const labelList& neighbour = mesh_.faceNeighbour();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    // A face counts as axial when its normal is within about 2.6 degrees of
    // the axis (extruded pipe meshes have them exactly normal)
    const scalar axialCos = 0.999;
    labelList lowerFace(nCells, -1), upperFace(nCells, -1);
    forAll(mesh_.cells(), celli)
    {
        for (const label facei : mesh_.cells()[celli])
        {
            const scalar outward = (owner[facei] == celli ? 1 : -1);
            const scalar cosine = outward*(Sf[facei] & axis_)/mag(Sf[facei]);
            if (cosine > axialCos)
            {
                upperFace[celli] = facei;
            }
            else if (cosine < -axialCos)
            {
                lowerFace[celli] = facei;
            }
        }
        if (lowerFace[celli] < 0 || upperFace[celli] < 0)
        {
            continue;
        }
        hasAxialFaces_[celli] = true;
        const scalar zLow = Cf[lowerFace[celli]] & axis_;
        const scalar zHigh = Cf[upperFace[celli]] & axis_;
        axialCentre_[celli] = 0.5*(zLow + zHigh);
        axialLength_[celli] = zHigh - zLow;
        auto across = [&](const label facei) -> label
        {
            if (mesh_.isInternalFace(facei))
            {
                return owner[facei] == celli ? neighbour[facei] : owner[facei];
            }
            if (isA<processorPolyPatch>(patches[patches.whichPatch(facei)]))
            {
                return -1 - facei;
            }
            return celli;   // inlet or outlet: the share stays in the cell
        };
        lowerNbr_[celli] = across(lowerFace[celli]);
        upperNbr_[celli] = across(upperFace[celli]);
    }

    // The axial length of the cell across each processor face
    syncTools::swapBoundaryCellList(mesh_, axialLength_, acrossLength_);

    // On the receiving side: the cell beyond each processor face's cell,
    // across that cell's opposite axial face (the cell itself if there is
    // none inside this processor)
    forAll(patches, patchi)
    {
        const processorPolyPatch* pp = isA<processorPolyPatch>(patches[patchi]);
        if (!pp)
        {
            continue;
        }
        labelList& far = farCells_[patchi];
        forAll(far, i)
        {
            const label facei = pp->start() + i;
            const label celli = far[i];
            label beyond = celli;
            if (lowerFace[celli] == facei)
            {
                beyond = upperNbr_[celli];
            }
            else if (upperFace[celli] == facei)
            {
                beyond = lowerNbr_[celli];
            }
            far[i] = (beyond >= 0 ? beyond : celli);
        }
    }
}


bool Foam::pipeCfdDem::dividedCoupling::readModulationMeanSlip
(
    const dictionary& solution
)
{
    return readChoice
    (
        solution, "modulationSlip", {"instantaneous", "mean"}, "instantaneous"
    ) == "mean";
}


bool Foam::pipeCfdDem::dividedCoupling::readFluidForcesPerCfdStep
(
    const dictionary& solution
)
{
    return readChoice
    (
        solution, "fluidForces", {"perCfdStep", "perDemStep"}, "perDemStep"
    ) == "perCfdStep";
}


Foam::pipeCfdDem::dividedCoupling&
Foam::pipeCfdDem::dividedCoupling::New
(
    const fvMesh& mesh,
    const dictionary& cloudProperties
)
{
    dividedCoupling* ptr =
        mesh.thisDb().getObjectPtr<dividedCoupling>(objectName);
    if (!ptr)
    {
        ptr = new dividedCoupling(mesh, cloudProperties);
        ptr->store();
    }
    return *ptr;
}


Foam::pipeCfdDem::dividedCoupling&
Foam::pipeCfdDem::dividedCoupling::New(const fvMesh& mesh)
{
    dividedCoupling* ptr =
        mesh.thisDb().getObjectPtr<dividedCoupling>(objectName);
    if (!ptr)
    {
        FatalErrorInFunction
            << "no " << objectName << " on mesh " << mesh.name()
            << ": the application creates it from the cloud's properties "
            << "(dividedCoupling::New(mesh, cloudProperties))"
            << abort(FatalError);
    }
    return *ptr;
}


Foam::label Foam::pipeCfdDem::dividedCoupling::walk
(
    const point& x,
    const label start,
    const label fallback
) const
{
    label c = start;
    for (label step = 0; step < 50; ++step)
    {
        // The face whose plane x lies furthest beyond (outward from c)
        scalar furthest = 0;
        label exitSlot = -1;
        for (label slot = planeStart_[c]; slot < planeStart_[c + 1]; ++slot)
        {
            const scalar beyond = (x & planeNormals_[slot]) - planeOffsets_[slot];
            if (beyond > furthest)
            {
                furthest = beyond;
                exitSlot = slot;
            }
        }
        if (exitSlot < 0)
        {
            return c;
        }
        const label across = planeAcross_[exitSlot];
        if (across == outside_)
        {
            return fallback;   // beyond the wall, inlet or outlet
        }
        if (across < 0)
        {
            return across;     // -1 - face: beyond a processor face
        }
        c = across;
    }
    return fallback;   // no convergence (should not happen): keep the volume
}


bool Foam::pipeCfdDem::dividedCoupling::sphereInCell
(
    const point& x,
    const scalar r,
    const label celli
) const
{
    for (label slot = planeStart_[celli]; slot < planeStart_[celli + 1]; ++slot)
    {
        if ((x & planeNormals_[slot]) - planeOffsets_[slot] > -r)
        {
            return false;
        }
    }
    return true;
}


void Foam::pipeCfdDem::dividedCoupling::append
(
    const label at,
    const scalar w,
    DynamicList<label>& where,
    DynamicList<scalar>& weights
)
{
    const label i = where.find(at);
    if (i < 0)
    {
        where.append(at);
        weights.append(w);
    }
    else
    {
        weights[i] += w;
    }
}


void Foam::pipeCfdDem::dividedCoupling::spreadPart
(
    const point& x,
    const label at,
    const scalar w,
    DynamicList<label>& where,
    DynamicList<scalar>& weights
) const
{
    if (!axialSpline_)
    {
        append(at, w, where, weights);
        return;
    }
    // Quadratic B-spline of the offset xi (cell lengths) from the mid-plane
    // of the cell holding the part: shares of the lower, own, upper cells
    auto spline = [](const scalar xi, scalar& lower, scalar& own, scalar& upper)
    {
        const scalar s = min(max(xi, -0.5), 0.5);
        lower = 0.5*sqr(0.5 - s);
        own = 0.75 - sqr(s);
        upper = 0.5*sqr(0.5 + s);
    };
    scalar lower, own, upper;
    if (at >= 0)
    {
        if (!hasAxialFaces_[at])
        {
            append(at, w, where, weights);
            return;
        }
        spline
        (
            ((x & axis_) - axialCentre_[at])/axialLength_[at], lower, own, upper
        );
        append(lowerNbr_[at], w*lower, where, weights);
        append(at, w*own, where, weights);
        append(upperNbr_[at], w*upper, where, weights);
        return;
    }
    // Beyond processor face f of cell c: the part lies in the cell across,
    // whose axial length came from the other side; c is one of its axial
    // neighbours, and the far one is on the other processor too
    const label facei = -1 - at;
    const label celli = mesh_.faceOwner()[facei];
    const label acrossFar = -1 - mesh_.nFaces() - facei;
    const scalar length = acrossLength_[facei - mesh_.nInternalFaces()];
    const bool above = (upperNbr_[celli] == at);
    const bool below = (lowerNbr_[celli] == at);
    if (!hasAxialFaces_[celli] || length <= 0 || !(above || below))
    {
        append(at, w, where, weights);
        return;
    }
    const scalar sign = (above ? 1 : -1);
    const scalar centre =
        axialCentre_[celli] + sign*0.5*(axialLength_[celli] + length);
    spline(sign*((x & axis_) - centre)/length, lower, own, upper);
    append(celli, w*lower, where, weights);
    append(at, w*own, where, weights);
    append(acrossFar, w*upper, where, weights);
}


void Foam::pipeCfdDem::dividedCoupling::locate
(
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& where,
    DynamicList<scalar>& weights
) const
{
    where.clear();
    weights.clear();
    const scalar w = 1.0/nParts;
    // Clear of the planes by the outermost part and a margin far above the
    // rounding of the plane tests (1e-12 m against ~1e-16 m), every part's
    // walk would end where it starts
    if (sphereInCell(x, R*outermostPart() + 1e-12, celli))
    {
        for (const vector& part : unitParts())
        {
            spreadPart(x + R*part, celli, w, where, weights);
        }
        return;
    }
    label previous = celli;
    for (const vector& part : unitParts())
    {
        const point xPart(x + R*part);
        const label at = walk(xPart, previous, celli);
        spreadPart(xPart, at, w, where, weights);
        // the next part starts from this one's cell (from the particle's
        // own when this one is beyond a processor face)
        previous = (at >= 0 ? at : celli);
    }
}


template<class Type>
void Foam::pipeCfdDem::dividedCoupling::add
(
    const labelUList& where,
    const scalarUList& weights,
    const Type& amount,
    Field<Type>& cellField,
    List<Field<Type>>& remote
) const
{
    forAll(where, i)
    {
        if (where[i] >= 0)
        {
            cellField[where[i]] += weights[i]*amount;
        }
        else
        {
            // -1 - face: the cell across a processor face; -1 - nFaces -
            // face: the cell beyond that one (second half of the slots)
            label facei = -1 - where[i];
            label slot = 0;
            if (facei >= mesh_.nFaces())
            {
                facei -= mesh_.nFaces();
                slot = 1;
            }
            const polyPatch& pp =
                mesh_.boundaryMesh()[mesh_.boundaryMesh().whichPatch(facei)];
            remote[pp.index()][slot*pp.size() + facei - pp.start()] +=
                weights[i]*amount;
        }
    }
}


template<class Type>
void Foam::pipeCfdDem::dividedCoupling::exchange
(
    List<Field<Type>>& remote,
    Field<Type>& cellField
) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(patches, patchi)
    {
        const processorPolyPatch* pp = isA<processorPolyPatch>(patches[patchi]);
        if (pp)
        {
            UOPstream toNeighbour(pp->neighbProcNo(), pBufs);
            toNeighbour << remote[patchi];
        }
    }
    pBufs.finishedSends();
    forAll(patches, patchi)
    {
        const processorPolyPatch* pp = isA<processorPolyPatch>(patches[patchi]);
        if (pp)
        {
            UIPstream fromNeighbour(pp->neighbProcNo(), pBufs);
            const Field<Type> received(fromNeighbour);
            const labelUList& faceCells = pp->faceCells();
            const labelList& far = farCells_[patchi];
            forAll(faceCells, i)
            {
                cellField[faceCells[i]] += received[i];
                cellField[far[i]] += received[faceCells.size() + i];
            }
            remote[patchi] = Zero;
        }
    }
}


void Foam::pipeCfdDem::dividedCoupling::setSmoothing
(
    const dictionary& cloudProperties
)
{
    const dictionary& dict = cloudProperties.subOrEmptyDict("volumeSmoothing");
    const scalar width = dict.getOrDefault<scalar>("width", 0);
    if (!(width >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "volumeSmoothing width " << width << " is not allowed; "
            << "allowed: 0 (no smoothing) or the kernel's standard deviation "
            << "in m, > 0" << exit(FatalIOError);
    }
    smoothingLengthSqr_ = sqr(width)/2;
    if (width > 0)
    {
        Info<< "dividedCoupling: volumeSmoothing by implicit diffusion, "
            << "sigma " << width << " m" << endl;
    }
}


template<class Type>
void Foam::pipeCfdDem::dividedCoupling::smooth
(
    const word& name,
    Field<Type>& amount
) const
{
    if (smoothingLengthSqr_ <= 0)
    {
        return;
    }
    // The amount's density, zero-gradient on every patch (processor patches
    // take their own constraint type), so that the diffusion keeps the total
    GeometricField<Type, fvPatchField, volMesh> density
    (
        IOobject
        (
            name,
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensioned<Type>("zero", dimless, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
    density.primitiveFieldRef() = amount/mesh_.V().field();
    density.correctBoundaryConditions();
    const DimensionedField<Type, volMesh> unsmoothed(density.internalField());

    fvMatrix<Type> smoothingEqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1), density)
      - fvm::laplacian
        (
            dimensionedScalar("smoothingLengthSqr", dimArea, smoothingLengthSqr_),
            density
        )
     ==
        unsmoothed
    );
    smoothingEqn.solve(mesh_.solverDict("volumeSmoothing"));
    amount = density.primitiveField()*mesh_.V().field();
}


void Foam::pipeCfdDem::dividedCoupling::beginSolid()
{
    solidVolume_ = 0;
    forAll(remoteSolid_, patchi)
    {
        remoteSolid_[patchi] = 0;
    }
}


void Foam::pipeCfdDem::dividedCoupling::addSolid
(
    const labelUList& where,
    const scalarUList& weights,
    const scalar volume
)
{
    add(where, weights, volume, solidVolume_, remoteSolid_);
}


void Foam::pipeCfdDem::dividedCoupling::finishSolid()
{
    exchange(remoteSolid_, solidVolume_);
    smooth("solidFractionSmoothing", solidVolume_);
}


void Foam::pipeCfdDem::dividedCoupling::beginStep(const scalar deltaT)
{
    stepTime_ = deltaT;
    kEnergy_ = 0;
    epsEnergy_ = 0;
    forAll(remoteK_, patchi)
    {
        remoteK_[patchi] = 0;
        remoteEps_[patchi] = 0;
        remoteUTrans_[patchi] = Zero;
        remoteUCoeff_[patchi] = 0;
    }
}


void Foam::pipeCfdDem::dividedCoupling::depositSources
(
    const labelUList& where,
    const scalarUList& weights,
    const vector& dUTrans,
    const scalar dUCoeff,
    const scalar kEnergy,
    const scalar epsEnergy,
    vectorField& UTrans,
    scalarField& UCoeff
)
{
    add(where, weights, dUTrans, UTrans, remoteUTrans_);
    add(where, weights, dUCoeff, UCoeff, remoteUCoeff_);
    add(where, weights, kEnergy, kEnergy_, remoteK_);
    add(where, weights, epsEnergy, epsEnergy_, remoteEps_);
}


void Foam::pipeCfdDem::dividedCoupling::finishSources
(
    vectorField& UTrans,
    scalarField& UCoeff
)
{
    exchange(remoteUTrans_, UTrans);
    exchange(remoteUCoeff_, UCoeff);
    exchange(remoteK_, kEnergy_);
    exchange(remoteEps_, epsEnergy_);
    smooth("momentumTransferSmoothing", UTrans);
    smooth("dragCoefficientSmoothing", UCoeff);
    smooth("kSourceSmoothing", kEnergy_);
    smooth("epsilonSourceSmoothing", epsEnergy_);
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::pipeCfdDem::dividedCoupling::rate
(
    const word& name,
    const dimensionSet& dims,
    const scalarField& energy,
    const scalar rhoc
) const
{
    tmp<volScalarField::Internal> tS
    (
        new volScalarField::Internal
        (
            IOobject(name, mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar("zero", dims, 0)
        )
    );
    if (stepTime_ > 0)
    {
        tS.ref().field() = energy/(mesh_.V().field()*stepTime_*rhoc);
    }
    return tS;
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::pipeCfdDem::dividedCoupling::kSource(const scalar rhoc) const
{
    return rate("croweKSource", sqr(dimVelocity)/dimTime, kEnergy_, rhoc);
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::pipeCfdDem::dividedCoupling::epsilonSource(const scalar rhoc) const
{
    return rate("croweEpsilonSource", sqr(dimVelocity)/sqr(dimTime), epsEnergy_, rhoc);
}
