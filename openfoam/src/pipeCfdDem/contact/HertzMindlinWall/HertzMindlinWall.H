/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::HertzMindlinWall

Description
    Particle-wall Hertz-Mindlin (no slip) contacts (docs/models.md, Contacts), a wall
    model of OpenFOAM's pairCollision.  The law is hertzMindlinLaw with the
    wall's own elastic constants; R* and m* are the particle's, the normal
    points from the wall contact site to the particle centre, the contact
    point's velocity relative to the wall is U - U_wall - R omega x n, and
    the tangential displacement lives in the particle's wall collision
    record.  Every flat and sharp site that pairCollision finds within the
    particle contributes.

    Collision counting: a particle-wall impact begins when a particle that
    touched no wall in the previous DEM step (no wall collision record left)
    touches one now; it counts once however many wall faces it then touches.

    Dictionary (pairCollisionCoeffs):
        wallModel hertzMindlinWall;
        hertzMindlinWallCoeffs
        {
            youngsModulus   1e7;    // wall, Pa
            poissonsRatio   0.3;    // wall
            e               0.85;
            mu              0.2;
            rollingFriction 0;      // optional, default 0
            demTimeStep     2e-5;   // s
        }
\*---------------------------------------------------------------------------*/

#ifndef HertzMindlinWall_H
#define HertzMindlinWall_H

#include "WallModel.H"
#include "hertzMindlinLaw.H"
#include "CollisionCounter.H"

namespace Foam
{

template<class CloudType>
class HertzMindlinWall
:
    public WallModel<CloudType>
{
    const pipeCfdDem::hertzMindlinLaw law_;

    const scalar demTimeStep_;

    const collisionCounterLink<CloudType> counter_;

    //- One contact site; returns whether the particle overlaps it
    bool evaluateSite
    (
        typename CloudType::parcelType& p,
        const point& site,
        const WallSiteData<vector>& data,
        const scalar R,
        const scalar dt
    ) const
    {
        const vector rPW(p.position() - site);
        const scalar distance = mag(rPW);
        const scalar delta = R - distance;
        if (delta <= 0)
        {
            return false;
        }
        const vector n(rPW/(distance + VSMALL));
        vector& xi = p.collisionRecords().matchWallRecord(-rPW, R).collisionData();

        const pipeCfdDem::contactResult c = pipeCfdDem::wallContact
        (
            law_, delta, n, p.U(), p.omega(), R, p.mass(), data.wallData(),
            dt, xi
        );
        p.f() += c.force;
        p.torque() += c.torqueA;
        return true;
    }

public:

    TypeName("hertzMindlinWall");

    HertzMindlinWall(const dictionary& dict, CloudType& cloud)
    :
        WallModel<CloudType>(dict, cloud, typeName),
        law_
        (
            this->coeffDict(),
            cloud.constProps().youngsModulus(), cloud.constProps().poissonsRatio(),
            this->coeffDict().getScalar("youngsModulus"),
            this->coeffDict().getScalar("poissonsRatio")
        ),
        demTimeStep_(this->coeffDict().getScalar("demTimeStep"))
    {}

    virtual ~HertzMindlinWall() = default;

    virtual scalar pREff(const typename CloudType::parcelType& p) const
    {
        return 0.5*p.d();
    }

    virtual bool controlsTimestep() const
    {
        return true;
    }

    virtual label nSubCycles() const
    {
        return pipeCfdDem::demSubSteps
        (
            this->owner().time().deltaTValue(), demTimeStep_
        );
    }

    virtual void evaluateWall
    (
        typename CloudType::parcelType& p,
        const List<point>& flatSitePoints,
        const List<WallSiteData<vector>>& flatSiteData,
        const List<point>& sharpSitePoints,
        const List<WallSiteData<vector>>& sharpSiteData
    ) const
    {
        // Records left from the previous DEM step: was it touching a wall?
        const bool wasTouching = !p.collisionRecords().wallRecords().empty();

        const scalar R = pREff(p);
        const scalar dt = this->owner().mesh().time().deltaTValue();
        bool touching = false;
        label firstSite = -1;
        forAll(flatSitePoints, i)
        {
            if (evaluateSite(p, flatSitePoints[i], flatSiteData[i], R, dt) && firstSite < 0)
            {
                firstSite = i;
            }
        }
        touching = firstSite >= 0;
        point contact(touching ? flatSitePoints[firstSite] : point::zero);
        vector wallVelocity(touching ? flatSiteData[firstSite].wallData() : Zero);
        forAll(sharpSitePoints, i)
        {
            if (evaluateSite(p, sharpSitePoints[i], sharpSiteData[i], R, dt) && !touching)
            {
                touching = true;
                contact = sharpSitePoints[i];
                wallVelocity = sharpSiteData[i].wallData();
            }
        }

        auto* counter = counter_.get(this->owner());
        if (counter && touching && !wasTouching)
        {
            // The normal impact speed: the approach along the normal from
            // the contact point to the centre
            const vector n(normalised(p.position() - contact));
            counter->countWall(contact, -((p.U() - wallVelocity) & n));
        }
    }
};

} // End namespace Foam

#endif
