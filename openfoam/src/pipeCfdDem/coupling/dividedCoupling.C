/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "dividedCoupling.H"
#include "processorPolyPatch.H"
#include "mathematicalConstants.H"
#include "PstreamBuffers.H"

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


Foam::pipeCfdDem::dividedCoupling::dividedCoupling(const fvMesh& mesh)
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
    solidVolume_(mesh.nCells(), 0),
    kEnergy_(mesh.nCells(), 0),
    epsEnergy_(mesh.nCells(), 0),
    remoteSolid_(mesh.boundaryMesh().size()),
    remoteUTrans_(mesh.boundaryMesh().size()),
    remoteUCoeff_(mesh.boundaryMesh().size()),
    remoteK_(mesh.boundaryMesh().size()),
    remoteEps_(mesh.boundaryMesh().size())
{
    forAll(mesh.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        if (isA<processorPolyPatch>(pp))
        {
            remoteSolid_[patchi].setSize(pp.size(), 0);
            remoteUTrans_[patchi].setSize(pp.size(), Zero);
            remoteUCoeff_[patchi].setSize(pp.size(), 0);
            remoteK_[patchi].setSize(pp.size(), 0);
            remoteEps_[patchi].setSize(pp.size(), 0);
        }
    }
}


Foam::pipeCfdDem::dividedCoupling&
Foam::pipeCfdDem::dividedCoupling::New(const fvMesh& mesh)
{
    dividedCoupling* ptr =
        mesh.thisDb().getObjectPtr<dividedCoupling>(objectName);
    if (!ptr)
    {
        ptr = new dividedCoupling(mesh);
        ptr->store();
    }
    return *ptr;
}


Foam::label Foam::pipeCfdDem::dividedCoupling::walk
(
    const point& x,
    const label celli
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelList& owner = mesh_.faceOwner();
    const labelList& neighbour = mesh_.faceNeighbour();
    const cellList& cells = mesh_.cells();

    label c = celli;
    for (label step = 0; step < 50; ++step)
    {
        // The face whose plane x lies furthest beyond (outward from c)
        scalar furthest = 0;
        label exitFace = -1;
        for (const label facei : cells[c])
        {
            const scalar outward = (owner[facei] == c ? 1 : -1);
            const scalar beyond = outward*((x - Cf[facei]) & Sf[facei])/mag(Sf[facei]);
            if (beyond > furthest)
            {
                furthest = beyond;
                exitFace = facei;
            }
        }
        if (exitFace < 0)
        {
            return c;
        }
        if (mesh_.isInternalFace(exitFace))
        {
            c = (owner[exitFace] == c ? neighbour[exitFace] : owner[exitFace]);
        }
        else
        {
            const label patchi = mesh_.boundaryMesh().whichPatch(exitFace);
            if (isA<processorPolyPatch>(mesh_.boundaryMesh()[patchi]))
            {
                return -1 - exitFace;
            }
            return celli;   // beyond the wall, inlet or outlet
        }
    }
    return celli;   // no convergence (should not happen): keep the volume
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
    for (const vector& part : unitParts())
    {
        const label at = walk(x + R*part, celli);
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
            const label facei = -1 - where[i];
            const label patchi = mesh_.boundaryMesh().whichPatch(facei);
            remote[patchi][facei - mesh_.boundaryMesh()[patchi].start()] +=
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
            forAll(received, i)
            {
                cellField[faceCells[i]] += received[i];
            }
            remote[patchi] = Zero;
        }
    }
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
