/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::VorticityLiftForce

Description
    Base of the project's lift forces: gathers, per particle, the slip
    velocity u_r = U_c - U_p, the fluid vorticity omega_f (OpenFOAM's
    LiftForce: curl of U interpolated with the cloud's curlUcDt scheme) and
    the particle spin Omega_p (the colliding parcel's angular velocity), and
    returns the explicit force that a derived model's lift() computes from
    them.  A new lift model is one class with lift(), one registration line
    in makePipeParticleForces.C and one test.

    Dictionary of every derived model:
        <model>
        {
            U           U.water;    // carrier velocity (its curl is omega_f)
        }
\*---------------------------------------------------------------------------*/

#ifndef VorticityLiftForce_H
#define VorticityLiftForce_H

#include "LiftForce.H"

namespace Foam
{

template<class CloudType>
class VorticityLiftForce
:
    public LiftForce<CloudType>
{
public:

    //- What a lift model sees of one particle
    struct particleState
    {
        vector Ur;      //!< slip velocity U_c - U_p
        vector omega;   //!< fluid vorticity at the particle
        vector spin;    //!< particle angular velocity
        scalar d;
        scalar rhoc;
        scalar muc;
        scalar Re;      //!< rho_c |u_r| d/mu_c
    };

protected:

    //- The lift force on one particle [N]
    virtual vector lift(const particleState& s) const = 0;

public:

    VorticityLiftForce
    (
        CloudType& owner,
        const fvMesh& mesh,
        const dictionary& dict,
        const word& forceType
    )
    :
        LiftForce<CloudType>(owner, mesh, dict, forceType)
    {}

    VorticityLiftForce(const VorticityLiftForce<CloudType>& lf)
    :
        LiftForce<CloudType>(lf)
    {}

    virtual ~VorticityLiftForce() = default;

    virtual forceSuSp calcCoupled
    (
        const typename CloudType::parcelType& p,
        const typename CloudType::parcelType::trackingData& td,
        const scalar dt,
        const scalar mass,
        const scalar Re,
        const scalar muc
    ) const
    {
        const particleState s
        {
            td.Uc() - p.U(),
            this->curlUcInterp().interpolate
            (
                p.coordinates(),
                p.currentTetIndices()
            ),
            p.omega(),
            p.d(),
            td.rhoc(),
            muc,
            Re
        };
        forceSuSp value(Zero);
        value.Su() = lift(s);
        return value;
    }
};

} // End namespace Foam

#endif
