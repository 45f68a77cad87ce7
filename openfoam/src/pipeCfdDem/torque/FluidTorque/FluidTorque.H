/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::FluidTorque

Description
    The fluid torque on the particle spin (rotational drag, Dennis, Singh &
    Ingham 1980; docs/models.md, Particle motion):
        T_f = (rho_c/2) (d/2)^5 C_R |Omega_rel| Omega_rel,
        Omega_rel = omega_f/2 - Omega_p,  Re_r = |Omega_rel| d^2/nu,
    i.e. T_f = k Omega_rel with k = mu_c d^3 (C_R Re_r)/64 (pi mu d^3 in the
    Stokes range).  Applied in every tracking step of the particle (the
    cloud's postMove hook, after the linear-momentum update) by integrating
    I dOmega_p/dt = T_f exactly for k frozen over the step:
        Omega_rel(t + dt) = Omega_rel(t) exp(-k dt/I),
    which is stable for any step.  The contact torques are integrated by the
    collision model's half steps, so the spin carries both.  Without it the
    spin from collisions never decays and the spin lift is unbounded.

    The fluid vorticity omega_f = curl(U_c) is computed once per cloud
    evolution and interpolated with the cloud's curlUcDt scheme.  When a
    lift force (OpenFOAM's LiftForce and the forces derived from it) has
    registered a field curlUcDt for this evolution (the forces cache their
    fields before the cloud functions), that one is used, computed once
    instead of twice a step; at the first evolution it is checked to equal
    this function's own curl of U exactly (the lift may be set to another
    velocity), and not used if it does not.

    Dictionary (in <cloud>Properties, cloudFunctions):
        fluidTorque
        {
            type        fluidTorque;
            U           U.water;
        }
\*---------------------------------------------------------------------------*/

#ifndef FluidTorque_H
#define FluidTorque_H

#include "CloudFunctionObject.H"
#include "volFields.H"
#include "fvcCurl.H"
#include "interpolation.H"
#include "pipeCorrelations.H"

namespace Foam
{

template<class CloudType>
class FluidTorque
:
    public CloudFunctionObject<CloudType>
{
    //- Name of the carrier velocity field
    const word UName_;

    //- Carrier vorticity of the current evolution (not registered), when no
    //  lift force has registered it
    autoPtr<volVectorField> curlUc_;

    //- Its interpolation to the particles
    autoPtr<interpolation<vector>> curlUcInterp_;

    //- Whether the lift's registered curlUcDt is this curl: -1 not yet
    //  checked, 0 no, 1 yes
    label shareLiftCurl_ = -1;

public:

    TypeName("fluidTorque");

    FluidTorque
    (
        const dictionary& dict,
        CloudType& owner,
        const word& modelName
    )
    :
        CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
        UName_(this->coeffDict().template getOrDefault<word>("U", "U"))
    {}

    FluidTorque(const FluidTorque<CloudType>& ft)
    :
        CloudFunctionObject<CloudType>(ft),
        UName_(ft.UName_)
    {}

    virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
    {
        return autoPtr<CloudFunctionObject<CloudType>>
        (
            new FluidTorque<CloudType>(*this)
        );
    }

    virtual ~FluidTorque() = default;

    //- Nothing to write: the spin is the parcels' angularMomentum field
    virtual void write()
    {}

    //- Vorticity of the carrier for this evolution
    virtual void preEvolve()
    {
        const fvMesh& mesh = this->owner().mesh();
        const volVectorField& Uc =
            mesh.template lookupObject<volVectorField>(UName_);
        const word liftName("curlUcDt");   // LiftForce::cacheFields' field
        const volVectorField* liftCurl =
            mesh.template foundObject<volVectorField>(liftName)
          ? &mesh.template lookupObject<volVectorField>(liftName)
          : nullptr;
        if (liftCurl && shareLiftCurl_ < 0)
        {
            const vectorField own(fvc::curl(Uc)().primitiveField());
            // (no print: the test applications write JSON to the same stream)
            shareLiftCurl_ =
                returnReduce(own == liftCurl->primitiveField(), andOp<bool>());
        }
        if (liftCurl && shareLiftCurl_ == 1)
        {
            curlUc_.clear();
            curlUcInterp_.reset
            (
                interpolation<vector>::New
                (
                    this->owner().solution().interpolationSchemes(),
                    *liftCurl
                ).ptr()
            );
            return;
        }
        curlUc_.reset
        (
            new volVectorField
            (
                IOobject
                (
                    "curlUcDt",
                    mesh.time().timeName(),
                    mesh,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                fvc::curl(Uc)
            )
        );
        curlUcInterp_.reset
        (
            interpolation<vector>::New
            (
                this->owner().solution().interpolationSchemes(),
                curlUc_()
            ).ptr()
        );
    }

    virtual void postEvolve()
    {
        curlUcInterp_.clear();
        curlUc_.clear();
        CloudFunctionObject<CloudType>::postEvolve();
    }

    //- Half the carrier vorticity at the particle (the spin of the fluid
    //  element it sits in); valid during an evolution
    vector halfVorticity(const typename CloudType::parcelType& p) const
    {
        return 0.5*curlUcInterp_->interpolate(p.coordinates(), p.currentTetIndices());
    }

    bool active() const
    {
        return curlUcInterp_.valid();
    }

    //- The angular momentum after dt under T_f = k Omega_rel, k frozen over
    //  the step (the one place of this integration): I Omega_p(t + dt) =
    //  I (omega_f/2 - Omega_rel exp(-k dt/I))
    static vector spunAngularMomentum
    (
        const vector& halfOmega,
        const vector& omega,
        const scalar I,
        const scalar d,
        const scalar rhoc,
        const scalar muc,
        const scalar dt
    )
    {
        const vector OmegaRel(halfOmega - omega);
        const scalar Rer = rhoc*mag(OmegaRel)*sqr(d)/muc;
        const scalar k =
            muc*pow3(d)*pipeCfdDem::correlations::dennisCRRe(Rer)/64;
        return I*(halfOmega - OmegaRel*Foam::exp(-k*dt/I));
    }

    //- Spin the particle under T_f over the tracking step dt
    virtual void postMove
    (
        typename CloudType::parcelType& p,
        const scalar dt,
        const point&,
        bool&
    )
    {
        if (dt <= 0 || !active())
        {
            return;
        }
        const label celli = p.cell();
        p.angularMomentum() = spunAngularMomentum
        (
            halfVorticity(p), p.omega(), p.momentOfInertia(), p.d(),
            this->owner().rho()[celli], this->owner().mu()[celli], dt
        );
    }
};

} // End namespace Foam

#endif
