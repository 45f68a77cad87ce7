/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::PaperRandomWalk

Description
    The paper's discrete random walk (Gosman & Ioannides; paper Eqs. 22-24,
    docs/models.md, Random walk): the fluid velocity seen by a particle is u = U + u' with
        u'_i = xi_i sqrt(2k/3),  xi_i independent standard normals,
    kept for one eddy interaction time
        tau = min(k/epsilon, C_mu^(3/4) k^(3/2)/(epsilon |u_r|)),
    then drawn again.  u_r = v - U - u' is the slip the particle has had up
    to the draw (with the ending fluctuation, as OpenFOAM's model): a tracer
    (u_r ~ 0) keeps each fluctuation for k/epsilon, and the lifetime of a
    fluctuation does not depend on its own size, so the time-averaged
    variance the particles see stays 2k/3 (with the new u' in u_r, large
    fluctuations would live shorter and particles would see 2/3 of it,
    measured).  k and epsilon are the carrier's cell values.  Every force model sees u (OpenFOAM's parcel
    passes the returned velocity to all of them).

    OpenFOAM's stochasticDispersionRAS differs: it draws sqrt(2k/3)|N(0,1)|
    times a random unit vector (per-component variance 2k/9) and sets u' to
    zero whenever the step exceeds the eddy time; here a fluctuation shorter
    than the step lasts one step.

    The parcel's tTurb holds the time left in its current eddy, UTurb its u'.
    Draws come from a generator seeded with seed, the processor number and
    the time index: a run repeats itself for the same seed and decomposition.

    Dictionary:
        dispersionModel paperRandomWalk;
        paperRandomWalkCoeffs
        {
            k           k.water;
            epsilon     epsilon.water;
            seed        1;
        }
\*---------------------------------------------------------------------------*/

#ifndef PaperRandomWalk_H
#define PaperRandomWalk_H

#include "DispersionModel.H"
#include "volFields.H"
#include "Random.H"

namespace Foam
{

template<class CloudType>
class PaperRandomWalk
:
    public DispersionModel<CloudType>
{
    //- C_mu^(3/4), C_mu = 0.09
    static constexpr scalar Cmu34 = 0.1643167673;

    const word kName_;
    const word epsilonName_;
    const label seed_;
    Random rnd_;

    const volScalarField* k_ = nullptr;
    const volScalarField* epsilon_ = nullptr;

public:

    TypeName("paperRandomWalk");

    PaperRandomWalk(const dictionary& dict, CloudType& owner)
    :
        DispersionModel<CloudType>(dict, owner, typeName),
        kName_(this->coeffDict().template getOrDefault<word>("k", "k")),
        epsilonName_(this->coeffDict().template getOrDefault<word>("epsilon", "epsilon")),
        seed_(this->coeffDict().template get<label>("seed")),
        rnd_
        (
            seed_ + 1000003*Pstream::myProcNo()
          + 7919*owner.db().time().timeIndex()
        )
    {}

    PaperRandomWalk(const PaperRandomWalk<CloudType>& dm)
    :
        DispersionModel<CloudType>(dm),
        kName_(dm.kName_),
        epsilonName_(dm.epsilonName_),
        seed_(dm.seed_),
        rnd_(dm.rnd_)
    {}

    virtual autoPtr<DispersionModel<CloudType>> clone() const
    {
        return autoPtr<DispersionModel<CloudType>>
        (
            new PaperRandomWalk<CloudType>(*this)
        );
    }

    virtual ~PaperRandomWalk() = default;

    virtual void cacheFields(const bool store)
    {
        if (store)
        {
            const fvMesh& mesh = this->owner().mesh();
            k_ = &mesh.template lookupObject<volScalarField>(kName_);
            epsilon_ = &mesh.template lookupObject<volScalarField>(epsilonName_);
        }
        else
        {
            k_ = nullptr;
            epsilon_ = nullptr;
        }
    }

    virtual vector update
    (
        const scalar dt,
        const label celli,
        const vector& U,
        const vector& Uc,
        vector& UTurb,
        scalar& tTurb
    )
    {
        tTurb -= dt;
        if (tTurb <= 0)
        {
            const scalar k = max(k_->primitiveField()[celli], scalar(0));
            const scalar epsilon = epsilon_->primitiveField()[celli] + ROOTVSMALL;
            // The slip the particle has had (with the fluctuation ending now)
            const scalar UrelMag = mag(U - Uc - UTurb);
            tTurb = min
            (
                k/epsilon,
                Cmu34*Foam::pow(k, 1.5)/(epsilon*(UrelMag + SMALL))
            );
            const scalar sigma = Foam::sqrt(2*k/3);
            UTurb = sigma*vector
            (
                rnd_.GaussNormal<scalar>(),
                rnd_.GaussNormal<scalar>(),
                rnd_.GaussNormal<scalar>()
            );
        }
        return Uc + UTurb;
    }
};

} // End namespace Foam

#endif
