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

    Each counted contact also gives its normal impact speed, the approach
    speed along the contact normal as the overlap begins.  A contact start
    is not always an impact: a bead resting on or chattering along the wall
    starts contacts at a few mm/s.  So the window's contacts are also
    counted above impactSpeed (pycase sets the speed of a bead's impact
    Stokes number 10, below which a bead in a liquid does not rebound;
    docs/models.md, Contacts) and binned by impact speed.

    Writes, on the master, one line per CFD step to
        postProcessing/lagrangian/<cloud>/<name>/<startTime>/collisions.dat
    with the counts of that step:
        time  ppWindow  pwWindow  ppAll  pwAll  ppWindowImpacts
        pwWindowImpacts  ppBin_0 .. ppBin_n-1  pwBin_0 .. pwBin_n-1
    (bin i holds window contacts of speed in [edge_i, edge_i+1), the last
    those from its edge on; the header lists the edges).  pycase bins them
    into results/collisions.csv.  A restart opens a new <startTime> folder;
    pycase lets the later one win where they overlap.

    Dictionary (in <cloud>Properties, cloudFunctions):
        collisionCounter
        {
            type            collisionCounter;
            zMin            1.7;
            zMax            2.2;
            impactSpeed     0.018;      // m/s (default 0: every contact)
            impactSpeedEdges (0 0.001 0.01 0.1 1);  // m/s, rising (default)
        }
\*---------------------------------------------------------------------------*/

#ifndef CollisionCounter_H
#define CollisionCounter_H

#include "CloudFunctionObject.H"
#include "OFstream.H"
#include "findCloudFunction.H"

namespace Foam
{

template<class CloudType>
class CollisionCounter
:
    public CloudFunctionObject<CloudType>
{
    const scalar zMin_;
    const scalar zMax_;
    const scalar impactSpeed_;
    const scalarList edges_;

    //- Counts of the current CFD step on this processor
    label ppWindow_ = 0;
    label pwWindow_ = 0;
    label ppAll_ = 0;
    label pwAll_ = 0;
    label ppWindowImpacts_ = 0;
    label pwWindowImpacts_ = 0;
    labelList ppBins_;
    labelList pwBins_;

    //- Totals since the start of this run (all processors)
    label ppWindowTotal_ = 0;
    label pwWindowTotal_ = 0;

    autoPtr<OFstream> file_;

    bool inWindow(const point& c) const
    {
        return c.z() >= zMin_ && c.z() <= zMax_;
    }

    //- The bin of an impact speed (below the first edge: the first bin)
    label bin(const scalar speed) const
    {
        label i = 0;
        while (i + 1 < edges_.size() && speed >= edges_[i + 1])
        {
            ++i;
        }
        return i;
    }

    void countWindow(const scalar speed, label& impacts, labelList& bins)
    {
        if (speed > impactSpeed_)
        {
            ++impacts;
        }
        ++bins[bin(speed)];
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
        zMax_(this->coeffDict().getScalar("zMax")),
        impactSpeed_
        (
            this->coeffDict().template getOrDefault<scalar>("impactSpeed", 0)
        ),
        edges_
        (
            this->coeffDict().template getOrDefault<scalarList>
            (
                "impactSpeedEdges", scalarList({0, 0.001, 0.01, 0.1, 1})
            )
        ),
        ppBins_(edges_.size(), 0),
        pwBins_(edges_.size(), 0)
    {
        if (zMax_ < zMin_)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "zMax " << zMax_ << " < zMin " << zMin_
                << exit(FatalIOError);
        }
        bool rising = !edges_.empty();
        for (label i = 1; i < edges_.size(); ++i)
        {
            rising = rising && edges_[i] > edges_[i - 1];
        }
        if (!rising)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "impactSpeedEdges " << edges_
                << ": expected one or more rising speeds (m/s)"
                << exit(FatalIOError);
        }
    }

    CollisionCounter(const CollisionCounter<CloudType>& cc)
    :
        CloudFunctionObject<CloudType>(cc),
        zMin_(cc.zMin_),
        zMax_(cc.zMax_),
        impactSpeed_(cc.impactSpeed_),
        edges_(cc.edges_),
        ppBins_(cc.ppBins_.size(), 0),
        pwBins_(cc.pwBins_.size(), 0)
    {}

    virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
    {
        return autoPtr<CloudFunctionObject<CloudType>>
        (
            new CollisionCounter<CloudType>(*this)
        );
    }

    virtual ~CollisionCounter() = default;

    //- A particle-particle contact began at contact point c, the two
    //  approaching at the normal speed `speed`
    void countPair(const point& c, const scalar speed)
    {
        ++ppAll_;
        if (inWindow(c))
        {
            ++ppWindow_;
            countWindow(speed, ppWindowImpacts_, ppBins_);
        }
    }

    //- A particle-wall contact began at contact point c, the particle
    //  approaching the wall at the normal speed `speed`
    void countWall(const point& c, const scalar speed)
    {
        ++pwAll_;
        if (inWindow(c))
        {
            ++pwWindow_;
            countWindow(speed, pwWindowImpacts_, pwBins_);
        }
    }

    //- The step's counts, summed over processors, to the file
    virtual void postEvolve()
    {
        labelList counts
        (
            {ppWindow_, pwWindow_, ppAll_, pwAll_, ppWindowImpacts_, pwWindowImpacts_}
        );
        counts.append(ppBins_);
        counts.append(pwBins_);
        reduce(counts, sumOp<labelList>());
        ppWindow_ = pwWindow_ = ppAll_ = pwAll_ = 0;
        ppWindowImpacts_ = pwWindowImpacts_ = 0;
        ppBins_ = 0;
        pwBins_ = 0;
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
                    << "# impactSpeed " << impactSpeed_ << " m/s" << nl
                    << "# impactSpeedEdges";
                for (const scalar e : edges_)
                {
                    file_() << ' ' << e;
                }
                file_()
                    << nl << "# time ppWindow pwWindow ppAll pwAll"
                    << " ppWindowImpacts pwWindowImpacts ppBins pwBins" << nl;
            }
            file_() << this->owner().time().timeName();
            for (const label n : counts)
            {
                file_() << ' ' << n;
            }
            file_() << endl;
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
            counter_ = pipeCfdDem::findCloudFunction<counterType>(cloud);
            searched_ = true;
        }
        return counter_;
    }
};

} // End namespace Foam

#endif
