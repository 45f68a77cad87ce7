/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "solidsDisplacingInletVelocityFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "injectedSolids.H"

Foam::solidsDisplacingInletVelocityFvPatchVectorField::
solidsDisplacingInletVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF),
    mixtureVelocity_(Zero),
    cloudName_("kinematicCloud")
{}


Foam::solidsDisplacingInletVelocityFvPatchVectorField::
solidsDisplacingInletVelocityFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchVectorField(p, iF, dict, false),
    mixtureVelocity_(dict.get<vector>("mixtureVelocity")),
    cloudName_(dict.getOrDefault<word>("cloud", "kinematicCloud"))
{
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(mixtureVelocity_);
    }
}


Foam::solidsDisplacingInletVelocityFvPatchVectorField::
solidsDisplacingInletVelocityFvPatchVectorField
(
    const solidsDisplacingInletVelocityFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(ptf, p, iF, mapper),
    mixtureVelocity_(ptf.mixtureVelocity_),
    cloudName_(ptf.cloudName_)
{}


Foam::solidsDisplacingInletVelocityFvPatchVectorField::
solidsDisplacingInletVelocityFvPatchVectorField
(
    const solidsDisplacingInletVelocityFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    mixtureVelocity_(ptf.mixtureVelocity_),
    cloudName_(ptf.cloudName_)
{}


Foam::solidsDisplacingInletVelocityFvPatchVectorField::
solidsDisplacingInletVelocityFvPatchVectorField
(
    const solidsDisplacingInletVelocityFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    mixtureVelocity_(ptf.mixtureVelocity_),
    cloudName_(ptf.cloudName_)
{}


void Foam::solidsDisplacingInletVelocityFvPatchVectorField::updateCoeffs()
{
    // Updated in this step already: keep it; updated in an earlier one (and
    // not evaluated since): recompute (see the class description)
    if (updated() && updatedTimeIndex_ == db().time().timeIndex())
    {
        return;
    }
    updatedTimeIndex_ = db().time().timeIndex();

    const objectRegistry& db = this->db();
    const word name(cloudName_ + ":injectedSolids");
    const pipeCfdDem::injectedSolids* solids =
        db.findObject<pipeCfdDem::injectedSolids>(name);
    // The injection may sit on another processor than the inlet's faces
    const scalar injected =
        returnReduce(solids ? solids->volume() : scalar(0), sumOp<scalar>());

    // The mixture's volume inflow this step: |U_mix . Sf| summed, times dt
    const scalar inflow =
        gSum(mag(mixtureVelocity_ & patch().Sf()))*db.time().deltaTValue();
    const scalar factor = inflow > VSMALL ? 1 - injected/inflow : 1;
    if (factor < 0)
    {
        FatalErrorInFunction
            << "patch " << patch().name() << ": the solids injected this step ("
            << injected << " m^3) exceed the mixture's inflow (" << inflow
            << " m^3)" << exit(FatalError);
    }

    fvPatchVectorField::operator==(factor*mixtureVelocity_);
    fixedValueFvPatchVectorField::updateCoeffs();
}


void Foam::solidsDisplacingInletVelocityFvPatchVectorField::write
(
    Ostream& os
) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("mixtureVelocity", mixtureVelocity_);
    os.writeEntry("cloud", cloudName_);
    writeEntry("value", os);
}


namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        solidsDisplacingInletVelocityFvPatchVectorField
    );
}
