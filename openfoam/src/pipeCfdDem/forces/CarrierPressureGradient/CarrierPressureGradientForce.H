/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::CarrierPressureGradientForce

Description
    OpenFOAM's pressure-gradient force, rho_c V DU_c/Dt of the carrier's mean
    field, acting on the particle only.  Together with the gravity force's
    buoyancy factor 1 - rho_c/rho_p it stands for the paper's -V grad p
    (Eq. 20) only where the carrier's pressure gradient is its hydrostatic
    part plus its own acceleration: in developed pipe flow DU_c/Dt = 0, and
    the particle does not feel the frictional part of the gradient.

    With this force the solver gives the water the whole -grad p
    (DPMFoam's form, denseParticleFoamLoth/pressureGradientForm.H):
    returning this force to the water as well would count it twice, and
    OpenFOAM's own `pressureGradient` is a coupled force (it enters the
    particle source on the water).  This class computes the same force as a
    non-coupled one.  The paper's form is fullPressureGradient.

    Dictionary:
        carrierPressureGradient
        {
            U           U.water;
        }
\*---------------------------------------------------------------------------*/

#ifndef CarrierPressureGradientForce_H
#define CarrierPressureGradientForce_H

#include "PressureGradientForce.H"

namespace Foam
{

template<class CloudType>
class CarrierPressureGradientForce
:
    public PressureGradientForce<CloudType>
{
public:

    TypeName("carrierPressureGradient");

    CarrierPressureGradientForce
    (
        CloudType& owner,
        const fvMesh& mesh,
        const dictionary& dict
    )
    :
        PressureGradientForce<CloudType>(owner, mesh, dict, typeName)
    {}

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>
        (
            new CarrierPressureGradientForce<CloudType>(*this)
        );
    }

    //- Not returned to the carrier
    virtual forceSuSp calcCoupled
    (
        const typename CloudType::parcelType&,
        const typename CloudType::parcelType::trackingData&,
        const scalar,
        const scalar,
        const scalar,
        const scalar
    ) const
    {
        return forceSuSp(Zero);
    }

    //- rho_c V DU_c/Dt on the particle
    virtual forceSuSp calcNonCoupled
    (
        const typename CloudType::parcelType& p,
        const typename CloudType::parcelType::trackingData& td,
        const scalar dt,
        const scalar mass,
        const scalar Re,
        const scalar muc
    ) const
    {
        return PressureGradientForce<CloudType>::calcCoupled
        (
            p, td, dt, mass, Re, muc
        );
    }
};

} // End namespace Foam

#endif
