/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::FullPressureGradientForce

Description
    The pressure-gradient force of the paper's Eq. 20, F_p = -V_p grad p,
    with grad p the carrier's whole pressure gradient: its frictional part
    and the excess weight of the mixture included, not only the part that
    accelerates the water (OpenFOAM's rho_c V DU_c/Dt, carrierPressureGradient).

    The solver's p is the pressure with the water's hydrostatic head removed
    (kinematic: (p_static - rho_c g.x)/rho_c).  Then
        -V_p grad p_static = -V_p rho_c grad p - V_p rho_c g,
    and the last term is the buoyancy that the gravity force already carries
    as m g (1 - rho_c/rho_p): this force is -V_p rho_c grad p, and gravity
    plus this force is m g - V_p grad p_static, buoyancy counted once.  A
    solver whose p is the static pressure in Pa (dimensions checked) gets
    -V_p grad p with its own buoyancy to handle.

    The gradient is the solver's own operator, reconstruct(snGrad(p) |S_f|)
    (cellReconstruct.H: OpenFOAM's without its aliasing),
    the one its momentum equation applies to the water; it is cached once per
    call of cacheFields (once per CFD step) as the field "gradp" and
    interpolated with the cloud's interpolation scheme for gradp.

    Not returned to the water (a non-coupled force): the water takes
    -alpha_c grad p in its own momentum equation, the particles the rest,
    -alpha_p grad p through this force (Zhou, Kuang, Chu & Yu, J. Fluid Mech.
    661 (2010) 482-510, model A, the form of the paper's Eqs. 2 and 20).
    denseParticleFoamLoth finds this force in the cloud and then weights the
    water's pressure gradient by alpha_c (UcEqn.H): nothing is counted twice.

    Dictionary:
        fullPressureGradient
        {
            p           p;      // optional, default p
        }
\*---------------------------------------------------------------------------*/

#ifndef FullPressureGradientForce_H
#define FullPressureGradientForce_H

#include "ParticleForce.H"
#include "interpolation.H"
#include "fvcSnGrad.H"
#include "cellReconstruct.H"

namespace Foam
{

template<class CloudType>
class FullPressureGradientForce
:
    public ParticleForce<CloudType>
{
    //- Name of the pressure field
    const word pName_;

    //- Interpolation of the cached gradient at the particle
    autoPtr<interpolation<vector>> gradpInterpPtr_;

    //- Whether p is kinematic (divided by rho_c): the force is then rho_c V grad p
    bool kinematic_;

public:

    TypeName("fullPressureGradient");

    //- Name of the cached gradient field
    static const word& gradpName()
    {
        static const word name("gradp");
        return name;
    }

    FullPressureGradientForce
    (
        CloudType& owner,
        const fvMesh& mesh,
        const dictionary& dict
    )
    :
        ParticleForce<CloudType>(owner, mesh, dict, typeName, false),
        // Given as a dictionary, the force's own entries; as a word, the
        // particleForces dictionary (ParticleForceList)
        pName_
        (
            dict.dictName() == typeName
          ? dict.getOrDefault<word>("p", "p")
          : word("p")
        ),
        gradpInterpPtr_(nullptr),
        kinematic_(true)
    {}

    FullPressureGradientForce(const FullPressureGradientForce& f)
    :
        ParticleForce<CloudType>(f),
        pName_(f.pName_),
        gradpInterpPtr_(nullptr),
        kinematic_(f.kinematic_)
    {}

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>
        (
            new FullPressureGradientForce<CloudType>(*this)
        );
    }

    //- Cache (store) or drop the pressure gradient
    virtual void cacheFields(const bool store)
    {
        const fvMesh& mesh = this->mesh();
        const bool exists = mesh.template foundObject<volVectorField>(gradpName());
        if (!store)
        {
            gradpInterpPtr_.clear();
            if (exists)
            {
                mesh.template lookupObjectRef<volVectorField>(gradpName()).checkOut();
            }
            return;
        }
        if (!exists)
        {
            const volScalarField& p = mesh.template lookupObject<volScalarField>(pName_);
            if (p.dimensions() == dimPressure)
            {
                kinematic_ = false;
            }
            else if (p.dimensions() == dimPressure/dimDensity)
            {
                kinematic_ = true;
            }
            else
            {
                FatalErrorInFunction
                    << typeName << ": the pressure field " << pName_
                    << " has dimensions " << p.dimensions() << "; allowed: "
                    << dimPressure << " (static, Pa) or " << dimPressure/dimDensity
                    << " (kinematic, p/rho_c)" << exit(FatalError);
            }
            volVectorField* gradp = new volVectorField
            (
                gradpName(),
                pipeCfdDem::reconstruct(fvc::snGrad(p)*mesh.magSf())
            );
            gradp->store();
        }
        gradpInterpPtr_.reset
        (
            interpolation<vector>::New
            (
                this->owner().solution().interpolationSchemes(),
                mesh.template lookupObject<volVectorField>(gradpName())
            ).ptr()
        );
    }

    //- -V_p grad p on the particle (not on the carrier)
    virtual forceSuSp calcNonCoupled
    (
        const typename CloudType::parcelType& p,
        const typename CloudType::parcelType::trackingData& td,
        const scalar,
        const scalar mass,
        const scalar,
        const scalar
    ) const
    {
        if (!gradpInterpPtr_.valid())
        {
            FatalErrorInFunction
                << typeName << ": the pressure gradient is not cached"
                << abort(FatalError);
        }
        const vector gradp
        (
            gradpInterpPtr_->interpolate(p.coordinates(), p.currentTetIndices())
        );
        const scalar volume = mass/p.rho();
        forceSuSp value(Zero);
        value.Su() = -volume*(kinematic_ ? td.rhoc() : 1.0)*gradp;
        return value;
    }
};

} // End namespace Foam

#endif
