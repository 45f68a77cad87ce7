/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::pipeCfdDem::wallContactSites

Description
    A parcel's contact sites on a faceted wall, sorted as OpenFOAM's
    pairCollision sorts them (PairCollision::wallInteraction, v1912), for
    both DEM loops: pipePairCollision (the openfoam loop) and the flat loop's
    mesh wall (PipeCloud, wall mesh), so that the two loops touch the same
    facets.

    Every wall face with a point nearer than the contact radius r gives its
    nearest point.  When the direction to it is the face's normal the point
    lies inside the face: a flat site, unless a flat site of a neighbouring
    face is already there (the same contact seen from two coplanar faces).
    Otherwise it lies on an edge or corner; such points, nearest first,
    become sharp sites unless they fall within a flat site's contact circle
    or a nearer sharp site's (a corner inside a facet's contact is the same
    contact).

    A site carries a tag: the caller's index of its wall data.
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_wallContactSites_H
#define pipeCfdDem_wallContactSites_H

#include "DynamicList.H"
#include "pointHit.H"
#include "ListOps.H"

namespace Foam
{
namespace pipeCfdDem
{

class wallContactSites
{
    DynamicList<scalar> flatExclusionSqr_;
    DynamicList<point> otherPoints_;
    DynamicList<scalar> otherDistances_;
    DynamicList<label> otherTags_;
    DynamicList<scalar> sharpExclusionSqr_;

    static bool within
    (
        const UList<point>& points,
        const point& x,
        const scalar rangeSqr
    )
    {
        for (const point& y : points)
        {
            if (magSqr(y - x) < rangeSqr)
            {
                return true;
            }
        }
        return false;
    }

    static bool within
    (
        const UList<point>& points,
        const point& x,
        const UList<scalar>& rangeSqr
    )
    {
        forAll(points, i)
        {
            if (magSqr(points[i] - x) < rangeSqr[i])
            {
                return true;
            }
        }
        return false;
    }

public:

    //- pairCollision's limits: the alignment of a flat contact with the
    //  face normal, and the distance (in contact radii) within which two
    //  flat sites are one
    static constexpr scalar cosPhiMinFlatWall = 1 - SMALL;
    static scalar flatWallDuplicateExclusion()
    {
        return Foam::sqrt(3*SMALL);
    }

    DynamicList<point> flatPoints;
    DynamicList<label> flatTags;
    DynamicList<point> sharpPoints;
    DynamicList<label> sharpTags;

    void clear()
    {
        flatPoints.clear();
        flatTags.clear();
        flatExclusionSqr_.clear();
        otherPoints_.clear();
        otherDistances_.clear();
        otherTags_.clear();
        sharpPoints.clear();
        sharpTags.clear();
        sharpExclusionSqr_.clear();
    }

    //- A face's nearest point to the centre pos, nearer than r; normal:
    //  the face's outward unit normal
    void add
    (
        const pointHit& nearest,
        const point& pos,
        const scalar r,
        const vector& normal,
        const label tag
    )
    {
        const point& nearPt = nearest.rawPoint();
        const vector toSite(normalised(nearPt - pos));
        if ((normal & toSite) > cosPhiMinFlatWall)
        {
            if (!within(flatPoints, nearPt, sqr(r*flatWallDuplicateExclusion())))
            {
                flatPoints.append(nearPt);
                flatExclusionSqr_.append(sqr(r) - sqr(nearest.distance()));
                flatTags.append(tag);
            }
        }
        else
        {
            otherPoints_.append(nearPt);
            otherDistances_.append(nearest.distance());
            otherTags_.append(tag);
        }
    }

    //- Once every face is added: the edge and corner points, nearest
    //  first, that are contacts of their own
    void findSharp(const scalar r)
    {
        for (const label k : sortedOrder(otherDistances_))
        {
            const point& x = otherPoints_[k];
            if
            (
                !within(flatPoints, x, flatExclusionSqr_)
             && !within(sharpPoints, x, sharpExclusionSqr_)
            )
            {
                sharpPoints.append(x);
                sharpExclusionSqr_.append(sqr(r) - sqr(otherDistances_[k]));
                sharpTags.append(otherTags_[k]);
            }
        }
    }
};

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
