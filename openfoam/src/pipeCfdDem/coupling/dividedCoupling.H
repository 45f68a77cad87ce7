/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::pipeCfdDem::dividedCoupling

Description
    The divided method (PHYSICS.md 6): every particle is cut into 64 parts
    of equal volume, 4 radial shells of equal volume x 4 polar bands of equal
    area x 4 azimuthal quarters, each represented by its volume centroid;
    a part belongs to the cell holding its centroid.  The resulting weights
    (1/64 per part, merged per cell) spread the particle's volume (fluid
    fraction), its momentum transfer and implicit drag coefficient (PHYSICS.md
    1) and its Crowe turbulence sources (PHYSICS.md 4).

    A part's cell is found by walking from the particle's own cell towards
    the centroid, across the face whose plane it lies furthest beyond; a part
    beyond the wall (or the inlet or outlet) goes to the particle's own cell,
    so the solid volume is kept exactly.  A part beyond a processor boundary
    is held against that boundary face and, once per step, sent to the cell
    on the other side of it: neither lost nor counted twice.

    One object per mesh, registered under objectName; dividedCoupling::New
    finds or creates it.
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_dividedCoupling_H
#define pipeCfdDem_dividedCoupling_H

#include "fvMesh.H"
#include "regIOobject.H"
#include "DynamicList.H"
#include "volFields.H"

namespace Foam
{
namespace pipeCfdDem
{

class dividedCoupling
:
    public regIOobject
{
public:

    //- Parts of a particle
    static constexpr label nParts = 64;

private:

    const fvMesh& mesh_;

    //- Per-step accumulations in this processor's cells
    scalarField solidVolume_;   //!< m^3
    scalarField kEnergy_;       //!< J, sum of 3 pi mu d f_p |u-v|^2 dt
    scalarField epsEnergy_;     //!< the S_eps integrand times dt, x V_cell

    //- Amounts held against processor-boundary faces (indexed by patch,
    //  sized for processor patches only)
    List<scalarField> remoteSolid_;
    List<vectorField> remoteUTrans_;
    List<scalarField> remoteUCoeff_;
    List<scalarField> remoteK_;
    List<scalarField> remoteEps_;

    //- Length of the CFD step the energies were accumulated over
    scalar stepTime_ = 0;

    //- The cell of point x, walking from celli; -1 - face for a point beyond
    //  a processor face; celli for a point beyond any other boundary
    label walk(const point& x, const label celli) const;

    //- A per-step accumulation as a rate per unit volume, divided by rhoc
    tmp<volScalarField::Internal> rate
    (
        const word& name,
        const dimensionSet& dims,
        const scalarField& energy,
        const scalar rhoc
    ) const;

    template<class Type>
    void add
    (
        const labelUList& where,
        const scalarUList& weights,
        const Type& amount,
        Field<Type>& cellField,
        List<Field<Type>>& remote
    ) const;

    //- Send what is held against processor faces to the cells across them
    template<class Type>
    void exchange(List<Field<Type>>& remote, Field<Type>& cellField) const;

public:

    TypeName("dividedCoupling");

    static const word objectName;

    //- The 64 part centroids of the unit sphere (volume centroids)
    static const List<vector>& unitParts();

    explicit dividedCoupling(const fvMesh& mesh);

    //- The mesh's object, created on first use
    static dividedCoupling& New(const fvMesh& mesh);

    virtual bool writeData(Ostream&) const
    {
        return true;
    }

    //- Cells (>= 0) or processor faces (-1 - face) of the parts of the
    //  sphere (centre x, radius R, in cell celli) and their weights
    void locate
    (
        const point& x,
        const scalar R,
        const label celli,
        DynamicList<label>& where,
        DynamicList<scalar>& weights
    ) const;

    //- Start a CFD step: clear the turbulence-source accumulations
    void beginStep(const scalar deltaT);

    //- A parcel's momentum transfer, its coefficient and its Crowe energies,
    //  spread by its weights (UTrans, UCoeff: the cloud's fields)
    void depositSources
    (
        const labelUList& where,
        const scalarUList& weights,
        const vector& dUTrans,
        const scalar dUCoeff,
        const scalar kEnergy,
        const scalar epsEnergy,
        vectorField& UTrans,
        scalarField& UCoeff
    );

    //- After the cloud's evolution: the sources held at processor faces to
    //  the cells across them
    void finishSources(vectorField& UTrans, scalarField& UCoeff);

    //- The solid volume per cell of the given parcels (each: weights and
    //  volume), processor boundaries included; Cloud iterates parcels with
    //  partCells(), partWeights() and updateParts()
    template<class CloudType>
    const scalarField& solidVolume(CloudType& cloud);

    //- Solid volume accumulation (solidVolume() uses these)
    void beginSolid();
    void addSolid(const labelUList& where, const scalarUList& weights, const scalar volume);
    void finishSolid();

    //- Crowe sources of the last step, kinematic (divided by rho_c):
    //  S_k/rho_c [m^2/s^3] and S_eps/rho_c [m^2/s^4]
    tmp<volScalarField::Internal> kSource(const scalar rhoc) const;
    tmp<volScalarField::Internal> epsilonSource(const scalar rhoc) const;
};


template<class CloudType>
const scalarField& dividedCoupling::solidVolume(CloudType& cloud)
{
    beginSolid();
    for (auto& p : cloud)
    {
        p.updateParts(*this);
        addSolid(p.partCells(), p.partWeights(), p.nParticle()*p.volume());
    }
    finishSolid();
    return solidVolume_;
}

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
