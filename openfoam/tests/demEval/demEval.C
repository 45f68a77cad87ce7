/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Application
    demEval

Description
    Evolves the case's particle cloud alone, in still water (U_c = 0,
    alpha = 1, water's density and viscosity), for contact and injection
    tests: the cloud's own collision, injection and cloud-function models
    act as in the solver, the carrier does not move.  Particles listed in
    -particles FILE (an OpenFOAM list of (x y z  ux uy uz  wx wy wz  d);
    the list index becomes the particle's typeId, its tag) are added at the
    start.  -k K and -epsilon EPS set uniform k.water and epsilon.water
    fields (default 0 and 1) for the dispersion model.  After every -every K
    CFD steps the master prints one JSON line:
        {"t": time, "p": [[tag, x, y, z, ux, uy, uz, wx, wy, wz, d,
                           u'x, u'y, u'z, tTurb], ...]}
    (u' and tTurb: the dispersion model's fluctuation and eddy clock), and
    the divided method's totals over all processors: "solid", the solid
    volume it gives the cells (sum of (1 - alpha) V), "Vp", the particles'
    volume, and "UTrans", the momentum the step gave the water (the sum of
    the cloud's source over the cells, as the solver uses it).  With -cells,
    also "cells": [[x, y, z, V, solid, S_k, S_eps], ...] for every cell
    holding solid volume or a turbulence source (cell centre, volume, solid
    volume, Crowe's dynamic S_k [W/m^3] and S_eps [kg/(m s^4)] of the step).
    Works in parallel (-parallel on a decomposed case): each processor adds
    the particles it holds, the master prints them all.
    tests/models/test_contacts.py drives it.

Usage
    demEval -case DIR [-particles FILE] -steps N [-every K] [-parallel]
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pipeCloud.H"
#include "IFstream.H"

// One JSON list of the rows of every processor, on the master's output
template<class Row>
void printRows(const List<List<Row>>& perProc)
{
    Sout<< "[";
    const char* sep = "";
    for (const auto& procList : perProc)
    {
        for (const auto& q : procList)
        {
            Sout<< sep << "[";
            forAll(q, k)
            {
                Sout<< (k ? ", " : "") << q[k];
            }
            Sout<< "]";
            sep = ", ";
        }
    }
    Sout<< "]";
}


int main(int argc, char *argv[])
{
    argList::addNote("The particle cloud alone in still water");
    argList::noFunctionObjects();
    argList::addOption("particles", "file", "particles to add: list of (x y z ux uy uz wx wy wz d)");
    argList::addOption("steps", "label", "CFD steps to run");
    argList::addOption("every", "label", "print the particles every this many steps (default 1)");
    argList::addBoolOption("cells", "print the cells holding solid volume or sources");
    argList::addOption("k", "scalar", "uniform turbulent kinetic energy k.water (default 0)");
    argList::addOption("epsilon", "scalar", "uniform dissipation rate epsilon.water (default 1)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "readGravitationalAcceleration.H"

    auto carrierField = [&](const word& name, const dimensionSet& dims, const scalar value)
    {
        return volScalarField
        (
            IOobject(name, runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(name, dims, value)
        );
    };
    volScalarField rhoc(carrierField("rho.water", dimDensity, 998.2));
    volScalarField muc(carrierField("mu.water", dimDynamicViscosity, 1e-3));
    volScalarField alphac(carrierField("alpha.water", dimless, 1));
    volScalarField kc
    (
        carrierField("k.water", sqr(dimVelocity), args.getOrDefault<scalar>("k", 0))
    );
    volScalarField epsilonc
    (
        carrierField("epsilon.water", sqr(dimVelocity)/dimTime, args.getOrDefault<scalar>("epsilon", 1))
    );
    volVectorField Uc
    (
        IOobject("U.water", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    );

    pipeCloud cloud("kinematicCloud", rhoc, Uc, muc, g);
    pipeCfdDem::dividedCoupling& coupling
    (
        pipeCfdDem::dividedCoupling::New(mesh, cloud.particleProperties())
    );

    if (args.found("particles"))
    {
        const fileName file(args.get<fileName>("particles"));
        IFstream is(file);
        if (!is.good())
        {
            FatalErrorInFunction << "cannot read " << file << exit(FatalError);
        }
        const List<FixedList<scalar, 10>> particles(is);
        forAll(particles, i)
        {
            const FixedList<scalar, 10>& q = particles[i];
            const point x(q[0], q[1], q[2]);
            const label celli = mesh.findCell(x);
            // One processor only, also for a point on a processor boundary
            const label owner =
                returnReduce(celli >= 0 ? Pstream::myProcNo() : -1, maxOp<label>());
            if (owner < 0)
            {
                FatalErrorInFunction
                    << "particle " << i << " at " << x << " is outside the mesh"
                    << exit(FatalError);
            }
            if (owner != Pstream::myProcNo())
            {
                continue;
            }
            auto* p = new pipeCloud::parcelType(mesh, x, celli);
            p->d() = q[9];
            p->rho() = cloud.constProps().rho0();
            p->nParticle() = 1;
            p->typeId() = i;
            p->U() = vector(q[3], q[4], q[5]);
            p->angularMomentum() = p->momentOfInertia()*vector(q[6], q[7], q[8]);
            cloud.addParticle(p);
        }
    }

    const label nSteps(args.get<label>("steps"));
    const label every(args.getOrDefault<label>("every", 1));

    auto printState = [&]()
    {
        DynamicList<FixedList<scalar, 15>> local;
        for (const pipeCloud::parcelType& p : cloud)
        {
            const point x(p.position());
            const vector w(p.omega());
            local.append
            (
                FixedList<scalar, 15>
                ({
                    scalar(p.typeId()), x.x(), x.y(), x.z(), p.U().x(), p.U().y(),
                    p.U().z(), w.x(), w.y(), w.z(), p.d(), p.UTurb().x(),
                    p.UTurb().y(), p.UTurb().z(), p.tTurb()
                })
            );
        }
        const scalar solid = gSum(coupling.solidVolume(cloud));
        scalar Vp = 0;
        for (const pipeCloud::parcelType& p : cloud)
        {
            Vp += p.nParticle()*p.volume();
        }
        reduce(Vp, sumOp<scalar>());
        const vector UTrans(gSum(cloud.UTrans().field()));
        DynamicList<FixedList<scalar, 7>> localCells;
        if (args.found("cells"))
        {
            const scalarField& solidV = coupling.solidVolume(cloud);
            const scalarField Sk(coupling.kSource(1)().field());
            const scalarField Seps(coupling.epsilonSource(1)().field());
            // Cell centres are built collectively (their processor patches):
            // on every processor, not only on those holding solids
            const volVectorField& C = mesh.C();
            forAll(solidV, celli)
            {
                if (solidV[celli] > 0 || Sk[celli] > 0)
                {
                    const point& c = C[celli];
                    localCells.append
                    (
                        FixedList<scalar, 7>
                        ({c.x(), c.y(), c.z(), mesh.V()[celli], solidV[celli], Sk[celli], Seps[celli]})
                    );
                }
            }
        }
        List<List<FixedList<scalar, 7>>> allCells(Pstream::nProcs());
        allCells[Pstream::myProcNo()] = localCells;
        Pstream::gatherList(allCells);
        List<List<FixedList<scalar, 15>>> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = local;
        Pstream::gatherList(all);
        if (Pstream::master())
        {
            Sout.precision(17);
            Sout<< "{\"t\": " << runTime.value() << ", \"p\": ";
            printRows(all);
            Sout<< ", \"cells\": ";
            printRows(allCells);
            Sout<< ", \"solid\": " << solid << ", \"Vp\": " << Vp
                << ", \"UTrans\": [" << UTrans.x() << ", " << UTrans.y() << ", "
                << UTrans.z() << "]}" << endl;
        }
    };

    printState();
    for (label stepi = 1; stepi <= nSteps; ++stepi)
    {
        ++runTime;
        coupling.beginStep(runTime.deltaTValue());
        cloud.evolve();
        coupling.finishSources(cloud.UTrans().field(), cloud.UCoeff().field());
        if (stepi % every == 0 || stepi == nSteps)
        {
            printState();
        }
    }
    return 0;
}
