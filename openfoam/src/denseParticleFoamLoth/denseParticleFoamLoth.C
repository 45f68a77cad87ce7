/*---------------------------------------------------------------------------*\
    denseParticleFoamLoth: four-way coupled CFD-DEM of solid-liquid pipe flow
    Copyright (C) 2026 The pipeCfdDem authors
    License: GPL-3.0-or-later (links OpenFOAM, GPL-3.0-or-later)

Application
    denseParticleFoamLoth

Description
    Transient solver for an incompressible carrier phase with a fluid volume
    fraction and one colliding particle cloud (Zhang, Zhou, Zhao, Shi,
    Trans. CSAM 53(12) 2022, Eqs. 1-4 and 10-11):

      - volume-averaged continuity and momentum, PIMPLE pressure-velocity
        coupling, RAS (k-epsilon) for the carrier phase;
      - the cloud is evolved once per CFD step; inside it the collision model
        sub-cycles the DEM step;
      - momentum coupling: the particle source is split into its
        drag-coefficient part, kept in the momentum matrix (implicit in the
        new velocity, explicit in the old) and hence in 1/A and H of the
        pressure equation, and the net force of the particles, which enters
        the face flux (semi-implicit drag, cloudMomentumSource.H);
      - at the inlet the water lets in, each step, the volume of the
        particles injected in it (solidsDisplacingInletVelocity), so the
        mixture enters at U_f without pushing the column every step.

    The pressure p is the kinematic pressure less the water's hydrostatic
    head, (p_static - rho_c g.x)/rho_c: the water's own weight is balanced
    exactly by that head and is left out of both (see UcEqn.H).  Gravity acts
    on the particles with their buoyancy, and the pressure gradient is
    shared as the cloud's pressure-gradient force says
    (pressureGradientForm.H): with the paper's F_p = -V_p grad p
    (fullPressureGradient) the water takes -alpha_c grad p and the particles
    the rest; with OpenFOAM's rho_c V DU_c/Dt (carrierPressureGradient) the
    water takes all of it.  The outlet carries a fixed value, the inlet and
    wall fixedFluxPressure.

    The fluid fraction and the cloud's momentum and turbulence sources are
    spread by the divided method (each particle's 64 parts, libpipeCfdDem's
    dividedCoupling, docs/models.md, The fluid fraction).

    No physics formulas live here: forces, contacts, dispersion and the fluid
    fraction are the cloud's models (libpipeCfdDem and OpenFOAM's lagrangian
    library), selected in constant/<cloud>Properties.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "pipeCloud.H"
#include "pipeCfdDemInfo.H"
#include "cellReconstruct.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Four-way coupled CFD-DEM of a particle cloud in an incompressible"
        " carrier phase with fluid volume fraction (pipeCfdDem project)."
    );
    argList::addOption
    (
        "cloud",
        "name",
        "Name of the particle cloud (default: kinematicCloud)"
    );

    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    Info<< "pipeCfdDem library: " << Foam::pipeCfdDem::buildInfo() << nl
        << "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "carrierCourantNo.H"
        #include "setDeltaT.H"

        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        carrierTransport.correct();
        muc = rhoc*carrierTransport.nu();

        // CPU time of the parts of a step, printed once per step (make bench
        // reads the line): the cloud (injection, forces, motion, contacts,
        // cloud functions), the sources' redistribution, the fluid fraction,
        // and the fluid (momentum, pressure, turbulence)
        stepTimer.cpuTimeIncrement();

        Info<< "Evolving " << cloud.name() << endl;
        coupling.beginStep(runTime.deltaTValue());
        cloud.evolve();
        const scalar cloudCpu = stepTimer.cpuTimeIncrement();
        coupling.finishSources(cloud.UTrans().field(), cloud.UCoeff().field());
        scalar sourcesCpu = stepTimer.cpuTimeIncrement();

        #include "updateFluidFraction.H"
        const scalar fractionCpu = stepTimer.cpuTimeIncrement();
        #include "cloudMomentumSource.H"
        sourcesCpu += stepTimer.cpuTimeIncrement();

        // --- Pressure-velocity PIMPLE corrector loop, its parts timed: the
        // momentum matrix and predictor, the pressure correctors, k-epsilon
        scalar momentumCpu = 0, pressureCpu = 0, turbulenceCpu = 0;
        while (pimple.loop())
        {
            #include "UcEqn.H"
            momentumCpu += stepTimer.cpuTimeIncrement();

            while (pimple.correct())
            {
                #include "pEqn.H"
            }
            pressureCpu += stepTimer.cpuTimeIncrement();

            if (pimple.turbCorr())
            {
                carrierTurbulence->correct();
            }
            turbulenceCpu += stepTimer.cpuTimeIncrement();
        }

        const scalar fluidCpu = momentumCpu + pressureCpu + turbulenceCpu;
        Info<< "Step CPU split (s): cloud " << cloudCpu << " sources " << sourcesCpu
            << " fluidFraction " << fractionCpu << " fluid " << fluidCpu << nl
            << "Fluid CPU split (s): momentum " << momentumCpu << " pressure "
            << pressureCpu << " turbulence " << turbulenceCpu << endl;

        runTime.write();
        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;
    return 0;
}
