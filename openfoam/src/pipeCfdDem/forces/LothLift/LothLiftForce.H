/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::LothLiftForce

Description
    Loth lift (Loth 2008; Loth & Dorgan 2009), shear and spin parts added
    (paper Eq. 12 form, PHYSICS.md 2):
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
        const vector& Ur,
        const vector& omega,
        const vector& spin,
        const scalar d,
        const scalar rhoc,
        const scalar muc,
        const scalar Re
    ) const
    {
        using namespace pipeCfdDem::correlations;
        const scalar magUr = mag(Ur);
        if (magUr < VSMALL)
        {
            return Zero;
        }
        const scalar magOmega = mag(omega);
        const scalar magSpin = mag(spin);

        vector coeffs(Zero);
        if (magOmega > VSMALL)
        {
            coeffs += lothShearLift(Re, magOmega*d/magUr)*(Ur ^ omega)/magOmega;
        }
        if (magSpin > VSMALL)
        {
            coeffs += lothSpinLift(Re, magSpin*d/magUr)*(Ur ^ spin)/magSpin;
        }
        return constant::mathematical::pi/8*rhoc*sqr(d)*magUr*coeffs;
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
