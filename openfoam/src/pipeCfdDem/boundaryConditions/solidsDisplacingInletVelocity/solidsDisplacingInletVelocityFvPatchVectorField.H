/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::solidsDisplacingInletVelocityFvPatchVectorField

Description
    Carrier velocity at an inlet where particles are injected: the mixture
    (water and solids) enters at the given velocity, so in each time step the
    water's inflow is the mixture's less the solids volume the injection
    placed in that step,
        U_b = U_mix (1 - V_injected/(|U_mix . n| A dt)),
    uniform over the patch, with the carrier's fluid fraction fixed at 1 on
    the patch (the water enters alone; the solids enter as particles).

    Why: a particle appears whole in the inlet cells in one step.  With the
    water's inflow fixed, the incompressible column above must carry its
    volume away in that step and stop again in the next: on the smoke case
    the pressure drop between the planes swung by about 30 kPa from step to
    step round a 3 kPa mean (DU/Dt about 150 m/s^2 over the whole pipe), and
    the single PISO pass per step did not converge the momentum under those
    swings.  Averaged over time the water's inflow is U_mix A (1 - C_v), as
    before (there the fluid fraction of the inlet cells set it); only its
    timing follows the injection now.

    The value belongs to a time step: it is recomputed at the first update
    of every step, even when something updated the patch after the previous
    step's solve and no evaluation has cleared that since (an fvMatrix built
    on the velocity, as the momentumBalance function object's viscous term
    is, updates the patch; the plain updated() guard then kept the old
    step's value for the next step's momentum predictor and first pressure
    corrector, whose inlet flux the later correctors changed: measured on
    quick row 1's first 60 steps, 68 pressure iterations a step against 21
    without the function object).

    The solids volume comes from the cloud's injection (pipeInletInjection
    records it as "<cloud>:injectedSolids", pipeCfdDem::injectedSolids);
    without it the patch is a plain fixed value U_mix.

    Usage (0/U.water):
        inlet
        {
            type            solidsDisplacingInletVelocity;
            mixtureVelocity (0 0 4.5);
            cloud           kinematicCloud;
            value           uniform (0 0 4.5);
        }

SourceFiles
    solidsDisplacingInletVelocityFvPatchVectorField.C
\*---------------------------------------------------------------------------*/

#ifndef solidsDisplacingInletVelocityFvPatchVectorField_H
#define solidsDisplacingInletVelocityFvPatchVectorField_H

#include "fixedValueFvPatchFields.H"

namespace Foam
{

class solidsDisplacingInletVelocityFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    vector mixtureVelocity_;
    word cloudName_;

    //- The time index the value was computed for (-1: none yet)
    label updatedTimeIndex_ = -1;

public:

    TypeName("solidsDisplacingInletVelocity");

    solidsDisplacingInletVelocityFvPatchVectorField
    (
        const fvPatch&,
        const DimensionedField<vector, volMesh>&
    );

    solidsDisplacingInletVelocityFvPatchVectorField
    (
        const fvPatch&,
        const DimensionedField<vector, volMesh>&,
        const dictionary&
    );

    solidsDisplacingInletVelocityFvPatchVectorField
    (
        const solidsDisplacingInletVelocityFvPatchVectorField&,
        const fvPatch&,
        const DimensionedField<vector, volMesh>&,
        const fvPatchFieldMapper&
    );

    solidsDisplacingInletVelocityFvPatchVectorField
    (
        const solidsDisplacingInletVelocityFvPatchVectorField&
    );

    solidsDisplacingInletVelocityFvPatchVectorField
    (
        const solidsDisplacingInletVelocityFvPatchVectorField&,
        const DimensionedField<vector, volMesh>&
    );

    virtual tmp<fvPatchVectorField> clone() const
    {
        return tmp<fvPatchVectorField>
        (
            new solidsDisplacingInletVelocityFvPatchVectorField(*this)
        );
    }

    virtual tmp<fvPatchVectorField> clone
    (
        const DimensionedField<vector, volMesh>& iF
    ) const
    {
        return tmp<fvPatchVectorField>
        (
            new solidsDisplacingInletVelocityFvPatchVectorField(*this, iF)
        );
    }

    virtual void updateCoeffs();

    virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
