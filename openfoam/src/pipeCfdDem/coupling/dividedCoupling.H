/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::pipeCfdDem::dividedCoupling

Description
    The divided method (docs/models.md, The fluid fraction): every particle is cut into 64 parts
    of equal volume, 4 radial shells of equal volume x 4 polar bands of equal
    area x 4 azimuthal quarters, each represented by its volume centroid;
    a part belongs to the cell holding its centroid.  The resulting weights
    (1/64 per part, merged per cell) spread the particle's volume (fluid
    fraction), its momentum transfer and implicit drag coefficient (docs/models.md,
    The fluid phase) and its Crowe turbulence sources (docs/models.md, Turbulence modulation).

    A part's cell is found by walking towards the centroid, across the face
    whose plane it lies furthest beyond, from the cell of the part before it
    (parts of one shell are neighbours); a part beyond the wall (or the inlet
    or outlet) goes to the particle's own cell, so the solid volume is kept
    exactly.  A sphere that lies inside its cell, clear of every face plane
    by its outermost part, has all its parts there without a walk (the
    cells are convex).  A part beyond a processor boundary
    is held against that boundary face and, once per step, sent to the cell
    on the other side of it: neither lost nor counted twice.

    Along the pipe axis a part's volume can be spread further
    (volumeSpread { method axialSpline; axis (0 0 1); } in the cloud's
    properties): the part's cell and its two axial neighbours, across the
    cell's faces normal to the axis, share it by the quadratic B-spline of
    the part's axial offset xi from the cell's mid-plane in cell lengths,
        lower 0.5 (0.5 - xi)^2,  own 0.75 - xi^2,  upper 0.5 (0.5 + xi)^2.
    Why: with each part wholly in one cell, the solids below any cross-
    section change in steps of V_p/64 as parts cross it, and the water's
    flux through it, set by incompressibility, jumps with every step; the
    spline makes the solids below a section a smooth function of the part
    positions (continuous, with a continuous derivative), and its weights
    reproduce the part's axial position exactly on uniform cells (sum w z =
    z), so the solids' axial first moment moves with the particles.  Across
    the cross-section the parts stay in the cells holding them (the divided
    method).  An inlet or outlet face folds its share back into the cell; a
    processor face sends the shares to the cell across it and the one
    beyond (held in the second half of that patch's remote fields).
    method divided (the default when the entry is absent) is the plain
    divided method.

    After the parts have been placed, the per-cell amounts (solid volume,
    momentum transfer and its coefficient, Crowe's energies) can be smoothed
    over a kernel wider than the cells (volumeSmoothing { width sigma; } in
    the cloud's properties, sigma in m; absent or 0: none).  Each amount's
    density phi0 = amount/V is replaced by the solution of one implicit
    diffusion step,
        phi - l^2 lap(phi) = phi0,   l^2 = sigma^2/2,
    with zero-gradient walls, inlet and outlet, so that the amounts are kept
    (the Laplacian's fluxes cancel between cells and vanish at the
    boundary) and a point amount far from the boundary spreads with the
    second moment 2 l^2 = sigma^2 in each direction (the operator's Fourier
    symbol 1/(1 + l^2 k^2)).  Why: near the wall the cells are smaller than
    the beads, so a bead's volume and forces fill a few thin cells; kernels
    of 1.5-2 d_p are what CFD-DEM codes use there (Sun and Xiao, Int. J.
    Multiphase Flow 72, 2015; docs/models.md, The fluid fraction).  The
    solver of the step is fvSolution's volumeSmoothing.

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

    //- Spread parts along the axis by the quadratic B-spline
    //  (volumeSpread method axialSpline)
    bool axialSpline_;

    //- l^2 of the volume smoothing (sigma^2/2, m^2); 0: none
    scalar smoothingLengthSqr_;

    //- The cloud's solution entries, read once (the parcels ask every step)
    bool modulationMeanSlip_;
    bool fluidForcesPerCfdStep_;

    //- Unit vector of the pipe axis
    vector axis_;

    //- Per cell: where the shares across its lower and upper axial faces go:
    //  a cell, -1 - face for a processor face, the cell itself for another
    //  boundary; both the cell itself where it has no faces normal to the
    //  axis (hasAxialFaces_ false)
    labelList lowerNbr_, upperNbr_;
    boolList hasAxialFaces_;

    //- Per cell: axial coordinate of its mid-plane and its axial length
    scalarField axialCentre_, axialLength_;

    //- Per boundary face (index face - nInternalFaces): the axial length of
    //  the cell across a processor face (0 elsewhere)
    scalarField acrossLength_;

    //- Per processor-patch face: the receiving side's cell beyond its face
    //  cell (the far share), sized for processor patches only
    List<labelList> farCells_;

    //- Per cell, its faces' planes turned outward, contiguous for the
    //  walk's plane tests (cell c's are slots planeStart_[c] to
    //  planeStart_[c+1]-1, in the order of mesh.cells()[c]): the unit
    //  normal, the plane's distance from the origin along it, and what lies
    //  across (a cell; -1 - face for a processor face; outside_ for the
    //  wall, inlet or outlet).  The neighbour's slot holds the owner's
    //  normal and offset negated, so that its test is the owner's negated
    //  bit for bit.
    labelList planeStart_;
    vectorField planeNormals_;
    scalarField planeOffsets_;
    labelList planeAcross_;
    static constexpr label outside_ = labelMin;

    //- Fill the plane table (constructor)
    void setPlanes();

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

    //- Read volumeSpread; for the spline, the cells' axial neighbours
    void setSpread(const dictionary& cloudProperties);

    //- Read volumeSmoothing's width
    void setSmoothing(const dictionary& cloudProperties);

    //- Smooth a per-cell amount (this processor's cells, after the
    //  processor exchange) by the implicit diffusion step; nothing
    //  without volume smoothing
    template<class Type>
    void smooth(const word& name, Field<Type>& amount) const;

    //- Add weight w at location at (merged with an existing entry)
    static void append
    (
        const label at,
        const scalar w,
        DynamicList<label>& where,
        DynamicList<scalar>& weights
    );

    //- A part at x, located by walk at `at`: its weight w, spread along the
    //  axis when axialSpline_
    void spreadPart
    (
        const point& x,
        const label at,
        const scalar w,
        DynamicList<label>& where,
        DynamicList<scalar>& weights
    ) const;

    //- The cell of point x, walking from cell start; -1 - face for a point
    //  beyond a processor face; fallback for a point beyond any other
    //  boundary
    label walk(const point& x, const label start, const label fallback) const;

    //- Whether the sphere (centre x, radius r) lies inside cell celli,
    //  clear of each of its face planes by more than r
    bool sphereInCell(const point& x, const scalar r, const label celli) const;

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

    //- The largest distance of a part centroid from the centre (unit sphere)
    static scalar outermostPart();

    //- From the cloud's properties (their volumeSpread entry)
    dividedCoupling(const fvMesh& mesh, const dictionary& cloudProperties);

    //- The mesh's object, created on first use from the cloud's properties
    static dividedCoupling& New
    (
        const fvMesh& mesh,
        const dictionary& cloudProperties
    );

    //- The mesh's object, which must exist (created by the solver)
    static dividedCoupling& New(const fvMesh& mesh);

    //- The volume smoothing's kernel width sigma (m); 0: none
    scalar smoothingWidth() const
    {
        return Foam::sqrt(2*smoothingLengthSqr_);
    }

    //- Whether parts are spread along the axis
    bool axialSpline() const
    {
        return axialSpline_;
    }

    //- The cloud's solution entry modulationSlip: instantaneous (default:
    //  the carrier velocity with the random walk's u', as the forces see
    //  it) or mean (u' removed): the slip of Crowe's Re_p and |u - v|^2, a
    //  reading the paper leaves open (docs/models.md, Turbulence modulation)
    static bool readModulationMeanSlip(const dictionary& solution);

    //- The cloud's solution entry fluidForces: perCfdStep (the forces of a
    //  CFD step evaluated at its first tracking step) or perDemStep
    //  (default, OpenFOAM's: at every tracking step)
    static bool readFluidForcesPerCfdStep(const dictionary& solution);

    bool modulationMeanSlip() const
    {
        return modulationMeanSlip_;
    }

    bool fluidForcesPerCfdStep() const
    {
        return fluidForcesPerCfdStep_;
    }

    virtual bool writeData(Ostream&) const
    {
        return true;
    }

    //- Cells (>= 0) or processor faces (-1 - face; -1 - nFaces - face for
    //  the cell beyond the one across) of the parts of the sphere (centre
    //  x, radius R, in cell celli) and their weights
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
