/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::DiFeliceDragForce

Description
    Di Felice (1994) drag with the voidage at the particle (docs/models.md, Particle motion):
        F = (pi/8) C_d0 rho_c d^2 eps^(2-chi) |u_r| u_r,
        Re = eps d |u_r|/nu, C_d0 and chi from correlations/pipeCorrelations.H.
    Returned as the implicit coefficient Sp of F = Sp (U_c - U_p), written
    with C_d0 Re so that it is finite as Re -> 0:
        Sp = (pi/8) mu_c d (C_d0 Re) eps^(1-chi).
    Being implicit, it also enters the carrier momentum matrix (semi-implicit
    coupling).

    Dictionary:
        DiFeliceDrag
        {
            alphac      alpha.water;    // carrier volume fraction field
        }
\*---------------------------------------------------------------------------*/

#ifndef DiFeliceDragForce_H
#define DiFeliceDragForce_H

#include "ParticleForce.H"
#include "volFields.H"

namespace Foam
{

template<class CloudType>
class DiFeliceDragForce
:
    public ParticleForce<CloudType>
{
    //- Carrier volume fraction (the fluid fraction eps)
    const volScalarField& alphac_;

public:

    TypeName("DiFeliceDrag");

    DiFeliceDragForce
    (
        CloudType& owner,
        const fvMesh& mesh,
        const dictionary& dict
    );

    DiFeliceDragForce(const DiFeliceDragForce<CloudType>& df);

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>
        (
            new DiFeliceDragForce<CloudType>(*this)
        );
    }

    virtual ~DiFeliceDragForce() = default;

    virtual forceSuSp calcCoupled
    (
        const typename CloudType::parcelType& p,
        const typename CloudType::parcelType::trackingData& td,
        const scalar dt,
        const scalar mass,
        const scalar Re,
        const scalar muc
    ) const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "DiFeliceDragForce.C"
#endif

#endif
