/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Application
    modulationEval

Description
    Crowe's turbulence sources acting in the carrier's k-epsilon equations
    (docs/models.md, Turbulence modulation): one CFD step of the carrier
    turbulence model of the case (constant/turbulenceProperties.water, e.g.
    kEpsilonCrowe), with a still carrier (U = 0, so no production, no
    convection), a uniform fluid fraction alpha, and one particle at
    -position that deposits, through the divided method (dividedCoupling),
    the k energy kPower dt_sub and the epsilon integrand epsilonRate dt_sub
    in each of -subSteps DEM sub-steps of the step -dt (with -uniform, every
    cell gets those per unit volume instead).  The case's k.water
    and epsilon.water set the start.  Prints one JSON object: the step, the
    cells holding the particle's parts with their volumes and weights and a
    reference cell (-reference), and per cell k and epsilon before and after
    the step and the sources S_k, S_eps the model was given.
    tests/models/test_coupling.py compares them with the implicit Euler step
    written by hand, with the modulation on and off.

Usage
    modulationEval -case DIR [-position "(x y z)"] [-reference "(x y z)"]
        [-d D] [-alpha ALPHA] [-uniform]
        [-kPower W] [-epsilonRate R] [-dt DT] [-subSteps N] [-rhoCarrier RHO]
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "dividedCoupling.H"

int main(int argc, char *argv[])
{
    argList::addNote("Crowe's sources in one step of the carrier's k-epsilon");
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("position", "point", "particle centre (default: the first cell's centre)");
    argList::addOption
    (
        "reference",
        "point",
        "a point whose cell is printed too (default: the cell after the particle's)"
    );
    argList::addOption("d", "scalar", "particle diameter (default 2e-3 m)");
    argList::addOption("alpha", "scalar", "carrier volume fraction (uniform; default 1)");
    argList::addOption("kPower", "scalar", "the particle's 3 pi mu d f_p |u - v|^2 (W)");
    argList::addOption
    (
        "epsilonRate",
        "scalar",
        "the particle's rho_c C'eps3 nu^2 f_p |u - v|^2/d per second"
    );
    argList::addBoolOption
    (
        "uniform",
        "instead of one particle, the same sources per unit volume in every"
        " cell: kPower and epsilonRate per m^3 (no gradients, so no diffusion)"
    );
    argList::addOption("dt", "scalar", "the CFD step (default 2e-4 s)");
    argList::addOption("subSteps", "label", "DEM sub-steps depositing (default 10)");
    argList::addOption
    (
        "rhoCarrier",
        "scalar",
        "the carrier density of the printed S_k, S_eps (default 998.2)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const point position
    (
        args.getOrDefault<point>("position", mesh.C()[0])
    );
    const scalar d(args.getOrDefault<scalar>("d", 2e-3));
    const scalar alpha(args.getOrDefault<scalar>("alpha", 1));
    const scalar kPower(args.getOrDefault<scalar>("kPower", 0));
    const scalar epsilonRate(args.getOrDefault<scalar>("epsilonRate", 0));
    const scalar dt(args.getOrDefault<scalar>("dt", 2e-4));
    const label subSteps(args.getOrDefault<label>("subSteps", 10));

    const word carrier("water");
    volScalarField alphac
    (
        IOobject(IOobject::groupName("alpha", carrier), runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("alpha", dimless, alpha),
        zeroGradientFvPatchScalarField::typeName
    );
    alphac.oldTime();
    volVectorField Uc
    (
        IOobject(IOobject::groupName("U", carrier), runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        fixedValueFvPatchVectorField::typeName
    );
    surfaceScalarField phic
    (
        IOobject(IOobject::groupName("phi", carrier), runTime.timeName(), mesh),
        linearInterpolate(Uc) & mesh.Sf()
    );
    surfaceScalarField alphaPhic
    (
        IOobject(IOobject::groupName("alphaPhi", carrier), runTime.timeName(), mesh),
        fvc::interpolate(alphac)*phic
    );
    singlePhaseTransportModel transport(Uc, phic);
    autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>>
    turbulence
    (
        PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
        (
            alphac, Uc, alphaPhic, phic, transport
        )
    );
    turbulence->validate();

    // The divided method's weights of the particle (no volumeSpread entry:
    // the plain divided method)
    pipeCfdDem::dividedCoupling& coupling =
        pipeCfdDem::dividedCoupling::New(mesh, dictionary());
    const label celli = mesh.findCell(position);
    if (celli < 0)
    {
        FatalErrorInFunction
            << "-position " << position << " is outside the mesh"
            << exit(FatalError);
    }
    DynamicList<label> where;
    DynamicList<scalar> weights;
    coupling.locate(position, 0.5*d, celli, where, weights);

    const volScalarField& k = turbulence->k()();
    const volScalarField& epsilon = turbulence->epsilon()();
    const scalarField k0(k.primitiveField());
    const scalarField epsilon0(epsilon.primitiveField());

    runTime.setDeltaT(dt);
    ++runTime;
    coupling.beginStep(dt);
    vectorField UTrans(mesh.nCells(), Zero);
    scalarField UCoeff(mesh.nCells(), 0);
    const scalar dtSub = dt/subSteps;
    const bool uniform = args.found("uniform");
    for (label step = 0; step < subSteps; ++step)
    {
        if (!uniform)
        {
            coupling.depositSources
            (
                where, weights, Zero, 0, kPower*dtSub, epsilonRate*dtSub,
                UTrans, UCoeff
            );
            continue;
        }
        forAll(mesh.V(), c)
        {
            const scalar V = mesh.V()[c];
            coupling.depositSources
            (
                labelList(1, c), scalarList(1, 1.0), Zero, 0,
                kPower*V*dtSub, epsilonRate*V*dtSub, UTrans, UCoeff
            );
        }
    }
    coupling.finishSources(UTrans, UCoeff);
    const scalar rhoc(args.getOrDefault<scalar>("rhoCarrier", 998.2));
    const scalarField Sk(coupling.kSource(rhoc)().field());
    const scalarField Seps(coupling.epsilonSource(rhoc)().field());

    turbulence->correct();

    Sout.precision(12);
    Sout<< "{\"dt\": " << dt << ", \"alpha\": " << alpha
        << ", \"model\": \"" << turbulence->type() << "\", \"cells\": [";
    // The cells holding parts, and the reference cell
    labelList cells(where);
    const label reference =
        args.found("reference")
      ? mesh.findCell(args.get<point>("reference"))
      : (celli + 1) % mesh.nCells();
    if (reference >= 0 && !cells.found(reference))
    {
        cells.append(reference);
    }
    forAll(cells, i)
    {
        const label c = cells[i];
        const label at = where.find(c);
        Sout<< (i ? ", " : "") << "{\"cell\": " << c
            << ", \"volume\": " << mesh.V()[c]
            << ", \"weight\": " << (at < 0 ? 0 : weights[at])
            << ", \"k0\": " << k0[c] << ", \"epsilon0\": " << epsilon0[c]
            << ", \"k\": " << k[c] << ", \"epsilon\": " << epsilon[c]
            << ", \"S_k\": " << Sk[c] << ", \"S_epsilon\": " << Seps[c] << "}";
    }
    Sout<< "]}" << endl;
    return 0;
}
