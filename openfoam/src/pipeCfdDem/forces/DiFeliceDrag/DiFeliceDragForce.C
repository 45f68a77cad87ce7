#include "DiFeliceDragForce.H"
#include "pipeCorrelations.H"

template<class CloudType>
Foam::DiFeliceDragForce<CloudType>::DiFeliceDragForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, true),
    alphac_
    (
        this->mesh().template lookupObject<volScalarField>
        (
            this->coeffs().getWord("alphac")
        )
    )
{}


template<class CloudType>
Foam::DiFeliceDragForce<CloudType>::DiFeliceDragForce
(
    const DiFeliceDragForce<CloudType>& df
)
:
    ParticleForce<CloudType>(df),
    alphac_(df.alphac_)
{}


template<class CloudType>
Foam::forceSuSp Foam::DiFeliceDragForce<CloudType>::calcCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    using namespace pipeCfdDem::correlations;

    // Re passed in is rho_c |u_r| d/mu_c, without voidage
    const scalar eps = alphac_[p.cell()];
    const scalar ReEps = eps*Re;

    return forceSuSp
    (
        Zero,
        constant::mathematical::pi/8*muc*p.d()
       *diFeliceCd0Re(ReEps)*Foam::pow(eps, 1 - diFeliceChi(ReEps))
    );
}
