/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::PipeInletInjection

Description
    Particles injected over the pipe's inlet section (docs/models.md, The case) at the
    exact number rate N (1/s): after time t since the start of injection,
    floor(N t) particles have been inserted, never one overlapping another.

    Each particle is placed at a uniformly random point of the disc of
    radius insertionRadius (pycase: the wall polygon's inscribed radius
    minus d/2, so it does not touch the wall) on the plane d/2 (1 + gap)
    inside the inlet, and rejected if at any time of the step it would come
    closer than (d + d_j)/2 (1 + gap) to any particle j near the inlet,
    those of previous steps (gathered from all processors) and those of
    this step.  A new particle waits at its insertion place until its
    pseudo injection time t_inj within the step (PipeParcel::move: the
    contact search sees it there), then moves at U0; a particle of an
    earlier step moves at its velocity of the step's start.  Each pair's
    separation is then piecewise linear in time, with kinks at the two
    entry times, and its minimum over the step is the test.  Checking the
    step's end alone let a particle enter on top of one waiting at the inlet
    with a CFD step longer than d/U0 (0.44 ms for 2 mm at 4.5 m/s): at 1e-3
    s the pair flew apart at 13-30 m/s.
    A particle that finds no free place in maxAttempts draws waits for the
    next step: the count is kept against floor(N t), so the rate is exact
    over time and the deficit is carried, reported in the log.

    The random draws come from a generator seeded with `seed` (and the time
    index, so that a restart does not repeat the first draws), identical on
    every processor: all of them place the same particle, and the one that
    holds the position inserts it.  Particles enter with velocity U0.
    The solids volume placed in each step is recorded as
    "<cloud>:injectedSolids" (pipeCfdDem::injectedSolids) for the carrier's
    inlet condition, solidsDisplacingInletVelocity.

    Dictionary (injectionModels):
        inletInjection
        {
            type            pipeInletInjection;
            patch           inlet;
            parcelBasisType fixed;
            nParticle       1;
            massTotal       0;
            SOI             0;
            duration        1e6;
            particlesPerSecond 19490.3;
            U0              (0 0 4.5);
            diameter        0.002;
            insertionRadius 0.01414;
            seed            1;
            gap             1e-3;
            maxAttempts     1000;      // optional
        }
\*---------------------------------------------------------------------------*/

#ifndef PipeInletInjection_H
#define PipeInletInjection_H

#include "InjectionModel.H"
#include "injectedSolids.H"
#include "Random.H"
#include "allGathered.H"
#include "mathematicalConstants.H"

namespace Foam
{

template<class CloudType>
class PipeInletInjection
:
    public InjectionModel<CloudType>
{
    const word patchName_;
    const scalar duration_;
    const scalar particlesPerSecond_;
    const vector U0_;
    const scalar diameter_;
    const scalar insertionRadius_;
    const label seed_;
    const scalar gap_;
    const label maxAttempts_;

    //- Inlet centre, inward unit normal and two in-plane unit vectors
    point centre_;
    vector normal_;
    vector e1_;
    vector e2_;

    Random rnd_;

    //- Particles near the inlet this step, all processors, as paths over
    //  the step: at c until the entry time, then moving at w (for those of
    //  earlier steps: c at the step's start, entering then, w their
    //  velocity; for this step's: their insertion place, t_inj and U0)
    DynamicList<point> nearCentres_;
    DynamicList<scalar> nearEntries_;
    DynamicList<vector> nearVelocities_;
    DynamicList<scalar> nearDiameters_;

    //- Particles that found no place this step
    label deferred_ = 0;

    void setInletGeometry()
    {
        const polyMesh& mesh = this->owner().mesh();
        const label patchi = mesh.boundaryMesh().findPatchID(patchName_);
        if (patchi < 0)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "No patch " << patchName_ << " in the mesh"
                << exit(FatalIOError);
        }
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        vector areaSum(sum(pp.faceAreas()));
        scalar magArea(sum(mag(pp.faceAreas())));
        vector firstMoment(sum(mag(pp.faceAreas())*pp.faceCentres()));
        reduce(areaSum, sumOp<vector>());
        reduce(magArea, sumOp<scalar>());
        reduce(firstMoment, sumOp<vector>());
        centre_ = firstMoment/magArea;
        normal_ = -areaSum/mag(areaSum);    // face areas point out
        const vector ref(mag(normal_.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0));
        e1_ = normalised(normal_ ^ ref);
        e2_ = normal_ ^ e1_;
    }

    //- Gather the particles within reach of the insertion plane and of the
    //  paths the new ones take over the step (up to 2 |U0| dt beyond it)
    void gatherNearInlet()
    {
        const Time& time = this->owner().db().time();
        const scalar reach =
            2*diameter_*(1 + gap_) + 2*mag(U0_)*time.deltaTValue();
        DynamicList<point> centres;
        DynamicList<vector> velocities;
        DynamicList<scalar> diameters;
        for (const typename CloudType::parcelType& p : this->owner())
        {
            const point x(p.position());
            if (((x - centre_) & normal_) < reach + p.d())
            {
                centres.append(x);
                velocities.append(p.U());
                diameters.append(p.d());
            }
        }
        const List<List<point>> allCentres(pipeCfdDem::allGathered<List<point>>(centres));
        const List<List<vector>> allVelocities
        (
            pipeCfdDem::allGathered<List<vector>>(velocities)
        );
        const List<List<scalar>> allDiameters
        (
            pipeCfdDem::allGathered<List<scalar>>(diameters)
        );
        nearCentres_.clear();
        nearEntries_.clear();
        nearVelocities_.clear();
        nearDiameters_.clear();
        const scalar stepStart = time.value() - time.deltaTValue();
        forAll(allCentres, proci)
        {
            nearCentres_.append(allCentres[proci]);
            nearVelocities_.append(allVelocities[proci]);
            nearDiameters_.append(allDiameters[proci]);
            nearEntries_.append(List<scalar>(allCentres[proci].size(), stepStart));
        }
    }

    //- The smallest squared separation over [t0, t1] of two paths, each at
    //  its point c until its entry time and moving at w after it: linear
    //  between the kinks, its minimum on each piece at the clipped
    //  stationary point of |a + b s|^2, s = -a.b/|b|^2
    static scalar closestSqr
    (
        const point& cA, const scalar eA, const vector& wA,
        const point& cB, const scalar eB, const vector& wB,
        const scalar t0, const scalar t1
    )
    {
        auto at = [](const point& c, const scalar e, const vector& w, const scalar t)
        {
            return c + w*max(t - e, scalar(0));
        };
        scalar kinks[4] =
        {
            t0, min(max(min(eA, eB), t0), t1), min(max(max(eA, eB), t0), t1), t1
        };
        scalar smallest = GREAT;
        for (label k = 0; k < 3; ++k)
        {
            const scalar span = kinks[k + 1] - kinks[k];
            const vector a(at(cA, eA, wA, kinks[k]) - at(cB, eB, wB, kinks[k]));
            if (span <= 0)
            {
                smallest = min(smallest, magSqr(a));
                continue;
            }
            const scalar mid = kinks[k] + 0.5*span;
            const vector b((mid > eA ? wA : Zero) - (mid > eB ? wB : Zero));
            const scalar bb = magSqr(b);
            const scalar s = bb > 0 ? min(max(-(a & b)/bb, scalar(0)), span) : 0;
            smallest = min(smallest, magSqr(a + s*b));
        }
        return smallest;
    }

    //- Whether a particle inserted at x, entering at timeInj, comes closer
    //  to a near particle than the clearance at any time of the step
    bool overlapsAny(const point& x, const scalar timeInj) const
    {
        const Time& time = this->owner().db().time();
        const scalar t1 = time.value();
        const scalar t0 = t1 - time.deltaTValue();
        forAll(nearCentres_, j)
        {
            const scalar minDistance =
                0.5*(diameter_ + nearDiameters_[j])*(1 + gap_);
            if
            (
                closestSqr
                (
                    x, timeInj, U0_,
                    nearCentres_[j], nearEntries_[j], nearVelocities_[j],
                    t0, t1
                ) < sqr(minDistance)
            )
            {
                return true;
            }
        }
        return false;
    }

public:

    TypeName("pipeInletInjection");

    PipeInletInjection
    (
        const dictionary& dict,
        CloudType& owner,
        const word& modelName
    )
    :
        InjectionModel<CloudType>(dict, owner, modelName, typeName),
        patchName_(this->coeffDict().getWord("patch")),
        duration_(this->coeffDict().getScalar("duration")),
        particlesPerSecond_(this->coeffDict().getScalar("particlesPerSecond")),
        U0_(this->coeffDict().template get<vector>("U0")),
        diameter_(this->coeffDict().getScalar("diameter")),
        insertionRadius_(this->coeffDict().getScalar("insertionRadius")),
        seed_(this->coeffDict().template get<label>("seed")),
        gap_(this->coeffDict().getScalar("gap")),
        maxAttempts_(this->coeffDict().template getOrDefault<label>("maxAttempts", 1000)),
        rnd_(seed_ + owner.db().time().timeIndex())
    {
        if (particlesPerSecond_ < 0 || diameter_ <= 0 || insertionRadius_ <= 0)
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "particlesPerSecond " << particlesPerSecond_ << ", diameter "
                << diameter_ << ", insertionRadius " << insertionRadius_
                << ": need particlesPerSecond >= 0, diameter > 0,"
                << " insertionRadius > 0" << exit(FatalIOError);
        }
        setInletGeometry();
        const scalar Vp = constant::mathematical::pi/6*pow3(diameter_);
        this->volumeTotal_ = particlesPerSecond_*duration_*Vp;
    }

    PipeInletInjection(const PipeInletInjection<CloudType>& im)
    :
        InjectionModel<CloudType>(im),
        patchName_(im.patchName_),
        duration_(im.duration_),
        particlesPerSecond_(im.particlesPerSecond_),
        U0_(im.U0_),
        diameter_(im.diameter_),
        insertionRadius_(im.insertionRadius_),
        seed_(im.seed_),
        gap_(im.gap_),
        maxAttempts_(im.maxAttempts_),
        centre_(im.centre_),
        normal_(im.normal_),
        e1_(im.e1_),
        e2_(im.e2_),
        rnd_(im.rnd_)
    {}

    virtual autoPtr<InjectionModel<CloudType>> clone() const
    {
        return autoPtr<InjectionModel<CloudType>>
        (
            new PipeInletInjection<CloudType>(*this)
        );
    }

    virtual ~PipeInletInjection() = default;

    virtual void updateMesh()
    {
        setInletGeometry();
    }

    virtual scalar timeEnd() const
    {
        return this->SOI_ + duration_;
    }

    //- floor(N t1) minus those inserted so far (t1 since SOI)
    virtual label parcelsToInject(const scalar, const scalar time1)
    {
        const scalar t = min(time1, duration_);
        if (t <= 0)
        {
            return 0;
        }
        const label due = label(std::floor(particlesPerSecond_*t*(1 + 1e-12)));
        const label n = max(due - this->parcelsAddedTotal_, label(0));
        deferred_ = 0;
        return n;
    }

    virtual scalar volumeToInject(const scalar time0, const scalar time1)
    {
        const scalar t0 = max(min(time0, duration_), scalar(0));
        const scalar t1 = max(min(time1, duration_), scalar(0));
        return particlesPerSecond_*(t1 - t0)
           *constant::mathematical::pi/6*pow3(diameter_);
    }

    virtual void setPositionAndCell
    (
        const label parcelI,
        const label nParcels,
        const scalar timeInj,
        vector& position,
        label& cellOwner,
        label& tetFacei,
        label& tetPti
    )
    {
        if (parcelI == 0)
        {
            gatherNearInlet();
        }
        cellOwner = -1;
        tetFacei = -1;
        tetPti = -1;
        if (deferred_ > 0)
        {
            // The section was full for an earlier particle of this step
            ++deferred_;
        }
        else
        {
            const point plane
            (
                centre_ + 0.5*diameter_*(1 + gap_)*normal_
            );
            bool placed = false;
            for (label attempt = 0; attempt < maxAttempts_ && !placed; ++attempt)
            {
                const scalar r = insertionRadius_*Foam::sqrt(rnd_.sample01<scalar>());
                const scalar theta =
                    constant::mathematical::twoPi*rnd_.sample01<scalar>();
                const point x
                (
                    plane + r*(Foam::cos(theta)*e1_ + Foam::sin(theta)*e2_)
                );
                if (!overlapsAny(x, timeInj))
                {
                    position = x;
                    placed = true;
                }
            }
            if (placed)
            {
                nearCentres_.append(position);
                nearEntries_.append(timeInj);
                nearVelocities_.append(U0_);
                nearDiameters_.append(diameter_);
                this->findCellAtPosition(cellOwner, tetFacei, tetPti, position, false);
                if (cellOwner >= 0)
                {
                    // The carrier's inlet lets in this much less water now
                    // (solidsDisplacingInletVelocity)
                    pipeCfdDem::injectedSolids::New
                    (
                        this->owner().name() + ":injectedSolids",
                        this->owner().mesh()
                    ).add(constant::mathematical::pi/6*pow3(diameter_));
                }
            }
            else
            {
                deferred_ = 1;
            }
        }
        if (parcelI == nParcels - 1 && deferred_ > 0)
        {
            Info<< "    " << type() << ": no free place for " << deferred_
                << " of " << nParcels << " particles this step; they wait for"
                << " the next" << endl;
        }
    }

    virtual void setProperties
    (
        const label,
        const label,
        const scalar,
        typename CloudType::parcelType& parcel
    )
    {
        parcel.U() = U0_;
        parcel.d() = diameter_;
    }

    virtual bool fullyDescribed() const
    {
        return false;
    }

    virtual bool validInjection(const label)
    {
        return true;
    }
};

} // End namespace Foam

#endif
