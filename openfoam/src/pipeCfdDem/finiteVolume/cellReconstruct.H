/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Function
    Foam::pipeCfdDem::reconstruct

Description
    The cell value of a face field, OpenFOAM's fvc::reconstruct,
        inv(sum_f n_f S_f) & sum_f n_f phi_f,   n_f = S_f/|S_f|,
    computed with its operands held apart.

    v1912's fvc::reconstruct writes the product into the storage of its
    second operand (the tmp of sum_f n_f phi_f is reused), and the dot
    product's loop declares both pointers __restrict__ (ListLoopM.H): the
    compiler may then store a cell's x component before it reads the
    operand's x for y.  In a non-orthogonal cell (off-diagonal sum_f n_f S_f)
    the result is wrong: measured on the smoke O-grid, a uniform
    1000 Pa/m gradient along x came out with -2.2e5 Pa/m along y in the
    core-to-ring cells, from libpipeCfdDem's instantiation (the same call
    in another translation unit happened to be right).  Same formula, no
    aliasing.

    The mesh's part, n_f and inv(sum_f n_f S_f), is computed once per mesh
    and kept (reconstructGeometry, a mesh object renewed when the points
    move): the solver reconstructs four times a step, and rebuilding the
    tensor sums and their inverses each time was a tenth of a water-alone
    step (perf, paper mesh).

SourceFiles
    cellReconstruct.C
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_cellReconstruct_H
#define pipeCfdDem_cellReconstruct_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"
#include "MeshObject.H"

namespace Foam
{
namespace pipeCfdDem
{

//- The mesh's part of the reconstruction: the unit face normals and, per
//  cell, inv(sum_f n_f S_f)
class reconstructGeometry
:
    public MeshObject<fvMesh, MoveableMeshObject, reconstructGeometry>
{
    surfaceVectorField SfHat_;
    tensorField invSS_;

    //- inv(sum_f n_f S_f) per cell, from SfHat_
    void compute();

public:

    TypeName("pipeCfdDem::reconstructGeometry");

    explicit reconstructGeometry(const fvMesh& mesh);

    const surfaceVectorField& SfHat() const
    {
        return SfHat_;
    }

    const tensorField& invSS() const
    {
        return invSS_;
    }

    //- The mesh moved: recompute
    virtual bool movePoints();
};

template<class Type>
tmp<GeometricField<typename outerProduct<vector, Type>::type, fvPatchField, volMesh>>
reconstruct(const GeometricField<Type, fvsPatchField, surfaceMesh>& ssf)
{
    typedef typename outerProduct<vector, Type>::type GradType;
    typedef GeometricField<GradType, fvPatchField, volMesh> resultType;

    const fvMesh& mesh = ssf.mesh();
    const reconstructGeometry& geometry = reconstructGeometry::New(mesh);
    const tensorField& invSS = geometry.invSS();
    const resultType S(fvc::surfaceSum(geometry.SfHat()*ssf));

    tmp<resultType> tresult
    (
        new resultType
        (
            IOobject
            (
                "reconstruct(" + ssf.name() + ')',
                ssf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensioned<GradType>(S.dimensions()/dimArea, Zero),
            extrapolatedCalculatedFvPatchField<GradType>::typeName
        )
    );
    resultType& result = tresult.ref();
    Field<GradType>& cells = result.primitiveFieldRef();
    forAll(cells, celli)
    {
        const GradType value(invSS[celli] & S[celli]);
        cells[celli] = value;
    }
    result.correctBoundaryConditions();
    return tresult;
}

template<class Type>
tmp<GeometricField<typename outerProduct<vector, Type>::type, fvPatchField, volMesh>>
reconstruct(const tmp<GeometricField<Type, fvsPatchField, surfaceMesh>>& tssf)
{
    auto tresult = reconstruct(tssf());
    tssf.clear();
    return tresult;
}

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
