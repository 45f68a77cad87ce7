/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::LothLiftForce

Description
    Loth lift (Loth 2008; Loth & Dorgan 2009), shear and spin parts added
    (paper Eq. 12 form, docs/models.md, Particle motion):
        F = (pi/8) rho_c d^2 |u_r| [ C_L,omega (u_r x omega_f)/|omega_f|
                                   + C_L,Omega (u_r x Omega)/|Omega| ],
    omega* = |omega_f| d/|u_r|, Omega* = |Omega| d/|u_r|, Re_p = |u_r| d/nu.

    Which spin Omega the spin part takes is a reading the paper leaves open
    (docs/models.md, Readings of the lift):
        spin absolute;      // Omega = Omega_p, the particle's own spin from
                            // the DEM (the default: the paper's Eq. 12 names
                            // the particle's angular velocity)
        spin relative;      // Omega = Omega_p - omega_f/2, the spin relative
                            // to the fluid's local rotation (zero for a
                            // torque-free bead in creeping shear)
        spin equilibrium;   // Omega = omega_f/2, the spin a torque-free
                            // sphere takes in shear at low Re, whatever the
                            // DEM spin (collisions' spin ignored)

    Coefficients: correlations/pipeCorrelations.H.  Inputs, the slip reading
    and the rest of the dictionary: VorticityLiftForce.H.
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
public:

    enum class spinReading { absolute, relative, equilibrium };

private:

    spinReading spin_;

    static spinReading readSpin(const dictionary& coeffs)
    {
        const word spin = pipeCfdDem::readChoice
        (
            coeffs, "spin", {"absolute", "relative", "equilibrium"}, "absolute"
        );
        return spin == "relative" ? spinReading::relative
             : spin == "equilibrium" ? spinReading::equilibrium
             : spinReading::absolute;
    }

    //- The spin the spin part takes, by the reading
    vector spin
    (
        const typename VorticityLiftForce<CloudType>::particleState& s
    ) const
    {
        switch (spin_)
        {
            case spinReading::relative: return s.spin - 0.5*s.omega;
            case spinReading::equilibrium: return 0.5*s.omega;
            default: return s.spin;
        }
    }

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
        const vector Omega = spin(s);
        const scalar magSpin = mag(Omega);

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
                lothSpinLift(s.Re, magSpin*s.d/magUr)*(s.Ur ^ Omega)/magSpin;
        }
        return constant::mathematical::pi/8*s.rhoc*sqr(s.d)*magUr*coeffs;
    }

public:

    TypeName("LothLift");

    LothLiftForce(CloudType& owner, const fvMesh& mesh, const dictionary& dict)
    :
        VorticityLiftForce<CloudType>(owner, mesh, dict, typeName),
        spin_(readSpin(this->coeffs()))
    {}

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>(new LothLiftForce<CloudType>(*this));
    }
};

} // End namespace Foam

#endif
