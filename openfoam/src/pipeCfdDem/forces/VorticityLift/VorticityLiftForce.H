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

    Which slip the lift sees is a reading the paper leaves open
    (docs/models.md, Readings of the lift).  `slip instantaneous` (the
    default) takes the carrier velocity the particle sees, the random walk's
    u' included, as every other force does: the paper's text after Eq. 24
    says the instantaneous velocity is used in all the models.  `slip mean`
    takes the mean carrier velocity at the particle (u' removed), and Re_p
    from that slip.

    Dictionary of every derived model:
        <model>
        {
            U           U.water;        // carrier velocity (its curl is omega_f)
            slip        instantaneous;  // or mean
        }
\*---------------------------------------------------------------------------*/

#ifndef VorticityLiftForce_H
#define VorticityLiftForce_H

#include "LiftForce.H"
#include "readChoice.H"

namespace Foam
{

template<class CloudType>
class VorticityLiftForce
:
    public LiftForce<CloudType>
{
    //- slip mean: the mean carrier velocity, without the random walk's u'
    bool meanSlip_;

    static bool readMeanSlip(const dictionary& coeffs)
    {
        return pipeCfdDem::readChoice
        (
            coeffs, "slip", {"instantaneous", "mean"}, "instantaneous"
        ) == "mean";
    }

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
        LiftForce<CloudType>(owner, mesh, dict, forceType),
        meanSlip_(readMeanSlip(this->coeffs()))
    {}

    VorticityLiftForce(const VorticityLiftForce<CloudType>& lf)
    :
        LiftForce<CloudType>(lf),
        meanSlip_(lf.meanSlip_)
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
        // td.Uc() holds the random walk's u' (KinematicParcel::calcDispersion);
        // Re is the drag's, from that instantaneous slip
        const vector Ur =
            meanSlip_ ? td.Uc() - p.UTurb() - p.U() : td.Uc() - p.U();
        const particleState s
        {
            Ur,
            this->curlUcInterp().interpolate
            (
                p.coordinates(),
                p.currentTetIndices()
            ),
            p.omega(),
            p.d(),
            td.rhoc(),
            muc,
            meanSlip_ ? p.Re(td.rhoc(), p.U(), td.Uc() - p.UTurb(), p.d(), muc) : Re
        };
        forceSuSp value(Zero);
        value.Su() = lift(s);
        return value;
    }
};

} // End namespace Foam

#endif
