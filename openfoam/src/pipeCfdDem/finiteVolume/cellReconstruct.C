/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cellReconstruct.H"

namespace Foam
{
namespace pipeCfdDem
{
    defineTypeNameAndDebug(reconstructGeometry, 0);
}
}


Foam::pipeCfdDem::reconstructGeometry::reconstructGeometry(const fvMesh& mesh)
:
    MeshObject<fvMesh, MoveableMeshObject, reconstructGeometry>(mesh),
    SfHat_
    (
        IOobject
        (
            "pipeCfdDem::reconstructGeometry::SfHat",
            mesh.pointsInstance(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false   // not registered: the mesh object owns it
        ),
        mesh.Sf()/mesh.magSf()
    )
{
    compute();
}


void Foam::pipeCfdDem::reconstructGeometry::compute()
{
    const fvMesh& mesh = this->mesh_;
    const volTensorField SS(fvc::surfaceSum(SfHat_*mesh.Sf()));
    invSS_.setSize(mesh.nCells());
    forAll(invSS_, celli)
    {
        invSS_[celli] = inv(SS[celli]);
    }
}


bool Foam::pipeCfdDem::reconstructGeometry::movePoints()
{
    SfHat_ = this->mesh_.Sf()/this->mesh_.magSf();
    compute();
    return true;
}


// ************************************************************************* //
