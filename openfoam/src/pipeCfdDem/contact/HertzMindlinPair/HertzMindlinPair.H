/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::HertzMindlinPair

Description
    Particle-particle Hertz-Mindlin (no slip) contacts (docs/models.md, Contacts), a pair
    model of OpenFOAM's pairCollision.  The law is hertzMindlinLaw; here is
    the geometry: R* = R_A R_B/(R_A + R_B), m* = m_A m_B/(m_A + m_B), the
    normal from B to A, the contact point's relative velocity
        v_rel = U_A - U_B - (R_A omega_A + R_B omega_B) x n,
    the tangential displacement kept in each particle's collision record
    (A's and B's opposite), and the contact torques r_c x F_t (plus rolling
    friction when mu_r > 0).  Elastic constants are the particle's
    (constantProperties youngsModulus, poissonsRatio).

    The DEM step is the user's: the CFD step is cut into
    deltaT/demTimeStep sub-steps (a whole number), not into a count that
    follows the fastest parcel.

    Collision counting: a contact is new when particle A holds no record of
    B from the previous DEM step.  A pair across a processor boundary is
    evaluated on both processors (each with its real particle as A and a
    referred copy, cell -1, as B); it is counted only where A has the lower
    (origProc, origId), so once in all.

    Dictionary (pairCollisionCoeffs):
        pairModel hertzMindlinPair;
        hertzMindlinPairCoeffs
        {
            e               0.85;   // restitution
            mu              0.1;    // sliding friction
            rollingFriction 0;      // mu_r (optional, default 0)
            demTimeStep     2e-5;   // s
        }
\*---------------------------------------------------------------------------*/

#ifndef HertzMindlinPair_H
#define HertzMindlinPair_H

#include "PairModel.H"
#include "hertzMindlinLaw.H"
#include "CollisionCounter.H"

namespace Foam
{

template<class CloudType>
class HertzMindlinPair
:
    public PairModel<CloudType>
{
    const pipeCfdDem::hertzMindlinLaw law_;

    const scalar demTimeStep_;

    const collisionCounterLink<CloudType> counter_;

    //- Whether A sorts before B by (origProc, origId)
    static bool before
    (
        const typename CloudType::parcelType& pA,
        const typename CloudType::parcelType& pB
    )
    {
        return pA.origProc() < pB.origProc()
            || (pA.origProc() == pB.origProc() && pA.origId() < pB.origId());
    }

public:

    TypeName("hertzMindlinPair");

    HertzMindlinPair(const dictionary& dict, CloudType& cloud)
    :
        PairModel<CloudType>(dict, cloud, typeName),
        law_
        (
            this->coeffDict(),
            cloud.constProps().youngsModulus(), cloud.constProps().poissonsRatio(),
            cloud.constProps().youngsModulus(), cloud.constProps().poissonsRatio()
        ),
        demTimeStep_(this->coeffDict().getScalar("demTimeStep"))
    {}

    virtual ~HertzMindlinPair() = default;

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

    virtual void evaluatePair
    (
        typename CloudType::parcelType& pA,
        typename CloudType::parcelType& pB
    ) const
    {
        const vector rAB(pA.position() - pB.position());
        const scalar distance = mag(rAB);
        const scalar RA = 0.5*pA.d();
        const scalar RB = 0.5*pB.d();
        const scalar delta = RA + RB - distance;
        if (delta <= 0)
        {
            return;
        }

        const vector n(rAB/(distance + VSMALL));
        const bool newContact =
            !pA.collisionRecords().checkPairRecord(pB.origProc(), pB.origId());

        vector& xiAB =
            pA.collisionRecords().matchPairRecord(pB.origProc(), pB.origId())
           .collisionData();
        vector& xiBA =
            pB.collisionRecords().matchPairRecord(pA.origProc(), pA.origId())
           .collisionData();

        const pipeCfdDem::contactResult c = pipeCfdDem::pairContact
        (
            law_, delta, n, pA.U(), pB.U(), pA.omega(), pB.omega(), RA, RB,
            pA.mass(), pB.mass(), this->owner().mesh().time().deltaTValue(),
            xiAB
        );
        xiBA = -xiAB;

        pA.f() += c.force;
        pB.f() -= c.force;
        pA.torque() += c.torqueA;
        pB.torque() += c.torqueB;

        const bool referred = pB.cell() < 0;
        auto* counter = counter_.get(this->owner());
        if (counter && newContact && (!referred || before(pA, pB)))
        {
            // the normal impact speed: the approach of A towards B along n (B to A)
            counter->countPair
            (
                pB.position() + (RB - 0.5*delta)*n, -((pA.U() - pB.U()) & n)
            );
        }
    }
};

} // End namespace Foam

#endif
