/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::SlabSampler

Description
    Particle data in a thin slab zMin <= z <= zMax (round the profile plane),
    written every `interval` seconds of simulated time, so that the particle
    profiles need no full cloud output (docs/models.md, The case).  The master writes
        postProcessing/lagrangian/<cloud>/<name>/<time>/particles.dat
    with one line per particle: x y z Ux Uy Uz d.

    Dictionary (in <cloud>Properties, cloudFunctions):
        slabSampler
        {
            type        slabSampler;
            zMin        2.19;
            zMax        2.21;
            interval    0.05;
        }
\*---------------------------------------------------------------------------*/

#ifndef SlabSampler_H
#define SlabSampler_H

#include "CloudFunctionObject.H"
#include "OFstream.H"
#include "FixedList.H"

namespace Foam
{

template<class CloudType>
class SlabSampler
:
    public CloudFunctionObject<CloudType>
{
    const scalar zMin_;
    const scalar zMax_;
    const scalar interval_;

    //- Whether the step that ended at time t closes a sampling interval
    bool sampleNow() const
    {
        const Time& time = this->owner().time();
        const scalar t = time.value();
        const scalar dt = time.deltaTValue();
        const label k = label(std::floor(t/interval_ + 0.5));
        return k > 0 && mag(t - k*interval_) < 0.5*dt;
    }

public:

    TypeName("slabSampler");

    SlabSampler(const dictionary& dict, CloudType& owner, const word& modelName)
    :
        CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
        zMin_(this->coeffDict().getScalar("zMin")),
        zMax_(this->coeffDict().getScalar("zMax")),
        interval_(this->coeffDict().getScalar("interval"))
    {
        if (zMax_ <= zMin_ || interval_ <= 0)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "need zMin < zMax and interval > 0; got zMin " << zMin_
                << ", zMax " << zMax_ << ", interval " << interval_
                << exit(FatalIOError);
        }
    }

    SlabSampler(const SlabSampler<CloudType>& s)
    :
        CloudFunctionObject<CloudType>(s),
        zMin_(s.zMin_),
        zMax_(s.zMax_),
        interval_(s.interval_)
    {}

    virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
    {
        return autoPtr<CloudFunctionObject<CloudType>>
        (
            new SlabSampler<CloudType>(*this)
        );
    }

    virtual ~SlabSampler() = default;

    virtual void postEvolve()
    {
        if (sampleNow())
        {
            typedef FixedList<scalar, 7> row;
            DynamicList<row> local;
            for (const typename CloudType::parcelType& p : this->owner())
            {
                const point x(p.position());
                if (x.z() >= zMin_ && x.z() <= zMax_)
                {
                    const vector& U = p.U();
                    local.append(row({x.x(), x.y(), x.z(), U.x(), U.y(), U.z(), p.d()}));
                }
            }
            List<List<row>> all(Pstream::nProcs());
            all[Pstream::myProcNo()] = local;
            Pstream::gatherList(all);
            if (Pstream::master())
            {
                const fileName dir(this->outputDir()/this->owner().time().timeName());
                mkDir(dir);
                OFstream os(dir/"particles.dat");
                os.precision(10);
                os  << "# Particles with " << zMin_ << " <= z <= " << zMax_
                    << " m (pipeCfdDem slabSampler)" << nl
                    << "# x y z Ux Uy Uz d" << nl;
                for (const auto& procRows : all)
                {
                    for (const row& q : procRows)
                    {
                        forAll(q, k)
                        {
                            os << (k ? " " : "") << q[k];
                        }
                        os << nl;
                    }
                }
            }
        }
        CloudFunctionObject<CloudType>::postEvolve();
    }

    //- Nothing at write times: the samples are written every interval
    virtual void write()
    {}
};

} // End namespace Foam

#endif
