/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::PipeParcel

Description
    The project's parcel: a layer on OpenFOAM's colliding kinematic parcel
    that hands its sources to the carrier by the divided method (docs/models.md:
    the fluid phase, turbulence modulation, the fluid fraction).  Each parcel keeps the 64-part weights of its cells
    (dividedCoupling::locate): computed with the fluid fraction at the end
    of a CFD step, used by every tracking step of the next one, so the
    fluid fraction, the momentum source and the turbulence sources are
    spread with the same weights.  calc() is OpenFOAM's parcel step with the
    momentum transfer and its implicit coefficient put in the weighted cells
    instead of the parcel's own, the Crowe turbulence sources (docs/models.md, Turbulence modulation)
    accumulated the same way, and optionally (the cloud's solution entry
    fluidForces perCfdStep) the fluid forces evaluated once per CFD step.
    The weights and held forces are not written: a parcel read from a
    restart or arriving from another processor recomputes them.
\*---------------------------------------------------------------------------*/

#ifndef PipeParcel_H
#define PipeParcel_H

#include "particle.H"
#include "DynamicList.H"
#include "dividedCoupling.H"
#include "pipeCorrelations.H"
#include "forceSuSp.H"
#include "Pair.H"
#include "meshTools.H"
#include "Time.H"
#include "wallPolyPatch.H"

namespace Foam
{

template<class ParcelType>
class PipeParcel
:
    public ParcelType
{
    //- Cells (>= 0) or processor faces (-1 - face) of the parts, and weights
    DynamicList<label> partCells_;
    DynamicList<scalar> partWeights_;
    bool partsValid_ = false;

    //- The fluid forces held over a CFD step (fluidForces perCfdStep) and
    //  the CFD step they belong to (-1: none)
    forceSuSp coupledForce_;
    forceSuSp nonCoupledForce_;
    scalar massEff_ = 0;
    label forcesStep_ = -1;

    //- Injection: whether the parcel has been through the injection model's
    //  move (a parcel read from a restart or another processor has), and
    //  the time it enters the pipe, until a tracking step has reached it
    bool injected_ = false;
    scalar entryTime_ = -GREAT;

    //- The flat DEM loop's displacement over the CFD step, tracked through
    //  the mesh once at its end (PipeCloud, demLoop flat)
    vector flatDisplacement_ = Zero;

    //- Whether the cloud's tracking is the flat loop's end-of-step pass
    //  (a cloud type without the flat loop never is)
    template<class TrackCloudType>
    static auto flatTracking(const TrackCloudType& cloud, int)
        -> decltype(cloud.flatTracking())
    {
        return cloud.flatTracking();
    }

    template<class TrackCloudType>
    static bool flatTracking(const TrackCloudType&, long)
    {
        return false;
    }

    //- The flat loop's tracking: the displacement through the mesh, with
    //  the face and patch interactions of KinematicParcel::move (inlet and
    //  outlet removal, processor transfer: the parcel takes the rest of its
    //  displacement along) but no fluid step, which the loop has done.  The
    //  loop's wall, the round pipe or the facets, keeps a bead's centre a
    //  radius inside the mesh wall: a track that reaches a wall face is a DEM
    //  position outside the pipe, which no rebound can mend (the
    //  displacement is fixed: it would hit the face again, forever), so the
    //  run stops there, saying which bead and how fast
    template<class TrackCloudType>
    bool trackFlatDisplacement
    (
        TrackCloudType& cloud,
        typename ParcelType::trackingData& td,
        const scalar trackTime
    )
    {
        typename TrackCloudType::parcelType& p =
            static_cast<typename TrackCloudType::parcelType&>(*this);
        typename TrackCloudType::parcelType::trackingData& ttd =
            static_cast<typename TrackCloudType::parcelType::trackingData&>(td);

        ttd.switchProcessor = false;
        ttd.keepParticle = true;
        if (magSqr(flatDisplacement_) == 0)
        {
            p.stepFraction() = 1;
            return true;
        }
        const vector s = flatDisplacement_;
        while (ttd.keepParticle && !ttd.switchProcessor && p.stepFraction() < 1)
        {
            const scalar f = 1 - p.stepFraction();
            p.trackToFace(f*s - p.deviationFromMeshCentre(), f);
            if (p.onBoundaryFace() && isA<wallPolyPatch>(p.mesh().boundaryMesh()[p.patch()]))
            {
                FatalErrorInFunction
                    << "the flat DEM loop moved parcel " << p.origId()
                    << " by " << s << " m in one CFD step (velocity " << p.U()
                    << " m/s) through the pipe wall, at " << p.position()
                    << " (patch " << p.mesh().boundaryMesh()[p.patch()].name()
                    << "): the particle motion blew up; try a shorter CFD or"
                    << " DEM step" << exit(FatalError);
            }
            if (p.onFace())
            {
                cloud.functions().postFace(p, ttd.keepParticle);
                if (ttd.keepParticle)
                {
                    p.hitFace(s, cloud, ttd);
                }
            }
        }
        if (!ttd.switchProcessor)
        {
            p.age() += trackTime;
            flatDisplacement_ = Zero;
        }
        return ttd.keepParticle;
    }

public:

    typedef typename ParcelType::trackingData trackingData;
    typedef typename ParcelType::constantProperties constantProperties;

    TypeName("PipeParcel");

    AddToPropertyList(ParcelType, "");

    PipeParcel(const polyMesh& mesh, const vector& position, const label celli)
    :
        ParcelType(mesh, position, celli)
    {}

    PipeParcel
    (
        const polyMesh& mesh,
        const barycentric& coordinates,
        const label celli,
        const label tetFacei,
        const label tetPti
    )
    :
        ParcelType(mesh, coordinates, celli, tetFacei, tetPti)
    {}

    PipeParcel
    (
        const polyMesh& mesh,
        Istream& is,
        bool readFields = true,
        bool newFormat = true
    )
    :
        ParcelType(mesh, is, readFields, newFormat),
        injected_(true)
    {
        // A parcel sent to another processor during the flat loop's
        // tracking carries the rest of its displacement (operator<<)
        if (readFields)
        {
            is >> flatDisplacement_;
        }
    }

    PipeParcel(const PipeParcel& p)
    :
        ParcelType(p),
        partCells_(p.partCells_),
        partWeights_(p.partWeights_),
        partsValid_(p.partsValid_),
        coupledForce_(p.coupledForce_),
        nonCoupledForce_(p.nonCoupledForce_),
        massEff_(p.massEff_),
        forcesStep_(p.forcesStep_),
        injected_(p.injected_),
        entryTime_(p.entryTime_),
        flatDisplacement_(p.flatDisplacement_)
    {}

    PipeParcel(const PipeParcel& p, const polyMesh& mesh)
    :
        ParcelType(p, mesh),
        partCells_(p.partCells_),
        partWeights_(p.partWeights_),
        partsValid_(p.partsValid_),
        coupledForce_(p.coupledForce_),
        nonCoupledForce_(p.nonCoupledForce_),
        massEff_(p.massEff_),
        forcesStep_(p.forcesStep_),
        injected_(p.injected_),
        entryTime_(p.entryTime_),
        flatDisplacement_(p.flatDisplacement_)
    {}

    virtual autoPtr<particle> clone() const
    {
        return autoPtr<particle>(new PipeParcel(*this));
    }

    //- The parcel as it moves to another processor: the base parcel's data,
    //  then the flat loop's displacement, which the tracking continues
    //  there (read back by the Istream constructor; a referred parcel of
    //  pairCollision's lists carries it too, as zero)
    friend Ostream& operator<<(Ostream& os, const PipeParcel<ParcelType>& p)
    {
        os  << static_cast<const ParcelType&>(p) << token::SPACE
            << p.flatDisplacement_;
        os.check(FUNCTION_NAME);
        return os;
    }

    virtual autoPtr<particle> clone(const polyMesh& mesh) const
    {
        return autoPtr<particle>(new PipeParcel(*this, mesh));
    }

    class iNew
    {
        const polyMesh& mesh_;
    public:
        iNew(const polyMesh& mesh) : mesh_(mesh) {}
        autoPtr<PipeParcel<ParcelType>> operator()(Istream& is) const
        {
            return autoPtr<PipeParcel<ParcelType>>
            (
                new PipeParcel<ParcelType>(mesh_, is, true)
            );
        }
    };

    //- The parts' cells and weights at the current position
    void updateParts(const pipeCfdDem::dividedCoupling& coupling)
    {
        coupling.locate
        (
            this->position(), 0.5*this->d(), this->cell(), partCells_, partWeights_
        );
        partsValid_ = true;
    }

    const DynamicList<label>& partCells() const { return partCells_; }
    const DynamicList<scalar>& partWeights() const { return partWeights_; }

    //- The CFD step a sub-step belongs to: the time index outside the
    //  cloud's DEM sub-cycling
    static label cfdStepIndex(const Time& time)
    {
        return time.subCycling() ? time.prevTimeState().timeIndex() : time.timeIndex();
    }

    //- Crowe's sources of nParticle particles over dt (docs/models.md,
    //  Turbulence modulation, paper Eqs. 5-9): the k energy
    //  nParticle 3 pi mu d f_p |u - v|^2 dt [J] and the epsilon integrand
    //  nParticle rho_c C'eps3 nu^2 f_p |u - v|^2/d dt, for a carrier
    //  velocity Uc at the particle (with or without the random walk's u',
    //  by the cloud's modulationSlip reading) and particle velocity U
    static Pair<scalar> croweEnergies
    (
        const vector& Uc,
        const vector& U,
        const scalar d,
        const scalar rhoc,
        const scalar muc,
        const scalar nParticle,
        const scalar dt
    )
    {
        const scalar ur2 = magSqr(Uc - U);
        const scalar nuc = muc/rhoc;
        const scalar Rep = Foam::sqrt(ur2)*d/nuc;
        const scalar fp = pipeCfdDem::correlations::croweFp(Rep);
        return Pair<scalar>
        (
            nParticle*3*constant::mathematical::pi*muc*d*fp*ur2*dt,
            nParticle*rhoc*pipeCfdDem::correlations::croweCeps3(Rep)
           *sqr(nuc)*fp*ur2/d*dt
        );
    }

    //- The same at the particle's current velocities, with the slip of the
    //  cloud's modulationSlip reading (meanSlip: without the random walk's
    //  u'; dividedCoupling::modulationMeanSlip)
    Pair<scalar> croweEnergies
    (
        const trackingData& td,
        const scalar nParticle,
        const scalar dt,
        const bool meanSlip
    ) const
    {
        return croweEnergies
        (
            meanSlip ? td.Uc() - this->UTurb() : td.Uc(), this->U(), this->d(),
            td.rhoc(), td.muc(), nParticle, dt
        );
    }

    //- The fluid forces on the parcel as the flat DEM loop holds them over
    //  a CFD step: the carrier at the particle (interpolated and with the
    //  random walk's fluctuation renewed over deltaT, as a tracking step
    //  does), the drag coefficient Sp, the explicit coupled and non-coupled
    //  forces and the effective mass, evaluated for a sub-step dt
    struct heldFluid
    {
        vector Uc;
        vector UcMean;      //!< Uc without the random walk's u'
        scalar rhoc;
        scalar muc;
        scalar Sp;
        vector SuCoupled;
        vector SuNonCoupled;
        scalar massEff;
    };

    template<class TrackCloudType>
    heldFluid holdFluidForces
    (
        TrackCloudType& cloud,
        trackingData& td,
        const scalar deltaT,
        const scalar dt
    )
    {
        typename TrackCloudType::parcelType& p =
            static_cast<typename TrackCloudType::parcelType&>(*this);
        typename TrackCloudType::parcelType::trackingData& ttd =
            static_cast<typename TrackCloudType::parcelType::trackingData&>(td);

        p.setCellValues(cloud, ttd);
        p.calcDispersion(cloud, ttd, deltaT);

        const scalar mass0 = this->mass();
        const scalar Re = this->Re(td);
        const typename TrackCloudType::forceType& forces = cloud.forces();
        const forceSuSp coupled = forces.calcCoupled(p, ttd, dt, mass0, Re, td.muc());
        const forceSuSp nonCoupled =
            forces.calcNonCoupled(p, ttd, dt, mass0, Re, td.muc());

        return heldFluid
        {
            td.Uc(), td.Uc() - this->UTurb(), td.rhoc(), td.muc(),
            coupled.Sp(), coupled.Su(), nonCoupled.Su(),
            forces.massEff(p, ttd, mass0)
        };
    }

    //- The flat loop's hand-over: the time the parcel enters the pipe
    //  (-GREAT once it has), and its displacement to track
    scalar& entryTime() { return entryTime_; }

    //- A parcel added to the cloud by hand, not through an injection model
    //  (whose move records its entry time first), is in the pipe from the
    //  flat loop's first sub-step
    void enterIfAddedByHand()
    {
        if (!injected_)
        {
            injected_ = true;
            entryTime_ = -GREAT;
        }
    }
    void setFlatDisplacement(const vector& s) { flatDisplacement_ = s; }

    //- The carrier sources the flat loop summed over a CFD step, deposited
    //  by the parts (docs/models.md, The fluid fraction)
    template<class TrackCloudType>
    void depositFlatSources
    (
        TrackCloudType& cloud,
        pipeCfdDem::dividedCoupling& coupling,
        const vector& dUTrans,
        const scalar Spu,
        const scalar kEnergy,
        const scalar epsEnergy
    )
    {
        if (!partsValid_)
        {
            updateParts(coupling);
        }
        coupling.depositSources
        (
            partCells_, partWeights_, dUTrans, Spu, kEnergy, epsEnergy,
            cloud.UTrans().field(), cloud.UCoeff().field()
        );
    }

    //- The parcel's tracking (CollidingParcel::move), starting at its
    //  injection time.  v1912's InjectionModel::inject moves a new parcel
    //  over the rest of the CFD step it is injected in, from its injection
    //  time, before adding it to the cloud; the cloud's motion then moves
    //  every parcel over the whole step again, so each injected particle
    //  started up to one CFD step ahead (+1.9 % of the velocity of a bead
    //  settling from rest at 0.01 s).  Here the injection's move only
    //  records the injection time; the DEM sub-steps that end before it
    //  leave the parcel where it is, and the one containing it tracks it
    //  from there (its step fraction set to the part already gone).  The
    //  waiting parcel is in the cloud meanwhile, where the contact search
    //  sees it at its insertion place (chosen free of overlaps).
    template<class TrackCloudType>
    bool move(TrackCloudType& cloud, trackingData& td, const scalar trackTime)
    {
        if (!injected_)
        {
            injected_ = true;
            entryTime_ = cloud.db().time().value() - trackTime;
            td.keepParticle = true;
            td.switchProcessor = false;
            return true;
        }
        if (flatTracking(cloud, 0))
        {
            return trackFlatDisplacement(cloud, td, trackTime);
        }
        if (entryTime_ > -0.5*GREAT)
        {
            // This (sub-)step's interval: the time is at its end
            const scalar end = cloud.db().time().value();
            const scalar start = end - trackTime;
            const scalar tol = 1e-9*trackTime;
            if (entryTime_ >= end - tol)
            {
                td.keepParticle = true;
                td.switchProcessor = false;
                return true;
            }
            if (td.part() == trackingData::tpLinearTrack)
            {
                if (entryTime_ > start + tol)
                {
                    this->stepFraction() = (entryTime_ - start)/trackTime;
                }
                entryTime_ = -GREAT;
            }
            else if (entryTime_ > start + tol)
            {
                // The first half velocity step of the containing sub-step:
                // the parcel has no contact force yet
                td.keepParticle = true;
                td.switchProcessor = false;
                return true;
            }
        }
        return ParcelType::move(cloud, td, trackTime);
    }

    //- OpenFOAM's parcel step (KinematicParcel::calc and calcVelocity: the
    //  fluid forces, the semi-implicit velocity update and the momentum
    //  transfer), with two changes:
    //  - the carrier sources are spread by the parts (docs/models.md, The fluid fraction);
    //  - with fluidForces perCfdStep, the forces (the drag coefficient Sp,
    //    the explicit forces Su, the effective mass) are those evaluated at
    //    the CFD step's first tracking step, as in a CFD-DEM coupling that
    //    hands the fluid forces to the DEM once per CFD step.  The drag stays
    //    implicit in the particle velocity and uses the carrier velocity
    //    (with its random-walk fluctuation) of the current tracking step;
    //    only the coefficients are held over the step, whose 2e-4 s is
    //    1/2700 of a 2 mm bead's response time.
    template<class TrackCloudType>
    void calc(TrackCloudType& cloud, trackingData& td, const scalar dt)
    {
        const bool coupled = cloud.solution().coupled();
        const scalar np0 = this->nParticle();
        const scalar mass0 = this->mass();

        pipeCfdDem::dividedCoupling& coupling =
            pipeCfdDem::dividedCoupling::New(cloud.mesh());

        // Crowe sources (docs/models.md, Turbulence modulation) with the velocities of this step's start
        scalar kEnergy = 0, epsEnergy = 0;
        if (coupled)
        {
            const Pair<scalar> energies =
                croweEnergies(td, np0, dt, coupling.modulationMeanSlip());
            kEnergy = energies.first();
            epsEnergy = energies.second();
        }

        const label step = cfdStepIndex(cloud.db().time());
        if (forcesStep_ != step)
        {
            const typename TrackCloudType::parcelType& p =
                static_cast<const typename TrackCloudType::parcelType&>(*this);
            typename TrackCloudType::parcelType::trackingData& ttd =
                static_cast<typename TrackCloudType::parcelType::trackingData&>(td);
            const scalar Re = this->Re(td);
            const typename TrackCloudType::forceType& forces = cloud.forces();
            coupledForce_ = forces.calcCoupled(p, ttd, dt, mass0, Re, td.muc());
            nonCoupledForce_ =
                forces.calcNonCoupled(p, ttd, dt, mass0, Re, td.muc());
            massEff_ = forces.massEff(p, ttd, mass0);
            if (coupling.fluidForcesPerCfdStep())
            {
                forcesStep_ = step;
            }
        }

        // KinematicParcel::calcVelocity's integration (no implicit
        // non-coupled force)
        const vector acp =
            (coupledForce_.Sp()*td.Uc() + coupledForce_.Su())/massEff_;
        const vector ancp = nonCoupledForce_.Su()/massEff_;
        const scalar bcp = coupledForce_.Sp()/massEff_;
        const vector deltaU =
            cloud.UIntegrator().delta(this->U(), dt, acp + ancp, bcp);
        const vector deltaUcp = deltaU - ancp*dt;
        vector Unew = this->U() + deltaU;
        vector dUTrans = -massEff_*deltaUcp;
        const scalar Spu = dt*coupledForce_.Sp();
        const polyMesh& mesh = cloud.pMesh();
        meshTools::constrainDirection(mesh, mesh.solutionD(), Unew);
        meshTools::constrainDirection(mesh, mesh.solutionD(), dUTrans);
        this->U() = Unew;

        if (coupled)
        {
            if (!partsValid_)
            {
                updateParts(coupling);
            }
            coupling.depositSources
            (
                partCells_, partWeights_, np0*dUTrans, np0*Spu, kEnergy,
                epsEnergy, cloud.UTrans().field(), cloud.UCoeff().field()
            );
        }
    }

};

template<class ParcelType>
string PipeParcel<ParcelType>::propertyList_ = PipeParcel<ParcelType>::propertyList();

} // End namespace Foam

#endif
