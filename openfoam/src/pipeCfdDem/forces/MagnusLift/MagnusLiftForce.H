/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::MagnusLiftForce

Description
    Magnus (spin) lift of Oesterle & Bui Dinh (1998), paper Eqs. 16-19
    (docs/models.md, Particle motion), with the relative rotation Omega_rel = omega_f/2 - Omega_p:
        F = (pi/8) rho_c d^3 (Re_p/Re_r) C_lm (Omega_rel x u_r),
    Re_r = |Omega_rel| d^2/nu (Rubinow-Keller at low Re).
    Coefficients: correlations/pipeCorrelations.H.  Inputs and dictionary:
    VorticityLiftForce.H.
\*---------------------------------------------------------------------------*/

#ifndef MagnusLiftForce_H
#define MagnusLiftForce_H

#include "VorticityLiftForce.H"
#include "pipeCorrelations.H"

namespace Foam
{

template<class CloudType>
class MagnusLiftForce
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
        const vector OmegaRel(0.5*s.omega - s.spin);
        const scalar Rer = s.rhoc*mag(OmegaRel)*sqr(s.d)/s.muc;
        return
            constant::mathematical::pi/8*s.rhoc*pow3(s.d)
           *magnusFactor(s.Re, Rer)*(OmegaRel ^ s.Ur);
    }

public:

    TypeName("MagnusLift");

    MagnusLiftForce(CloudType& owner, const fvMesh& mesh, const dictionary& dict)
    :
        VorticityLiftForce<CloudType>(owner, mesh, dict, typeName)
    {}

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>(new MagnusLiftForce<CloudType>(*this));
    }
};

} // End namespace Foam

#endif
