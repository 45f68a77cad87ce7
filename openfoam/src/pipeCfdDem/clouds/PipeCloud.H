/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::PipeCloud

Description
    The project's cloud layer on OpenFOAM's colliding cloud: it chooses how
    a CFD step's DEM sub-steps run (docs/models.md, The DEM loop).

    demLoop openfoam (default): OpenFOAM's leapfrog (CollidingCloud::motion):
    every sub-step is three passes of Cloud::move (half kick, tracking
    through the mesh with the fluid step, half kick) round the collision
    model's contact search.

    demLoop flat: the same leapfrog over flat arrays, and the mesh once per
    CFD step.  At the step's start every parcel is copied into contiguous
    arrays (position, velocity, angular momentum, contact force and torque,
    its fluid forces).  The fluid forces are those of fluidForces
    perCfdStep, and the carrier velocity at the particle (with the random
    walk's u', renewed over the step) is held with them: a 2 mm bead moves
    0.9 mm in a 2e-4 s step, against cells of 2.5-12.5 mm.  Each sub-step
    then does, per parcel, what OpenFOAM's passes do:

        half kick with the contact force and torque;
        drift x += dt U;
        the fluid step: the drag implicit in U with the held coefficients
        (the cloud's U integration scheme), the explicit forces, Crowe's
        sources at the velocities before it, the fluid torque on the spin
        (fluidTorque's exact exponential);
        contacts: Hertz-Mindlin pairs (hertzMindlinPairCoeffs) from a
        Verlet list over a linked-cell grid, rebuilt when a parcel has moved
        half the skin, and the wall (hertzMindlinWallCoeffs);
        half kick.

    The parcel's momentum and turbulence sources are summed over the
    sub-steps and deposited once, by the parts (docs/models.md, The fluid
    fraction; the parts are fixed over a CFD step in either loop).  At the
    end the parcels take the arrays back and are tracked through the mesh
    by their displacement (inlet and outlet removal), once; a track that
    reaches the mesh wall stops the run (PipeParcel::trackFlatDisplacement).  The contact histories are kept in the parcels'
    collision records between CFD steps, so a run restarts and may switch
    loops.  Injected parcels wait at their insertion place until their
    entry time, as PipeParcel::move has them wait.

    The wall of the flat loop is a choice (flatDemCoeffs: wall):
      - cylinder: the exact cylinder (origin, axis, radius), the round
        pipe the paper's EDEM geometry stands for;
      - mesh: the mesh's wall patches, faceted, as the openfoam loop sees
        them: the same contact sites (wallContactSites, pairCollision's
        sorting), found from a uniform grid of bins that each list the wall
        faces within a contact radius of it, built once (and again if a
        larger parcel arrives).  A bead in a corner touches two facets:
        each contact keeps its own tangential history, matched from one
        sub-step to the next by its direction from the centre as OpenFOAM's
        WallCollisionRecord matches it.
    The wall is at rest in both.

    In parallel each processor moves its own parcels, with the other
    processors' parcels within reach of its own as halos (chosen when the
    Verlet lists are rebuilt, on every processor at once, and sent every
    sub-step); a pair across processors is evaluated on both sides, each for
    its own parcel, and counted once.  Parcels change processor in the
    end-of-step tracking, taking the rest of their displacement along.

    Dictionary (<cloud>Properties, subModels):
        demLoop         flat;       // openfoam (default) or flat
        flatDemCoeffs
        {
            wall        cylinder;   // or mesh (then no origin, axis, radius)
            origin      (0 0 0);
            axis        (0 0 1);
            radius      0.025;      // m
            skin        0.5;        // Verlet skin, in largest diameters
        }
\*---------------------------------------------------------------------------*/

#ifndef PipeCloud_H
#define PipeCloud_H

#include "hertzMindlinLaw.H"
#include "CollisionCounter.H"
#include "FluidTorque.H"
#include "findCloudFunction.H"
#include "dividedCoupling.H"
#include "readChoice.H"
#include "wallContactSites.H"
#include "uniformGrid.H"
#include "allGathered.H"
#include "wallPolyPatch.H"
#include "boundBox.H"
#include "HashTable.H"
#include "labelPair.H"

#include <chrono>
#include <cstdint>
#include <unordered_map>

namespace Foam
{

template<class CloudType>
class PipeCloud
:
    public CloudType
{
public:

    typedef typename CloudType::parcelType parcelType;
    typedef typename parcelType::heldFluid heldFluid;
    typedef CollisionCounter<typename CloudType::kinematicCloudType> counterType;
    typedef FluidTorque<typename CloudType::kinematicCloudType> torqueType;

private:

    //- One wall contact's history: where the contact point lies from the
    //  centre (how it is recognised the next sub-step) and the tangential
    //  displacement
    struct wallContactState
    {
        vector pRel;
        vector xi;
    };

    //- Wall contacts a parcel can hold at once (a bead touches two facets
    //  in a corner of the pipe's polygon, one on the cylinder)
    static constexpr label maxWallContacts = 4;
    typedef FixedList<wallContactState, maxWallContacts> wallContactSlots;

    //- One pair contact's history: A's tangential displacement and the
    //  sub-step it was last touching in
    struct pairContactState
    {
        vector xi;
        label stamp;
    };

    bool flatLoop_ = false;
    bool flatTracking_ = false;

    bool meshWall_ = false;
    point wallOrigin_ = Zero;
    vector wallAxis_ = vector(0, 0, 1);
    scalar wallRadius_ = 0;
    scalar skinFraction_ = 0.5;

    autoPtr<pipeCfdDem::hertzMindlinLaw> pairLaw_;
    autoPtr<pipeCfdDem::hertzMindlinLaw> wallLaw_;

    // The flat arrays, in the cloud's order
    List<parcelType*> parcels_;
    List<vector> x_, x0_, U_, L_, f_, torque_;
    List<scalar> R_, m_, I_, nParticle_, entry_;
    // The largest diameter of every processor's parcels (fixed within a
    // CFD step: found once by gather)
    scalar dMax_ = 0;
    List<heldFluid> held_;
    List<vector> halfOmega_;
    List<vector> dUTrans_;
    List<scalar> Spu_, kEnergy_, epsEnergy_;
    List<wallContactSlots> wallContacts_;
    labelList nWallContacts_;

    // The mesh wall: its faces, their centres and bounding-sphere radii,
    // and the bins (CSR: the faces of bin b from wallBinStart_[b]) that
    // hold each face within wallReach_ of them
    pointField wallPoints_;
    faceList wallFaces_;
    pointField wallCentres_;
    vectorField wallNormals_;
    // Whether each face is flat (its points within 1e-9 of its size of its
    // plane): then a bead farther than its radius from the plane cannot
    // touch it, the cheap test that spares most nearest-point searches
    boolList wallFlat_;
    scalarField wallFaceRadii_;
    pipeCfdDem::uniformGrid wallGrid_;
    scalar wallReach_ = -1;
    labelList wallBinStart_;
    labelList wallBinFaces_;
    pipeCfdDem::wallContactSites sites_;

    // The Verlet list (CSR: the neighbours j > i of i from start_[i]) and
    // the positions it was built at
    labelList nbrStart_;
    DynamicList<label> nbr_;
    List<vector> xBuilt_;
    scalar skin_ = 0;
    label nBuilds_ = 0;

    std::unordered_map<std::uint64_t, pairContactState> contacts_;

    // Parallel runs: each processor moves its own parcels and holds, as
    // halos, the other processors' parcels within reach of its own (the
    // box round its parcels, grown by the largest diameter and the skin),
    // chosen when the Verlet lists are built and sent every sub-step.  A
    // pair across processors is evaluated on both, each for its own parcel
    // with its own history, and counted by the one whose parcel has the
    // lower (origProc, origId).
    List<labelPair> id_;
    List<labelList> haloSend_;
    List<vector> haloX_, haloU_, haloOmega_;
    List<scalar> haloR_, haloM_;
    List<labelPair> haloId_;
    // Where each processor's halos start in the halo lists (haloFrom_[proc]
    // to haloFrom_[proc + 1]), and the send buffer of the spins
    labelList haloFrom_;
    List<vector> haloSpins_;

    //- A pair history with a halo: this processor's parcel and the other's
    //  identity (halo indices change when the lists are rebuilt)
    struct haloPairKey
    {
        label i;
        labelPair other;
        bool operator==(const haloPairKey& k) const
        {
            return i == k.i && other == k.other;
        }
    };
    struct haloPairHash
    {
        std::size_t operator()(const haloPairKey& k) const
        {
            return (std::size_t(k.i)*1000003u ^ std::size_t(k.other.first()))*1000003u
                ^ std::size_t(k.other.second());
        }
    };
    std::unordered_map<haloPairKey, pairContactState, haloPairHash> haloContacts_;

    static std::uint64_t pairKey(const label i, const label j)
    {
        return (std::uint64_t(i) << 32) | std::uint64_t(j);
    }

    void readFlatLoop()
    {
        const dictionary& sub = this->subModelProperties();
        flatLoop_ =
            pipeCfdDem::readChoice
            (
                sub, "demLoop", {"openfoam", "flat"}, "openfoam"
            ) == "flat";
        if (!flatLoop_ || !this->solution().active())
        {
            return;
        }

        const dictionary& coeffs = sub.subDict("flatDemCoeffs");
        meshWall_ =
            pipeCfdDem::readChoice
            (
                coeffs, "wall", {"cylinder", "mesh"}, "cylinder"
            ) == "mesh";
        skinFraction_ = coeffs.getOrDefault<scalar>("skin", 0.5);
        if (skinFraction_ <= 0)
        {
            FatalIOErrorInFunction(coeffs)
                << "flatDemCoeffs: skin " << skinFraction_ << ": expected > 0"
                << exit(FatalIOError);
        }
        if (meshWall_)
        {
            readMeshWall();
        }
        else
        {
            wallOrigin_ = coeffs.get<point>("origin");
            wallAxis_ = normalised(coeffs.get<vector>("axis"));
            wallRadius_ = coeffs.getScalar("radius");
            if (wallRadius_ <= 0)
            {
                FatalIOErrorInFunction(coeffs)
                    << "flatDemCoeffs: radius " << wallRadius_
                    << " m: expected > 0" << exit(FatalIOError);
            }
        }

        if (!pipeCfdDem::dividedCoupling::readFluidForcesPerCfdStep(this->solution().dict()))
        {
            FatalIOErrorInFunction(this->solution().dict())
                << "demLoop flat holds the fluid forces over a CFD step:"
                << " expected fluidForces perCfdStep" << exit(FatalIOError);
        }

        const dictionary& collisionCoeffs = this->collision().coeffDict();
        if
        (
            collisionCoeffs.get<word>("pairModel") != "hertzMindlinPair"
         || collisionCoeffs.get<word>("wallModel") != "hertzMindlinWall"
        )
        {
            FatalIOErrorInFunction(collisionCoeffs)
                << "demLoop flat evaluates Hertz-Mindlin contacts: expected"
                << " pairModel hertzMindlinPair and wallModel hertzMindlinWall"
                << exit(FatalIOError);
        }
        const scalar E = this->constProps().youngsModulus();
        const scalar nu = this->constProps().poissonsRatio();
        const dictionary& wallCoeffs =
            collisionCoeffs.subDict("hertzMindlinWallCoeffs");
        pairLaw_.reset
        (
            new pipeCfdDem::hertzMindlinLaw
            (
                collisionCoeffs.subDict("hertzMindlinPairCoeffs"), E, nu, E, nu
            )
        );
        wallLaw_.reset
        (
            new pipeCfdDem::hertzMindlinLaw
            (
                wallCoeffs, E, nu,
                wallCoeffs.getScalar("youngsModulus"),
                wallCoeffs.getScalar("poissonsRatio")
            )
        );
        if (meshWall_)
        {
            Info<< "DEM loop: flat arrays, mesh wall of " << wallFaces_.size()
                << " faces" << endl;
        }
        else
        {
            Info<< "DEM loop: flat arrays, exact cylinder wall of radius "
                << wallRadius_ << " m" << endl;
        }
    }

    //- The wall patches' faces of every processor (a bead near a
    //  processor cut touches the faces beyond it), each with its own copy
    //  of its points, with the centres, unit normals and bounding-sphere
    //  radii of the exact test's cheap rejection (as pipePairCollision's)
    void readMeshWall()
    {
        const polyMesh& mesh = this->mesh();
        DynamicList<point> points;
        DynamicList<face> faces;
        for (const polyPatch& patch : mesh.boundaryMesh())
        {
            if (isA<wallPolyPatch>(patch))
            {
                for (const face& f : patch)
                {
                    face g(f.size());
                    forAll(f, k)
                    {
                        g[k] = points.size();
                        points.append(mesh.points()[f[k]]);
                    }
                    faces.append(g);
                }
            }
        }
        const List<List<point>> allPoints(pipeCfdDem::allGathered<List<point>>(points));
        const List<faceList> allFaces(pipeCfdDem::allGathered<faceList>(faces));

        points.clear();
        faces.clear();
        forAll(allFaces, proc)
        {
            const label offset = points.size();
            points.append(allPoints[proc]);
            for (const face& f : allFaces[proc])
            {
                face g(f);
                for (label& pointi : g)
                {
                    pointi += offset;
                }
                faces.append(g);
            }
        }
        wallPoints_.transfer(points);
        wallFaces_.transfer(faces);
        if (wallFaces_.empty())
        {
            FatalErrorInFunction
                << "flatDemCoeffs: wall mesh, but the mesh has no wall patch"
                << exit(FatalError);
        }
        wallCentres_.setSize(wallFaces_.size());
        wallNormals_.setSize(wallFaces_.size());
        wallFaceRadii_.setSize(wallFaces_.size());
        wallFlat_.setSize(wallFaces_.size());
        forAll(wallFaces_, k)
        {
            const face& f = wallFaces_[k];
            const point c = f.centre(wallPoints_);
            wallCentres_[k] = c;
            wallNormals_[k] = f.unitNormal(wallPoints_);
            wallFaceRadii_[k] = 0;
            scalar offPlane = 0;
            for (const label pointi : f)
            {
                wallFaceRadii_[k] = max(wallFaceRadii_[k], mag(wallPoints_[pointi] - c));
                offPlane = max(offPlane, mag((wallPoints_[pointi] - c) & wallNormals_[k]));
            }
            wallFlat_[k] = offPlane <= 1e-9*wallFaceRadii_[k];
        }
    }

    //- Bin the wall faces: each goes into every bin within reach of its
    //  bounding sphere, so a bin lists every face that has a point within
    //  reach of any point in it (or beyond the bins, of the nearest bin)
    void binWallFaces(const scalar reach)
    {
        wallReach_ = reach;
        wallGrid_ = pipeCfdDem::uniformGrid(boundBox(wallCentres_, false), 4*reach);
        const label nBins = wallGrid_.size();
        wallBinStart_.setSize(nBins + 1);
        wallBinStart_ = 0;
        List<DynamicList<label>> binned(nBins);
        forAll(wallFaces_, k)
        {
            const scalar extent = wallFaceRadii_[k] + reach;
            const vector e(extent, extent, extent);
            const Vector<label> lo = wallGrid_.binOf(wallCentres_[k] - e);
            const Vector<label> hi = wallGrid_.binOf(wallCentres_[k] + e);
            for (label iz = lo.z(); iz <= hi.z(); ++iz)
            {
                for (label iy = lo.y(); iy <= hi.y(); ++iy)
                {
                    for (label ix = lo.x(); ix <= hi.x(); ++ix)
                    {
                        binned[wallGrid_.index(ix, iy, iz)].append(k);
                    }
                }
            }
        }
        DynamicList<label> faces;
        forAll(binned, b)
        {
            wallBinStart_[b] = faces.size();
            faces.append(binned[b]);
        }
        wallBinStart_[nBins] = faces.size();
        wallBinFaces_.transfer(faces);
    }

    //- Copy the parcels into the arrays and hold their fluid forces
    template<class TrackCloudType>
    void gather
    (
        TrackCloudType& cloud,
        typename parcelType::trackingData& td,
        const scalar deltaT,
        const scalar dt,
        const torqueType* torque
    )
    {
        const label n = this->size();
        for (auto* l : {&x_, &x0_, &U_, &L_, &f_, &torque_, &halfOmega_, &dUTrans_})
        {
            l->setSize(n);
        }
        for (auto* l : {&R_, &m_, &I_, &nParticle_, &entry_, &Spu_, &kEnergy_, &epsEnergy_})
        {
            l->setSize(n);
        }
        parcels_.setSize(n);
        id_.setSize(n);
        held_.setSize(n);
        wallContacts_.setSize(n);
        nWallContacts_.setSize(n);

        HashTable<label, labelPair, labelPair::Hash<>> index(2*n);
        label i = 0;
        for (parcelType& p : *this)
        {
            p.enterIfAddedByHand();
            parcels_[i] = &p;
            x_[i] = p.position();
            x0_[i] = x_[i];
            U_[i] = p.U();
            L_[i] = p.angularMomentum();
            f_[i] = p.f();
            torque_[i] = p.torque();
            R_[i] = 0.5*p.d();
            m_[i] = p.mass();
            I_[i] = p.momentOfInertia();
            nParticle_[i] = p.nParticle();
            entry_[i] = p.entryTime();
            held_[i] = p.holdFluidForces(cloud, td, deltaT, dt);
            halfOmega_[i] = torque ? torque->halfVorticity(p) : Zero;
            dUTrans_[i] = Zero;
            Spu_[i] = kEnergy_[i] = epsEnergy_[i] = 0;

            const auto& walls = p.collisionRecords().wallRecords();
            if (walls.size() > maxWallContacts)
            {
                FatalErrorInFunction
                    << "parcel " << i << " at " << x_[i] << " holds "
                    << walls.size() << " wall contacts; the flat DEM loop"
                    << " keeps at most " << maxWallContacts << exit(FatalError);
            }
            nWallContacts_[i] = walls.size();
            forAll(walls, k)
            {
                wallContacts_[i][k] =
                    wallContactState{walls[k].pRel(), walls[k].collisionData()};
            }

            id_[i] = labelPair(p.origProc(), p.origId());
            index.insert(id_[i], i);
            ++i;
        }

        // The pair histories: each pair of this processor's parcels once,
        // from its lower index; a pair with another processor's parcel (in
        // a parallel run) by that parcel's identity
        contacts_.clear();
        haloContacts_.clear();
        for (label i = 0; i < n; ++i)
        {
            for (const auto& rec : parcels_[i]->collisionRecords().pairRecords())
            {
                const labelPair other(rec.origProcOfOther(), rec.origIdOfOther());
                const label j = index.lookup(other, -1);
                if (j > i)
                {
                    contacts_[pairKey(i, j)] = pairContactState{rec.collisionData(), -1};
                }
                else if (j < 0 && Pstream::parRun())
                {
                    haloContacts_[haloPairKey{i, other}] =
                        pairContactState{rec.collisionData(), -1};
                }
            }
        }
        nbrStart_.clear();

        dMax_ = 0;
        for (const scalar R : R_)
        {
            dMax_ = max(dMax_, 2*R);
        }
        reduce(dMax_, maxOp<scalar>());
    }

    //- Send this processor's halo parcels' state to the others and receive
    //  theirs; `choose`: choose them first (the lists are being rebuilt),
    //  and send their radii, masses and identities as well
    void exchangeHalos(const bool choose)
    {
        const label nProcs = Pstream::nProcs();
        const label me = Pstream::myProcNo();
        if (choose)
        {
            const scalar reach = dMax_*(1 + skinFraction_);
            boundBox mine(boundBox::invertedBox);
            if (x_.size())
            {
                const boundBox own(x_, false);
                const vector grow(reach, reach, reach);
                mine = boundBox(own.min() - grow, own.max() + grow);
            }
            const List<boundBox> regions(pipeCfdDem::allGathered(mine));
            haloSend_.setSize(nProcs);
            forAll(regions, proc)
            {
                DynamicList<label> send;
                if (proc != me && regions[proc].valid())
                {
                    forAll(x_, i)
                    {
                        if (regions[proc].contains(x_[i]))
                        {
                            send.append(i);
                        }
                    }
                }
                haloSend_[proc].transfer(send);
            }
        }

        // After the choice only the processors that chose halos send, to
        // those that chose them (both know from the choice's exchange)
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label proc = 0; proc < nProcs; ++proc)
        {
            const labelList& send = haloSend_[proc];
            if (proc == me || (!choose && send.empty()))
            {
                continue;
            }
            UOPstream os(proc, buffers);
            os  << UIndirectList<vector>(x_, send)
                << UIndirectList<vector>(U_, send);
            haloSpins_.setSize(send.size());
            forAll(send, k)
            {
                haloSpins_[k] = omega(send[k]);
            }
            os  << haloSpins_;
            if (choose)
            {
                os  << UIndirectList<scalar>(R_, send)
                    << UIndirectList<scalar>(m_, send)
                    << UIndirectList<labelPair>(id_, send);
            }
        }
        buffers.finishedSends();

        if (choose)
        {
            DynamicList<vector> x, U, spin;
            DynamicList<scalar> R, m;
            DynamicList<labelPair> ids;
            haloFrom_.setSize(nProcs + 1);
            for (label proc = 0; proc < nProcs; ++proc)
            {
                haloFrom_[proc] = x.size();
                if (proc == me)
                {
                    continue;
                }
                UIPstream is(proc, buffers);
                List<vector> xs, Us, spins;
                List<scalar> Rs, ms;
                List<labelPair> idList;
                is  >> xs >> Us >> spins >> Rs >> ms >> idList;
                x.append(xs);
                U.append(Us);
                spin.append(spins);
                R.append(Rs);
                m.append(ms);
                ids.append(idList);
            }
            haloFrom_[nProcs] = x.size();
            haloX_.transfer(x);
            haloU_.transfer(U);
            haloOmega_.transfer(spin);
            haloR_.transfer(R);
            haloM_.transfer(m);
            haloId_.transfer(ids);
            return;
        }

        // The same halos' new state, read into their places
        for (label proc = 0; proc < nProcs; ++proc)
        {
            const label start = haloFrom_[proc];
            const label nFrom = haloFrom_[proc + 1] - start;
            if (proc == me || nFrom == 0)
            {
                continue;
            }
            UIPstream is(proc, buffers);
            SubList<vector> xs(haloX_, nFrom, start);
            SubList<vector> Us(haloU_, nFrom, start);
            SubList<vector> spins(haloOmega_, nFrom, start);
            is  >> xs >> Us >> spins;
        }
    }

    //- The Verlet list: pairs closer than their radii plus the skin, of
    //  this processor's parcels (0 ... n-1) and of each with the halos
    //  (n + their index)
    void buildNeighbours()
    {
        const label n = x_.size();
        const label nAll = n + haloX_.size();
        nbrStart_.setSize(n + 1);
        nbr_.clear();
        xBuilt_ = x_;
        ++nBuilds_;
        skin_ = skinFraction_*dMax_;
        if (n == 0)
        {
            nbrStart_ = 0;
            return;
        }

        List<point> xAll(nAll);
        scalarList RAll(nAll);
        forAll(x_, i)
        {
            xAll[i] = x_[i];
            RAll[i] = R_[i];
        }
        forAll(haloX_, h)
        {
            xAll[n + h] = haloX_[h];
            RAll[n + h] = haloR_[h];
        }
        const pipeCfdDem::uniformGrid grid(boundBox(xAll, false), dMax_ + skin_);
        const Vector<label>& nCells = grid.n();
        labelList head(grid.size(), -1);
        labelList next(nAll, -1);
        List<Vector<label>> ijk(nAll);
        for (label i = nAll - 1; i >= 0; --i)
        {
            ijk[i] = grid.binOf(xAll[i]);
            const label cell = grid.index(ijk[i]);
            next[i] = head[cell];
            head[cell] = i;
        }

        for (label i = 0; i < n; ++i)
        {
            nbrStart_[i] = nbr_.size();
            const Vector<label>& c = ijk[i];
            for (label iz = max(c.z() - 1, 0); iz <= min(c.z() + 1, nCells.z() - 1); ++iz)
            {
                for (label iy = max(c.y() - 1, 0); iy <= min(c.y() + 1, nCells.y() - 1); ++iy)
                {
                    for (label ix = max(c.x() - 1, 0); ix <= min(c.x() + 1, nCells.x() - 1); ++ix)
                    {
                        for (label j = head[grid.index(ix, iy, iz)]; j >= 0; j = next[j])
                        {
                            if
                            (
                                j > i
                             && magSqr(x_[i] - xAll[j]) < sqr(R_[i] + RAll[j] + skin_)
                            )
                            {
                                nbr_.append(j);
                            }
                        }
                    }
                }
            }
        }
        nbrStart_[n] = nbr_.size();
    }

    //- Whether a parcel has moved half the skin since the list was built
    bool neighboursStale() const
    {
        if (nbrStart_.size() != x_.size() + 1)
        {
            return true;
        }
        const scalar limitSqr = sqr(0.5*skin_);
        forAll(x_, i)
        {
            if (magSqr(x_[i] - xBuilt_[i]) > limitSqr)
            {
                return true;
            }
        }
        return false;
    }

    vector omega(const label i) const
    {
        return L_[i]/I_[i];
    }

    //- Whether spheres at xA and xB of radii RA and RB overlap: then the
    //  overlap delta and the unit normal n from B to A
    static bool overlapping
    (
        const point& xA,
        const point& xB,
        const scalar RA,
        const scalar RB,
        scalar& delta,
        vector& n
    )
    {
        const vector rAB(xA - xB);
        const scalar distance = mag(rAB);
        delta = RA + RB - distance;
        n = rAB/(distance + VSMALL);
        return delta > 0;
    }

    //- A pair's history in `contacts`, marked touching this sub-step
    //  (`stamp`); isNew: it was not touching before (a new one, xi zero)
    template<class Map, class Key>
    static pairContactState& touch
    (
        Map& contacts,
        const Key& key,
        const label stamp,
        bool& isNew
    )
    {
        auto found = contacts.find(key);
        isNew = found == contacts.end();
        if (isNew)
        {
            found = contacts.emplace(key, pairContactState{Zero, stamp}).first;
        }
        found->second.stamp = stamp;
        return found->second;
    }

    //- The sub-step's contacts: forces and torques into f_ and torque_
    void contacts(const scalar dt, const label stamp, counterType* counter)
    {
        const label n = x_.size();
        f_ = Zero;
        torque_ = Zero;

        // Rebuilt on every processor when one's parcels have moved half the
        // skin: the halos are chosen with the lists
        const bool stale = returnReduce(neighboursStale(), orOp<bool>());
        if (Pstream::parRun())
        {
            exchangeHalos(stale);
        }
        if (stale)
        {
            buildNeighbours();
        }

        for (label i = 0; i < n; ++i)
        {
            for (label k = nbrStart_[i]; k < nbrStart_[i + 1]; ++k)
            {
                const label j = nbr_[k];
                if (j >= n)
                {
                    haloPairContact(i, j - n, dt, stamp, counter);
                    continue;
                }
                scalar delta;
                vector n;
                if (!overlapping(x_[i], x_[j], R_[i], R_[j], delta, n))
                {
                    continue;
                }
                bool newContact;
                pairContactState& state = touch(contacts_, pairKey(i, j), stamp, newContact);

                const pipeCfdDem::contactResult c = pipeCfdDem::pairContact
                (
                    pairLaw_(), delta, n, U_[i], U_[j], omega(i), omega(j),
                    R_[i], R_[j], m_[i], m_[j], dt, state.xi
                );
                f_[i] += c.force;
                f_[j] -= c.force;
                torque_[i] += c.torqueA;
                torque_[j] += c.torqueB;

                if (counter && newContact)
                {
                    counter->countPair
                    (
                        x_[j] + (R_[j] - 0.5*delta)*n, -((U_[i] - U_[j]) & n)
                    );
                }
            }
        }

        // Contacts that did not happen this sub-step are over
        for (auto it = contacts_.begin(); it != contacts_.end(); )
        {
            it = (it->second.stamp == stamp) ? std::next(it) : contacts_.erase(it);
        }
        for (auto it = haloContacts_.begin(); it != haloContacts_.end(); )
        {
            it = (it->second.stamp == stamp) ? std::next(it) : haloContacts_.erase(it);
        }

        for (label i = 0; i < n; ++i)
        {
            if (meshWall_)
            {
                meshWallContacts(i, dt, counter);
            }
            else
            {
                cylinderWallContact(i, dt, counter);
            }
        }
    }

    //- Parcel i against halo h (another processor's parcel): the force and
    //  torque on i; the pair's other processor does the same for its parcel
    void haloPairContact
    (
        const label i,
        const label h,
        const scalar dt,
        const label stamp,
        counterType* counter
    )
    {
        scalar delta;
        vector n;
        if (!overlapping(x_[i], haloX_[h], R_[i], haloR_[h], delta, n))
        {
            return;
        }
        bool newContact;
        pairContactState& state =
            touch(haloContacts_, haloPairKey{i, haloId_[h]}, stamp, newContact);

        const pipeCfdDem::contactResult c = pipeCfdDem::pairContact
        (
            pairLaw_(), delta, n, U_[i], haloU_[h], omega(i), haloOmega_[h],
            R_[i], haloR_[h], m_[i], haloM_[h], dt, state.xi
        );
        f_[i] += c.force;
        torque_[i] += c.torqueA;

        // Counted once: by the processor of the lower identity
        if (counter && newContact && id_[i] < haloId_[h])
        {
            counter->countPair
            (
                haloX_[h] + (haloR_[h] - 0.5*delta)*n,
                -((U_[i] - haloU_[h]) & n)
            );
        }
    }

    //- Parcel i against the exact cylinder: one contact at most
    void cylinderWallContact(const label i, const scalar dt, counterType* counter)
    {
        const vector fromAxis(x_[i] - wallOrigin_);
        const vector radial(fromAxis - (fromAxis & wallAxis_)*wallAxis_);
        const scalar r = mag(radial);
        const scalar delta = R_[i] + r - wallRadius_;
        const bool wasTouching = nWallContacts_[i] > 0;
        if (delta <= 0)
        {
            nWallContacts_[i] = 0;
            return;
        }
        wallContactState& state = wallContacts_[i][0];
        if (!wasTouching)
        {
            state.xi = Zero;
        }
        // From the wall's contact site to the centre: inwards
        const vector n(-radial/(r + VSMALL));
        const pipeCfdDem::contactResult c = pipeCfdDem::wallContact
        (
            wallLaw_(), delta, n, U_[i], omega(i), R_[i], m_[i], Zero, dt,
            state.xi
        );
        f_[i] += c.force;
        torque_[i] += c.torqueA;
        state.pRel = radial*((wallRadius_ - r)/(r + VSMALL));
        nWallContacts_[i] = 1;

        if (counter && !wasTouching)
        {
            counter->countWall(x_[i] + state.pRel, -(U_[i] & n));
        }
    }

    //- Parcel i against the mesh wall's faces: the sites pipePairCollision
    //  finds (wallContactSites), evaluated and counted as hertzMindlinWall
    //  does, each with the history of the previous sub-step's contact in
    //  its direction (WallCollisionRecord::match)
    void meshWallContacts(const label i, const scalar dt, counterType* counter)
    {
        const point& pos = x_[i];
        const scalar R = R_[i];
        const label b = wallGrid_.index(wallGrid_.binOf(pos));
        if (wallBinStart_[b] == wallBinStart_[b + 1])
        {
            nWallContacts_[i] = 0;  // no face within reach: most parcels
            return;
        }

        sites_.clear();
        for (label k = wallBinStart_[b]; k < wallBinStart_[b + 1]; ++k)
        {
            const label w = wallBinFaces_[k];
            if
            (
                magSqr(pos - wallCentres_[w]) >= sqr(R + wallFaceRadii_[w])
             || (wallFlat_[w] && mag((pos - wallCentres_[w]) & wallNormals_[w]) >= R)
            )
            {
                continue;
            }
            const pointHit nearest = wallFaces_[w].nearestPoint(pos, wallPoints_);
            if (nearest.distance() < R)
            {
                sites_.add(nearest, pos, R, wallNormals_[w], w);
            }
        }
        sites_.findSharp(R);

        const wallContactSlots old(wallContacts_[i]);
        const label nOld = nWallContacts_[i];
        label nNew = 0;
        bool touching = false;
        point contact(Zero);
        for (const UList<point>* points : {&sites_.flatPoints, &sites_.sharpPoints})
        {
            for (const point& site : *points)
            {
                const vector rPW(pos - site);
                const scalar distance = mag(rPW);
                const scalar delta = R - distance;
                if (delta <= 0)
                {
                    continue;
                }
                if (nNew == maxWallContacts)
                {
                    FatalErrorInFunction
                        << "parcel " << i << " at " << pos << " touches more"
                        << " than " << maxWallContacts << " wall sites"
                        << exit(FatalError);
                }
                // Its history: the first of the last sub-step's contacts in
                // its direction, within the angle whose cosine is
                // |pRel|/R (WallCollisionRecord::match); none: a new contact
                const vector pRel(-rPW);
                wallContactState state{pRel, Zero};
                for (label k = 0; k < nOld; ++k)
                {
                    const vector& q = old[k].pRel;
                    if ((pRel & q)/(mag(q)*distance) > distance/R)
                    {
                        state.xi = old[k].xi;
                        break;
                    }
                }
                const vector n(rPW/(distance + VSMALL));
                const pipeCfdDem::contactResult c = pipeCfdDem::wallContact
                (
                    wallLaw_(), delta, n, U_[i], omega(i), R, m_[i], Zero, dt,
                    state.xi
                );
                f_[i] += c.force;
                torque_[i] += c.torqueA;
                wallContacts_[i][nNew++] = state;
                if (!touching)
                {
                    touching = true;
                    contact = site;
                }
            }
        }
        nWallContacts_[i] = nNew;

        if (counter && touching && nOld == 0)
        {
            const vector n(normalised(pos - contact));
            counter->countWall(contact, -(U_[i] & n));
        }
    }

    //- The parcels take the arrays back, deposit their sources and keep
    //  their contact histories
    template<class TrackCloudType>
    void scatter(TrackCloudType& cloud, const bool coupled)
    {
        pipeCfdDem::dividedCoupling& coupling =
            pipeCfdDem::dividedCoupling::New(this->mesh());

        forAll(parcels_, i)
        {
            parcelType& p = *parcels_[i];
            p.U() = U_[i];
            p.angularMomentum() = L_[i];
            p.f() = f_[i];
            p.torque() = torque_[i];
            p.entryTime() = entry_[i];
            p.setFlatDisplacement(x_[i] - x0_[i]);

            if (coupled)
            {
                p.depositFlatSources
                (
                    cloud, coupling, nParticle_[i]*dUTrans_[i],
                    nParticle_[i]*Spu_[i], kEnergy_[i], epsEnergy_[i]
                );
            }

            // Forget the old records, keep the touching contacts
            p.collisionRecords().update();
            for (label k = 0; k < nWallContacts_[i]; ++k)
            {
                p.collisionRecords().matchWallRecord
                (
                    wallContacts_[i][k].pRel, R_[i]
                ).collisionData() = wallContacts_[i][k].xi;
            }
        }
        for (const auto& contact : haloContacts_)
        {
            parcels_[contact.first.i]->collisionRecords().matchPairRecord
            (
                contact.first.other.first(), contact.first.other.second()
            ).collisionData() = contact.second.xi;
        }
        for (const auto& contact : contacts_)
        {
            parcelType& pA = *parcels_[label(contact.first >> 32)];
            parcelType& pB = *parcels_[label(contact.first & 0xffffffffu)];
            pA.collisionRecords().matchPairRecord(pB.origProc(), pB.origId())
                .collisionData() = contact.second.xi;
            pB.collisionRecords().matchPairRecord(pA.origProc(), pA.origId())
                .collisionData() = -contact.second.xi;
        }
        for (parcelType* p : parcels_)
        {
            p->collisionRecords().update();
        }
    }

    //- A CFD step of the flat loop
    template<class TrackCloudType>
    void flatMotion(TrackCloudType& cloud, typename parcelType::trackingData& td)
    {
        const Time& time = this->db().time();
        const scalar deltaT = time.deltaTValue();
        const label nSub = this->collision().nSubCycles();
        const scalar dt = deltaT/nSub;
        const scalar tStart = time.value() - deltaT;
        const scalar tol = 1e-9*dt;

        const bool coupled = this->solution().coupled();
        const bool meanSlip =
            pipeCfdDem::dividedCoupling::New(this->mesh()).modulationMeanSlip();
        counterType* counter = pipeCfdDem::findCloudFunction<counterType>(*this);
        torqueType* torque = pipeCfdDem::findCloudFunction<torqueType>(*this);
        if (torque && !torque->active())
        {
            torque = nullptr;
        }
        const auto& integrator = this->UIntegrator();

        // As CollidingCloud::motion prints it (pycase.bench reads it)
        Info<< "    " << nSub << " move-collide subCycles (flat DEM loop, "
            << nBuilds_ << " neighbour lists so far)" << endl;

        // Seconds of the step's parts (printed; pycase.bench reads them), by
        // the steady clock: OpenFOAM's cpuTime ticks in 10 ms
        auto last = std::chrono::steady_clock::now();
        auto lap = [&last]()
        {
            const auto now = std::chrono::steady_clock::now();
            const scalar seconds = std::chrono::duration<scalar>(now - last).count();
            last = now;
            return seconds;
        };
        scalar secondsMotion = 0, secondsContacts = 0;

        gather(cloud, td, deltaT, dt, torque);
        const label n = x_.size();
        if (meshWall_)
        {
            // The bins hold the faces within the largest parcel's radius
            // (of every processor's: the same bins everywhere)
            const scalar reach = 0.5*dMax_;
            if (reach > 0 && reach > wallReach_)
            {
                binWallFaces(reach);
            }
        }
        const scalar secondsForces = lap();

        for (label sub = 0; sub < nSub; ++sub)
        {
            const scalar t0 = tStart + sub*dt;
            const scalar t1 = t0 + dt;
            for (label i = 0; i < n; ++i)
            {
                if (entry_[i] >= t1 - tol)
                {
                    continue;   // not yet in the pipe
                }
                const bool entering = entry_[i] > t0 + tol;
                if (!entering)
                {
                    U_[i] += 0.5*dt*f_[i]/m_[i];
                    L_[i] += 0.5*dt*torque_[i];
                }
                const scalar h = entering ? t1 - entry_[i] : dt;
                entry_[i] = -GREAT;

                x_[i] += h*U_[i];

                // The fluid step (PipeParcel::calc with the held forces)
                const heldFluid& fl = held_[i];
                if (coupled)
                {
                    const Pair<scalar> e = parcelType::croweEnergies
                    (
                        meanSlip ? fl.UcMean : fl.Uc, U_[i], 2*R_[i], fl.rhoc,
                        fl.muc, nParticle_[i], h
                    );
                    kEnergy_[i] += e.first();
                    epsEnergy_[i] += e.second();
                }
                const vector acp = (fl.Sp*fl.Uc + fl.SuCoupled)/fl.massEff;
                const vector ancp = fl.SuNonCoupled/fl.massEff;
                const scalar bcp = fl.Sp/fl.massEff;
                const vector deltaU = integrator.delta(U_[i], h, acp + ancp, bcp);
                dUTrans_[i] -= fl.massEff*(deltaU - ancp*h);
                Spu_[i] += h*fl.Sp;
                U_[i] += deltaU;

                if (torque)
                {
                    L_[i] = torqueType::spunAngularMomentum
                    (
                        halfOmega_[i], omega(i), I_[i], 2*R_[i], fl.rhoc,
                        fl.muc, h
                    );
                }
            }

            secondsMotion += lap();

            contacts(dt, sub, counter);
            secondsContacts += lap();

            for (label i = 0; i < n; ++i)
            {
                if (entry_[i] < t1 - tol)
                {
                    U_[i] += 0.5*dt*f_[i]/m_[i];
                    L_[i] += 0.5*dt*torque_[i];
                }
            }
            secondsMotion += lap();
        }

        scatter(cloud, coupled);
        const scalar secondsHandBack = lap();

        // The mesh, once: each parcel tracked by its displacement
        flatTracking_ = true;
        td.part() = parcelType::trackingData::tpLinearTrack;
        Cloud<parcelType>::move(cloud, td, deltaT);
        flatTracking_ = false;
        this->updateCellOccupancy();
        const scalar secondsTrack = lap();

        Info<< "Flat DEM split (s): forces " << secondsForces << " motion "
            << secondsMotion << " contacts " << secondsContacts << " handBack "
            << secondsHandBack << " track " << secondsTrack << endl;
    }

public:

    PipeCloud
    (
        const word& cloudName,
        const volScalarField& rho,
        const volVectorField& U,
        const volScalarField& mu,
        const dimensionedVector& g,
        bool readFields = true
    )
    :
        CloudType(cloudName, rho, U, mu, g, readFields)
    {
        readFlatLoop();
    }

    PipeCloud(const PipeCloud&) = delete;

    virtual ~PipeCloud() = default;

    //- Whether Cloud::move is the flat loop's end-of-step tracking
    //  (PipeParcel::move)
    bool flatTracking() const
    {
        return flatTracking_;
    }

    bool flatLoop() const
    {
        return flatLoop_;
    }

    //- The Verlet list's builds so far (the flat loop)
    label neighbourBuilds() const
    {
        return nBuilds_;
    }

    //- One CFD step of the cloud (CollidingCloud::evolve, with this layer's
    //  motion)
    void evolve()
    {
        if (this->solution().canEvolve())
        {
            typename parcelType::trackingData td(*this);
            this->solve(*this, td);
        }
    }

    template<class TrackCloudType>
    void motion(TrackCloudType& cloud, typename parcelType::trackingData& td)
    {
        if (flatLoop_)
        {
            flatMotion(cloud, td);
        }
        else
        {
            CloudType::motion(cloud, td);
        }
    }
};

} // End namespace Foam

#endif
