/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::SaffmanMeiLiftForcePaper

Description
    Saffman-Mei shear lift as the paper writes it (Eqs. 13-15, docs/models.md, Particle motion):
        F = 1.615 d^2 (rho_c mu_c/|omega_f|)^(1/2) C_ls (u_r x omega_f),
    beta = d |omega_f|/(2 |u_r|).  (OpenFOAM's SaffmanMeiLiftForce uses
    another fit; this one is selected as SaffmanMeiLift.)
    Coefficients: correlations/pipeCorrelations.H.  Inputs and dictionary:
    VorticityLiftForce.H.
\*---------------------------------------------------------------------------*/

#ifndef SaffmanMeiLiftForcePaper_H
#define SaffmanMeiLiftForcePaper_H

#include "VorticityLiftForce.H"
#include "pipeCorrelations.H"

namespace Foam
{

template<class CloudType>
class SaffmanMeiLiftForcePaper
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
        const scalar magOmega = mag(s.omega);
        if (magUr < VSMALL || magOmega < VSMALL)
        {
            return Zero;
        }
        return
            1.615*sqr(s.d)*Foam::sqrt(s.rhoc*s.muc/magOmega)
           *saffmanMeiCls(s.Re, 0.5*s.d*magOmega/magUr)*(s.Ur ^ s.omega);
    }

public:

    TypeName("SaffmanMeiLift");

    SaffmanMeiLiftForcePaper(CloudType& owner, const fvMesh& mesh, const dictionary& dict)
    :
        VorticityLiftForce<CloudType>(owner, mesh, dict, typeName)
    {}

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>(new SaffmanMeiLiftForcePaper<CloudType>(*this));
    }
};

} // End namespace Foam

#endif
