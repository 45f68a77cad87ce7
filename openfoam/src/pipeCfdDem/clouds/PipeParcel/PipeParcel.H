/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::PipeParcel

Description
    The project's parcel: a layer on OpenFOAM's colliding kinematic parcel
    that hands its sources to the carrier by the divided method (PHYSICS.md
    1, 4, 6).  Each parcel keeps the 64-part weights of its cells
    (dividedCoupling::locate): computed with the fluid fraction at the end
    of a CFD step, used by every tracking step of the next one, so the
    fluid fraction, the momentum source and the turbulence sources are
    spread with the same weights.  In calc(), the momentum transfer and its
    implicit coefficient that OpenFOAM's parcel puts in its own cell are
    moved to the weighted cells, and the Crowe turbulence sources (PHYSICS.md
    4) are accumulated the same way.  The weights are not written: a parcel
    read from a restart or arriving from another processor recomputes them.
\*---------------------------------------------------------------------------*/

#ifndef PipeParcel_H
#define PipeParcel_H

#include "particle.H"
#include "DynamicList.H"
#include "dividedCoupling.H"
#include "pipeCorrelations.H"

namespace Foam
{

template<class ParcelType>
class PipeParcel
:
    public ParcelType
{
    //- Cells (>= 0) or processor faces (-1 - face) of the parts, and weights
    DynamicList<label> partCells_;
    DynamicList<scalar> partWeights_;
    bool partsValid_ = false;

public:

    typedef typename ParcelType::trackingData trackingData;
    typedef typename ParcelType::constantProperties constantProperties;

    TypeName("PipeParcel");

    AddToPropertyList(ParcelType, "");

    PipeParcel(const polyMesh& mesh, const vector& position, const label celli)
    :
        ParcelType(mesh, position, celli)
    {}

    PipeParcel
    (
        const polyMesh& mesh,
        const barycentric& coordinates,
        const label celli,
        const label tetFacei,
        const label tetPti
    )
    :
        ParcelType(mesh, coordinates, celli, tetFacei, tetPti)
    {}

    PipeParcel
    (
        const polyMesh& mesh,
        Istream& is,
        bool readFields = true,
        bool newFormat = true
    )
    :
        ParcelType(mesh, is, readFields, newFormat)
    {}

    PipeParcel(const PipeParcel& p)
    :
        ParcelType(p),
        partCells_(p.partCells_),
        partWeights_(p.partWeights_),
        partsValid_(p.partsValid_)
    {}

    PipeParcel(const PipeParcel& p, const polyMesh& mesh)
    :
        ParcelType(p, mesh),
        partCells_(p.partCells_),
        partWeights_(p.partWeights_),
        partsValid_(p.partsValid_)
    {}

    virtual autoPtr<particle> clone() const
    {
        return autoPtr<particle>(new PipeParcel(*this));
    }

    virtual autoPtr<particle> clone(const polyMesh& mesh) const
    {
        return autoPtr<particle>(new PipeParcel(*this, mesh));
    }

    class iNew
    {
        const polyMesh& mesh_;
    public:
        iNew(const polyMesh& mesh) : mesh_(mesh) {}
        autoPtr<PipeParcel<ParcelType>> operator()(Istream& is) const
        {
            return autoPtr<PipeParcel<ParcelType>>
            (
                new PipeParcel<ParcelType>(mesh_, is, true)
            );
        }
    };

    //- The parts' cells and weights at the current position
    void updateParts(const pipeCfdDem::dividedCoupling& coupling)
    {
        coupling.locate
        (
            this->position(), 0.5*this->d(), this->cell(), partCells_, partWeights_
        );
        partsValid_ = true;
    }

    const DynamicList<label>& partCells() const { return partCells_; }
    const DynamicList<scalar>& partWeights() const { return partWeights_; }

    //- OpenFOAM's parcel step, with its carrier sources spread by the parts
    template<class TrackCloudType>
    void calc(TrackCloudType& cloud, trackingData& td, const scalar dt)
    {
        if (!cloud.solution().coupled())
        {
            ParcelType::calc(cloud, td, dt);
            return;
        }
        pipeCfdDem::dividedCoupling& coupling =
            pipeCfdDem::dividedCoupling::New(cloud.mesh());
        if (!partsValid_)
        {
            updateParts(coupling);
        }

        // Crowe sources (PHYSICS.md 4) with the velocities of this step's start
        const scalar np0 = this->nParticle();
        const scalar d = this->d();
        const vector ur(td.Uc() - this->U());
        const scalar ur2 = magSqr(ur);
        const scalar nuc = td.muc()/td.rhoc();
        const scalar Rep = Foam::sqrt(ur2)*d/nuc;
        const scalar fp = pipeCfdDem::correlations::croweFp(Rep);
        const scalar kEnergy =
            np0*3*constant::mathematical::pi*td.muc()*d*fp*ur2*dt;
        const scalar epsEnergy =
            np0*td.rhoc()*pipeCfdDem::correlations::croweCeps3(Rep)*sqr(nuc)
           *fp*ur2/d*dt;

        const label celli = this->cell();
        const vector UTrans0(cloud.UTrans()[celli]);
        const scalar UCoeff0(cloud.UCoeff()[celli]);
        ParcelType::calc(cloud, td, dt);
        const vector dUTrans(cloud.UTrans()[celli] - UTrans0);
        const scalar dUCoeff(cloud.UCoeff()[celli] - UCoeff0);
        cloud.UTrans()[celli] = UTrans0;
        cloud.UCoeff()[celli] = UCoeff0;

        coupling.depositSources
        (
            partCells_, partWeights_, dUTrans, dUCoeff, kEnergy, epsEnergy,
            cloud.UTrans().field(), cloud.UCoeff().field()
        );
    }

    friend Ostream& operator<<(Ostream& os, const PipeParcel<ParcelType>& p)
    {
        return os << static_cast<const ParcelType&>(p);
    }
};

template<class ParcelType>
string PipeParcel<ParcelType>::propertyList_ = PipeParcel<ParcelType>::propertyList();

} // End namespace Foam

#endif
