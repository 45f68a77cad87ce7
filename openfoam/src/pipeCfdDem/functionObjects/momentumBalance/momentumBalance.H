/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::functionObjects::momentumBalance

Description
    Axial momentum balance of the carrier phase in the slab of the pipe
    between two face layers (the ones nearest to zLow and zHigh), every CFD
    step, and the wall shear stress on the slab's wall faces, as the solver
    applies them.

    OpenFOAM's `wallShearStress` cannot be used: it looks the turbulence
    model up as "turbulenceProperties" of an incompressible single-phase
    model, while the carrier's is a phase model, "turbulenceProperties.water"
    (PhaseIncompressibleTurbulenceModel, alpha-weighted stresses).

    The carrier momentum equation the solver solves (UcEqn.H, pEqn.H) is, in
    static pressure and per unit volume,
        rho (d(alpha U)/dt + div(alpha phi U) - U (d alpha/dt + div(alpha phi)))
          = -grad p_s + rho g + (1 - s) rho grad p
            + div(alpha rho nuEff dev(2 S)) + f_pf,
    with s the water's share of the gradient of the solver's p (kinematic,
    hydrostatic head removed): the registered face field carrierPressureShare,
    alpha in the paper's form (the particles take -V_p grad p), 1 in
    DPMFoam's (taken as 1 when the field does not exist).  Gravity acts on
    the whole volume: the particles carry their buoyancy in their gravity
    force, m g (1 - rho/rho_p).  Integrated over the slab, every term in N,
    +z up:
        pressure     sum_low p_s A - sum_high p_s A (face values, the static
                     pressure rho (p + g.x) from the solver's kinematic p):
                     the mixture's pressure force;
        gravity      rho g_z V_slab;
        pressureOnSolids
                     the part of the pressure force the solids take instead
                     of the water, -rho sum reconstruct((1 - s) snGrad(p)
                     |S_f|) V, the solver's operator (0 in DPMFoam's form);
        viscous      -rho sum (divDevRhoReff(U) & U) V: what the solver's
                     stress operator gives, walls and face layers together;
        wallShear    the part of it through the wall faces, -rho sum Sf.R
                     (R = devReff, alpha-weighted);
        exchange     the particles' force on the water as the solver applies
                     it: sum (UTrans + UCoeff (U_old - U))/dt, the cloud's
                     momentum transfer with its semi-implicit drag part
                     (cloudMomentumSource.H) evaluated at the new velocity;
        momentumFlux rho sum (div(alpha phi, U) - div(alpha phi) U) V, the
                     solver's convection operator (outflow minus inflow for a
                     divergence-free flux);
        unsteady     rho sum (ddt(alpha, U) - ddt(alpha) U) V;
    and the residual
        pressure + gravity - pressureOnSolids + viscous + exchange
      - momentumFlux - unsteady,
    which a converged step closes to its discretisation error.  The mixture
    view adds the solids' buoyant weight in the slab, (rho_p - rho) g_z
    sum (1 - alpha) V, which exchange - pressureOnSolids carries when the
    particles are in equilibrium.  tauWall is -wallShear over the wall area
    (Pa, positive when the wall holds the upflow back); alphaWall, nutWall
    and kWallCell are the wall faces' area means of alpha and nut and of k
    in their cells (what the wall function builds the shear from).

    Writes one line per CFD step to
        postProcessing/<name>/<startTime>/momentumBalance.dat
    with the slab's geometry in the header; pycase.post averages it over the
    window (summary.json "momentum_balance").

    Dictionary (system/sampling):
        momentumBalance
        {
            type        momentumBalance;
            libs        ("libpipeCfdDem.so");
            phase       water;
            cloud       kinematicCloud;
            rho         998.2;      // kg/m^3, the carrier's density
            rhoParticle 2450;       // kg/m^3, for the solids' buoyant weight
            zLow        1.7;        // m: the face layer nearest is used
            zHigh       2.2;
        }

SourceFiles
    momentumBalance.C
\*---------------------------------------------------------------------------*/

#ifndef functionObjects_momentumBalance_H
#define functionObjects_momentumBalance_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFields.H"

namespace Foam
{
namespace functionObjects
{

class momentumBalance
:
    public fvMeshFunctionObject,
    public writeFile
{
    //- A face layer across the pipe: internal faces and, where the layer
    //  lies on a processor boundary, the faces of the patch side that owns
    //  them (each face counted once); orientation +1 where Sf points +z
    struct faceLayer
    {
        scalar z = 0;
        labelList faces;
        scalarList signs;
        labelList patches;
        labelList patchFaces;
        scalarList patchSigns;
    };

    word phase_;
    word cloud_;
    scalar rho_;
    scalar rhoParticle_;
    scalar zLowWanted_;
    scalar zHighWanted_;

    faceLayer low_;
    faceLayer high_;
    labelList slabCells_;
    labelList wallPatches_;
    List<labelList> wallFaces_;

    //- Totals over all processors
    scalar areaLow_ = 0;
    scalar areaHigh_ = 0;
    scalar wallArea_ = 0;
    scalar slabVolume_ = 0;

    //- The step's terms (N), solids volume (m^3) and wall means
    List<scalar> values_;
    bool computed_ = false;
    bool warned_ = false;

    faceLayer findLayer(const scalar zWanted) const;

    //- sum over the layer of (face value) * (oriented area z-component)
    scalar layerSum
    (
        const faceLayer& layer,
        const surfaceScalarField& field
    ) const;

    void setGeometry();

    void writeFileHeader(Ostream& os);

public:

    TypeName("momentumBalance");

    momentumBalance
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~momentumBalance() = default;

    virtual bool read(const dictionary& dict);

    virtual bool execute();

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
