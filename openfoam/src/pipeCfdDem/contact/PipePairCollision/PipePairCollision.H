/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::PipePairCollision

Description
    OpenFOAM's pairCollision with the same interaction lists, pair and wall
    models and loop order, so the same contacts, forces and collision counts
    (tests/models/test_contacts.py compares the two bit for bit), made cheaper where
    the profile of `make bench` put its cost (issue 8):

      - every parcel's position is computed once per DEM sub-step and kept
        beside the cells' parcel lists; pairCollision's pair model rebuilt
        both positions from barycentric coordinates and the tet's vertices
        (particle::position) for every candidate pair;
      - a candidate pair goes to the pair model only when the centres are
        closer than the interaction distance (the lists' own range, at least
        the sum of the radii of any pair they can hold); the pair model did
        nothing for the others;
      - a wall face goes to the exact nearest-point test (face::nearestPoint,
        which also recomputes the face centre) only when the parcel lies
        within the face's bounding sphere (centre and farthest vertex,
        computed once) plus the parcel's contact radius, which holds every
        point of the face;
      - the cells' parcel lists are read in place, not copied for every pair
        of cells.

    Referred parcels and wall faces (parallel runs) are handled as in
    pairCollision.  A parcel's wall contact sites are sorted by
    pipeCfdDem::wallContactSites (pairCollision's rule), which the flat DEM
    loop's mesh wall shares.

    Dictionary: as pairCollision, under pipePairCollisionCoeffs.
\*---------------------------------------------------------------------------*/

#ifndef PipePairCollision_H
#define PipePairCollision_H

#include "CollisionModel.H"
#include "InteractionLists.H"
#include "PairModel.H"
#include "WallModel.H"
#include "WallSiteData.H"
#include "DynamicField.H"
#include "wallContactSites.H"

namespace Foam
{

template<class CloudType>
class PipePairCollision
:
    public CollisionModel<CloudType>
{
    typedef typename CloudType::parcelType parcelType;

    autoPtr<PairModel<CloudType>> pairModel_;
    autoPtr<WallModel<CloudType>> wallModel_;
    InteractionLists<parcelType> il_;

    //- Square of the interaction distance
    const scalar rangeSqr_;

    //- Positions of the parcels of cell c, in cellOccupancy's order, from
    //  cellStart_[c]
    DynamicField<point> positions_;
    labelList cellStart_;

    //- Bounding sphere radius of each face, about its centre (wall faces
    //  only; -1 = not computed)
    mutable scalarField faceRadius_;

    void cachePositions()
    {
        const auto& cellOccupancy = this->owner().cellOccupancy();
        cellStart_.setSize(cellOccupancy.size() + 1);
        positions_.clear();
        forAll(cellOccupancy, celli)
        {
            cellStart_[celli] = positions_.size();
            for (const parcelType* p : cellOccupancy[celli])
            {
                positions_.append(p->position());
            }
        }
        cellStart_.last() = positions_.size();
    }

    scalar faceRadius(const label facei) const
    {
        scalar& R = faceRadius_[facei];
        if (R < 0)
        {
            const polyMesh& mesh = this->owner().mesh();
            const point& c = mesh.faceCentres()[facei];
            R = 0;
            for (const label pointi : mesh.faces()[facei])
            {
                R = max(R, mag(mesh.points()[pointi] - c));
            }
        }
        return R;
    }

    void realRealInteraction()
    {
        const labelListList& dil = il_.dil();
        const auto& cellOccupancy = this->owner().cellOccupancy();

        forAll(dil, realCelli)
        {
            const auto& cellA = cellOccupancy[realCelli];
            const label startA = cellStart_[realCelli];

            forAll(cellA, a)
            {
                parcelType& pA = *cellA[a];
                const point& xA = positions_[startA + a];

                for (const label cellBi : dil[realCelli])
                {
                    const auto& cellB = cellOccupancy[cellBi];
                    const label startB = cellStart_[cellBi];
                    forAll(cellB, b)
                    {
                        if (magSqr(xA - positions_[startB + b]) < rangeSqr_)
                        {
                            pairModel_->evaluatePair(pA, *cellB[b]);
                        }
                    }
                }

                // The other parcels of cell A, each pair once (pointer order,
                // as pairCollision)
                forAll(cellA, aO)
                {
                    if
                    (
                        cellA[aO] > cellA[a]
                     && magSqr(xA - positions_[startA + aO]) < rangeSqr_
                    )
                    {
                        pairModel_->evaluatePair(pA, *cellA[aO]);
                    }
                }
            }
        }
    }

    void realReferredInteraction()
    {
        const labelListList& ril = il_.ril();
        auto& referredParticles = il_.referredParticles();
        const auto& cellOccupancy = this->owner().cellOccupancy();

        forAll(ril, refCelli)
        {
            for (parcelType& referred : referredParticles[refCelli])
            {
                const point xB(referred.position());
                for (const label realCelli : ril[refCelli])
                {
                    const auto& cellA = cellOccupancy[realCelli];
                    const label startA = cellStart_[realCelli];
                    forAll(cellA, a)
                    {
                        if (magSqr(positions_[startA + a] - xB) < rangeSqr_)
                        {
                            pairModel_->evaluatePair(*cellA[a], referred);
                        }
                    }
                }
            }
        }
    }

    void wallInteraction()
    {
        const polyMesh& mesh = this->owner().mesh();
        const labelListList& dil = il_.dil();
        const labelListList& directWallFaces = il_.dwfil();
        const labelList& patchID = mesh.boundaryMesh().patchID();
        const volVectorField& U =
            mesh.lookupObject<volVectorField>(il_.UName());
        const auto& cellOccupancy = this->owner().cellOccupancy();

        // A parcel's sites (pairCollision's sorting) and each face's wall
        // data, by the sites' tags
        pipeCfdDem::wallContactSites sites;
        DynamicList<WallSiteData<vector>> siteData;
        DynamicList<WallSiteData<vector>> flatSiteData;
        DynamicList<WallSiteData<vector>> sharpSiteData;

        forAll(dil, realCelli)
        {
            const labelList& realWallFaces = directWallFaces[realCelli];
            const labelList& cellRefWallFaces = il_.rwfilInverse()[realCelli];
            const auto& cellParcels = cellOccupancy[realCelli];
            const label start = cellStart_[realCelli];

            forAll(cellParcels, i)
            {
                sites.clear();
                siteData.clear();

                parcelType& p = *cellParcels[i];
                const point& pos = positions_[start + i];
                const scalar r = wallModel_->pREff(p);

                for (const label realFacei : realWallFaces)
                {
                    // Beyond the face's bounding sphere: no point of the face
                    // is within r
                    if
                    (
                        magSqr(pos - mesh.faceCentres()[realFacei])
                     >= sqr(r + faceRadius(realFacei))
                    )
                    {
                        continue;
                    }

                    const pointHit nearest =
                        mesh.faces()[realFacei].nearestPoint(pos, mesh.points());

                    if (nearest.distance() < r)
                    {
                        const label patchi =
                            patchID[realFacei - mesh.nInternalFaces()];
                        const label patchFacei =
                            realFacei - mesh.boundaryMesh()[patchi].start();

                        sites.add
                        (
                            nearest, pos, r,
                            normalised(mesh.faceAreas()[realFacei]),
                            siteData.size()
                        );
                        siteData.append
                        (
                            WallSiteData<vector>
                            (
                                patchi, U.boundaryField()[patchi][patchFacei]
                            )
                        );
                    }
                }

                for (const label refWallFacei : cellRefWallFaces)
                {
                    const referredWallFace& rwf =
                        il_.referredWallFaces()[refWallFacei];
                    const pointField& pts = rwf.points();
                    const pointHit nearest = rwf.nearestPoint(pos, pts);

                    if (nearest.distance() < r)
                    {
                        sites.add
                        (
                            nearest, pos, r, rwf.unitNormal(pts),
                            siteData.size()
                        );
                        siteData.append
                        (
                            WallSiteData<vector>
                            (
                                rwf.patchIndex(),
                                il_.referredWallData()[refWallFacei]
                            )
                        );
                    }
                }

                sites.findSharp(r);

                flatSiteData.clear();
                for (const label tag : sites.flatTags)
                {
                    flatSiteData.append(siteData[tag]);
                }
                sharpSiteData.clear();
                for (const label tag : sites.sharpTags)
                {
                    sharpSiteData.append(siteData[tag]);
                }

                wallModel_->evaluateWall
                (
                    p, sites.flatPoints, flatSiteData, sites.sharpPoints,
                    sharpSiteData
                );
            }
        }
    }

public:

    TypeName("pipePairCollision");

    PipePairCollision(const dictionary& dict, CloudType& owner)
    :
        CollisionModel<CloudType>(dict, owner, typeName),
        pairModel_(PairModel<CloudType>::New(this->coeffDict(), this->owner())),
        wallModel_(WallModel<CloudType>::New(this->coeffDict(), this->owner())),
        il_
        (
            owner.mesh(),
            this->coeffDict().getScalar("maxInteractionDistance"),
            this->coeffDict().getOrDefault("writeReferredParticleCloud", false),
            this->coeffDict().getOrDefault("U", word("U"))
        ),
        rangeSqr_(sqr(this->coeffDict().getScalar("maxInteractionDistance"))),
        faceRadius_(owner.mesh().nFaces(), -1)
    {}

    PipePairCollision(const PipePairCollision<CloudType>& cm)
    :
        CollisionModel<CloudType>(cm),
        il_(cm.owner().mesh()),
        rangeSqr_(cm.rangeSqr_)
    {
        // As pairCollision: the pair and wall models cannot be cloned
        NotImplemented;
    }

    virtual autoPtr<CollisionModel<CloudType>> clone() const
    {
        return autoPtr<CollisionModel<CloudType>>
        (
            new PipePairCollision<CloudType>(*this)
        );
    }

    virtual ~PipePairCollision() = default;

    virtual label nSubCycles() const
    {
        label n = 1;
        if (pairModel_->controlsTimestep())
        {
            n = max(n, returnReduce(pairModel_->nSubCycles(), maxOp<label>()));
        }
        if (wallModel_->controlsTimestep())
        {
            n = max(n, returnReduce(wallModel_->nSubCycles(), maxOp<label>()));
        }
        return n;
    }

    virtual void collide()
    {
        for (parcelType& p : this->owner())
        {
            p.f() = Zero;
            p.torque() = Zero;
        }

        cachePositions();

        PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
        const label startOfRequests = Pstream::nRequests();
        il_.sendReferredData(this->owner().cellOccupancy(), pBufs);
        realRealInteraction();
        il_.receiveReferredData(pBufs, startOfRequests);
        realReferredInteraction();

        wallInteraction();

        // Forget the records of contacts that did not happen this sub-step
        for (parcelType& p : this->owner())
        {
            p.collisionRecords().update();
        }
    }
};

} // End namespace Foam

#endif
