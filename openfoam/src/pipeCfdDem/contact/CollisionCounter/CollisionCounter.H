/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::CollisionCounter

Description
    Counts collisions (paper Figs. 4, 8, 12; docs/models.md, Contacts): one per complete
    impact, counted by the contact models (hertzMindlinPair,
    hertzMindlinWall) when a contact begins, i.e. when a pair's overlap
    first becomes positive, particle-particle and particle-wall separately,
    in the window zMin <= z <= zMax of the contact point and in the whole
    pipe.  A pair across a processor boundary is evaluated on both
    processors and counted on one (the contact models' rule).

    Writes, on the master, one line per CFD step to
        postProcessing/lagrangian/<cloud>/<name>/<startTime>/collisions.dat
    with the counts of that step:
        time  ppWindow  pwWindow  ppAll  pwAll
    pycase bins them into results/collisions.csv.  A restart opens a new
    <startTime> folder; pycase lets the later one win where they overlap.

    Dictionary (in <cloud>Properties, cloudFunctions):
        collisionCounter
        {
            type    collisionCounter;
            zMin    1.7;
            zMax    2.2;
        }
\*---------------------------------------------------------------------------*/

#ifndef CollisionCounter_H
#define CollisionCounter_H

#include "CloudFunctionObject.H"
#include "OFstream.H"

namespace Foam
{

template<class CloudType>
class CollisionCounter
:
    public CloudFunctionObject<CloudType>
{
    const scalar zMin_;
    const scalar zMax_;

    //- Counts of the current CFD step on this processor
    label ppWindow_ = 0;
    label pwWindow_ = 0;
    label ppAll_ = 0;
    label pwAll_ = 0;

    //- Totals since the start of this run (all processors)
    label ppWindowTotal_ = 0;
    label pwWindowTotal_ = 0;

    autoPtr<OFstream> file_;

    bool inWindow(const point& c) const
    {
        return c.z() >= zMin_ && c.z() <= zMax_;
    }

public:

    TypeName("collisionCounter");

    CollisionCounter
    (
        const dictionary& dict,
        CloudType& owner,
        const word& modelName
    )
    :
        CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
        zMin_(this->coeffDict().getScalar("zMin")),
        zMax_(this->coeffDict().getScalar("zMax"))
    {
        if (zMax_ < zMin_)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "zMax " << zMax_ << " < zMin " << zMin_
                << exit(FatalIOError);
        }
    }

    CollisionCounter(const CollisionCounter<CloudType>& cc)
    :
        CloudFunctionObject<CloudType>(cc),
        zMin_(cc.zMin_),
        zMax_(cc.zMax_)
    {}

    virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
    {
        return autoPtr<CloudFunctionObject<CloudType>>
        (
            new CollisionCounter<CloudType>(*this)
        );
    }

    virtual ~CollisionCounter() = default;

    //- A particle-particle contact began at contact point c
    void countPair(const point& c)
    {
        ++ppAll_;
        if (inWindow(c))
        {
            ++ppWindow_;
        }
    }

    //- A particle-wall contact began at contact point c
    void countWall(const point& c)
    {
        ++pwAll_;
        if (inWindow(c))
        {
            ++pwWindow_;
        }
    }

    //- The step's counts, summed over processors, to the file
    virtual void postEvolve()
    {
        labelList counts({ppWindow_, pwWindow_, ppAll_, pwAll_});
        reduce(counts, sumOp<labelList>());
        ppWindow_ = pwWindow_ = ppAll_ = pwAll_ = 0;
        ppWindowTotal_ += counts[0];
        pwWindowTotal_ += counts[1];

        if (Pstream::master())
        {
            if (!file_.valid())
            {
                const fileName dir
                (
                    this->outputDir()/this->owner().time().timeName()
                );
                mkDir(dir);
                file_.reset(new OFstream(dir/"collisions.dat"));
                file_()
                    << "# Collisions counted in each CFD step (pipeCfdDem"
                    << " collisionCounter); window " << zMin_ << " <= z <= "
                    << zMax_ << " m" << nl
                    << "# time ppWindow pwWindow ppAll pwAll" << nl;
            }
            file_()
                << this->owner().time().timeName() << ' ' << counts[0] << ' '
                << counts[1] << ' ' << counts[2] << ' ' << counts[3] << endl;
        }
        Info<< "    Collisions in z " << zMin_ << "-" << zMax_
            << " m: particle-particle " << counts[0] << ", particle-wall "
            << counts[1] << " (run totals " << ppWindowTotal_ << ", "
            << pwWindowTotal_ << ")" << endl;

        CloudFunctionObject<CloudType>::postEvolve();
    }

    //- Nothing to write at write times: the file is written every step
    virtual void write()
    {}
};


//- A contact model's link to the cloud's collision counter: found among the
//  cloud functions on first use (they are built after the collision model),
//  nullptr when the cloud has none
template<class CloudType>
class collisionCounterLink
{
public:

    typedef CollisionCounter<typename CloudType::kinematicCloudType> counterType;

private:

    mutable counterType* counter_ = nullptr;
    mutable bool searched_ = false;

public:

    counterType* get(const CloudType& cloud) const
    {
        if (!searched_)
        {
            auto& functions = const_cast<CloudType&>(cloud).functions();
            forAll(functions, i)
            {
                counter_ = dynamic_cast<counterType*>(&functions[i]);
                if (counter_)
                {
                    break;
                }
            }
            searched_ = true;
        }
        return counter_;
    }
};

} // End namespace Foam

#endif
