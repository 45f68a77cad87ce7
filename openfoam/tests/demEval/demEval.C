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
    start.  After every -every K CFD steps the master prints one JSON line:
        {"t": time, "p": [[tag, x, y, z, ux, uy, uz, wx, wy, wz, d], ...]}
    Works in parallel (-parallel on a decomposed case): each processor adds
    the particles it holds, the master prints them all.
    tests/test_contacts.py drives it.

Usage
    demEval -case DIR [-particles FILE] -steps N [-every K] [-parallel]
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pipeCloud.H"
#include "IFstream.H"

int main(int argc, char *argv[])
{
    argList::addNote("The particle cloud alone in still water");
    argList::noFunctionObjects();
    argList::addOption("particles", "file", "particles to add: list of (x y z ux uy uz wx wy wz d)");
    argList::addOption("steps", "label", "CFD steps to run");
    argList::addOption("every", "label", "print the particles every this many steps (default 1)");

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
    volVectorField Uc
    (
        IOobject("U.water", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    );

    pipeCloud cloud("kinematicCloud", rhoc, Uc, muc, g);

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
            if (returnReduce(celli, maxOp<label>()) < 0)
            {
                FatalErrorInFunction
                    << "particle " << i << " at " << x << " is outside the mesh"
                    << exit(FatalError);
            }
            if (celli < 0)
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
        DynamicList<FixedList<scalar, 11>> local;
        for (const pipeCloud::parcelType& p : cloud)
        {
            const point x(p.position());
            const vector w(p.omega());
            local.append
            (
                FixedList<scalar, 11>
                ({
                    scalar(p.typeId()), x.x(), x.y(), x.z(), p.U().x(), p.U().y(),
                    p.U().z(), w.x(), w.y(), w.z(), p.d()
                })
            );
        }
        List<List<FixedList<scalar, 11>>> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = local;
        Pstream::gatherList(all);
        if (Pstream::master())
        {
            Sout.precision(12);
            Sout<< "{\"t\": " << runTime.value() << ", \"p\": [";
            const char* sep = "";
            for (const auto& procList : all)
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
            Sout<< "]}" << endl;
        }
    };

    printState();
    for (label stepi = 1; stepi <= nSteps; ++stepi)
    {
        ++runTime;
        cloud.evolve();
        if (stepi % every == 0 || stepi == nSteps)
        {
            printState();
        }
    }
    return 0;
}
