/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::RASModels::kEpsilonCrowe

Description
    OpenFOAM's standard k-epsilon with Crowe's turbulence modulation by the
    particles (paper Eqs. 5-9, docs/models.md, Turbulence modulation): the sources
        S_k   = (1/V_cell) sum 3 pi mu d f_p |u - v|^2,
        S_eps = rho_c C'_eps3 (nu^2/V_cell) sum f_p |u - v|^2/d,
    spread over the cells by the divided method's weights and averaged over
    the CFD step (dividedCoupling, accumulated by PipeParcel), divided by
    rho_c for the kinematic equations, on the right-hand side of k and
    epsilon.  `modulation off` gives the plain model (the paper's "without
    modulation" runs); with no particle cloud the sources are zero.

    Dictionary (RAS):
        RASModel        kEpsilonCrowe;
        kEpsilonCroweCoeffs
        {
            modulation  on;
            rhoCarrier  998.2;      // kg/m^3
        }
\*---------------------------------------------------------------------------*/

#ifndef kEpsilonCrowe_H
#define kEpsilonCrowe_H

#include "kEpsilon.H"
#include "dividedCoupling.H"

namespace Foam
{
namespace RASModels
{

template<class BasicTurbulenceModel>
class kEpsilonCrowe
:
    public kEpsilon<BasicTurbulenceModel>
{
    Switch modulation_;
    scalar rhoCarrier_;

    const pipeCfdDem::dividedCoupling* coupling() const
    {
        if (!modulation_)
        {
            return nullptr;
        }
        return this->mesh_.template findObject<pipeCfdDem::dividedCoupling>
        (
            pipeCfdDem::dividedCoupling::objectName
        );
    }

protected:

    virtual tmp<fvScalarMatrix> kSource() const
    {
        tmp<fvScalarMatrix> tSource(kEpsilon<BasicTurbulenceModel>::kSource());
        if (const pipeCfdDem::dividedCoupling* c = coupling())
        {
            tSource.ref().source() -=
                this->mesh_.V().field()*c->kSource(rhoCarrier_)().field();
        }
        return tSource;
    }

    virtual tmp<fvScalarMatrix> epsilonSource() const
    {
        tmp<fvScalarMatrix> tSource
        (
            kEpsilon<BasicTurbulenceModel>::epsilonSource()
        );
        if (const pipeCfdDem::dividedCoupling* c = coupling())
        {
            tSource.ref().source() -=
                this->mesh_.V().field()*c->epsilonSource(rhoCarrier_)().field();
        }
        return tSource;
    }

public:

    typedef typename BasicTurbulenceModel::alphaField alphaField;
    typedef typename BasicTurbulenceModel::rhoField rhoField;
    typedef typename BasicTurbulenceModel::transportModel transportModel;

    TypeName("kEpsilonCrowe");

    kEpsilonCrowe
    (
        const alphaField& alpha,
        const rhoField& rho,
        const volVectorField& U,
        const surfaceScalarField& alphaRhoPhi,
        const surfaceScalarField& phi,
        const transportModel& transport,
        const word& propertiesName = turbulenceModel::propertiesName,
        const word& type = typeName
    )
    :
        kEpsilon<BasicTurbulenceModel>
        (
            alpha, rho, U, alphaRhoPhi, phi, transport, propertiesName, type
        ),
        modulation_(this->coeffDict_.template get<Switch>("modulation")),
        rhoCarrier_(this->coeffDict_.template get<scalar>("rhoCarrier"))
    {
        Info<< "    Crowe turbulence modulation " << (modulation_ ? "on" : "off")
            << endl;
    }

    virtual ~kEpsilonCrowe() = default;
};

} // End namespace RASModels
} // End namespace Foam

#endif
