/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::LothLiftForce

Description
    Loth lift (Loth 2008; Loth & Dorgan 2009), shear and spin parts added
    (paper Eq. 12 form, docs/models.md, Particle motion):
        F = (pi/8) rho_c d^2 |u_r| [ C_L,omega (u_r x omega_f)/|omega_f|
                                   + C_L,Omega (u_r x Omega_p)/|Omega_p| ],
    omega* = |omega_f| d/|u_r|, Omega* = |Omega_p| d/|u_r|, Re_p = |u_r| d/nu.
    Coefficients: correlations/pipeCorrelations.H.  Inputs and dictionary:
    VorticityLiftForce.H.
\*---------------------------------------------------------------------------*/

#ifndef LothLiftForce_H
#define LothLiftForce_H

#include "VorticityLiftForce.H"
#include "pipeCorrelations.H"

namespace Foam
{

template<class CloudType>
class LothLiftForce
:
    public VorticityLiftForce<CloudType>
{
protected:

    virtual vector lift
    (
        const typename VorticityLiftForce<CloudType>::particleState& s
    ) const
    {
        using namespace pipeCfdDem::correlations;
        const scalar magUr = mag(s.Ur);
        if (magUr < VSMALL)
        {
            return Zero;
        }
        const scalar magOmega = mag(s.omega);
        const scalar magSpin = mag(s.spin);

        vector coeffs(Zero);
        if (magOmega > VSMALL)
        {
            coeffs +=
                lothShearLift(s.Re, magOmega*s.d/magUr)
               *(s.Ur ^ s.omega)/magOmega;
        }
        if (magSpin > VSMALL)
        {
            coeffs +=
                lothSpinLift(s.Re, magSpin*s.d/magUr)*(s.Ur ^ s.spin)/magSpin;
        }
        return constant::mathematical::pi/8*s.rhoc*sqr(s.d)*magUr*coeffs;
    }

public:

    TypeName("LothLift");

    LothLiftForce(CloudType& owner, const fvMesh& mesh, const dictionary& dict)
    :
        VorticityLiftForce<CloudType>(owner, mesh, dict, typeName)
    {}

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>(new LothLiftForce<CloudType>(*this));
    }
};

} // End namespace Foam

#endif
