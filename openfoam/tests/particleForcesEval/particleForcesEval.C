/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Application
    particleForcesEval

Description
    Evaluates every force of the case's particleForces on one particle in a
    prescribed carrier flow, U_c = (Uc0 + shear x + strain z) e_z (uniform
    shear gives the uniform vorticity -shear e_y, strain a convective
    acceleration U_z strain e_z), with water properties and a uniform carrier
    volume fraction alpha (default 1), and a uniform gradient G of the
    pressure less the water's hydrostatic head (-pressureGradient, Pa/m;
    the solver's kinematic p = G.x/rho_c), and
    prints one JSON object: the carrier velocity and vorticity seen at the
    particle, Re_p, Crowe's turbulence sources of the particle per second
    (with the cloud's modulationSlip reading), and for each force its explicit part Su and implicit
    coefficient Sp (F = Su + Sp (U_c - U_p)), and its non-coupled part
    (gravity is one: it does not act on the carrier).  With -steps N it then
    applies the cloud functions' per-step action N times (fluidTorque: the
    spin under the fluid torque) and prints the spin history.  tests/models/test_forces.py compares
    them with hand formulas, in magnitude and direction.  With -states FILE
    it prints, instead, one line of forces for each carrier and particle
    state of the file (the lift map, pycase.liftmap).

Usage
    particleForcesEval -case DIR [-position "(x y z)"] [-Up "(u v w)"]
        [-spin "(wx wy wz)"] [-UTurb "(ux uy uz)"] [-Uc0 U] [-shear S] [-strain A] [-d D] [-rhoP RHO]
        [-alpha ALPHA] [-pressureGradient "(gx gy gz)"]
        [-steps N -dt DT]
    particleForcesEval -case DIR -states FILE [-position "(x y z)"] [-d D] [-rhoP RHO]
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pipeCloud.H"
#include "IFstream.H"

int main(int argc, char *argv[])
{
    argList::addNote("Particle forces on one particle in a uniform shear flow");
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("position", "point", "particle centre");
    argList::addOption("Up", "vector", "particle velocity");
    argList::addOption("spin", "vector", "particle angular velocity");
    argList::addOption
    (
        "UTurb",
        "vector",
        "the random walk's u' held by the particle, added to the carrier velocity it sees"
    );
    argList::addOption("Uc0", "scalar", "carrier axial velocity at x = 0");
    argList::addOption("shear", "scalar", "carrier dU_z/dx");
    argList::addOption("strain", "scalar", "carrier dU_z/dz (convective acceleration)");
    argList::addOption("d", "scalar", "particle diameter");
    argList::addOption("rhoP", "scalar", "particle density");
    argList::addOption("alpha", "scalar", "carrier volume fraction (uniform; default 1)");
    argList::addOption
    (
        "pressureGradient",
        "vector",
        "gradient of the pressure less the hydrostatic head, Pa/m (uniform; default 0)"
    );
    argList::addOption
    (
        "states",
        "file",
        "instead, one line of forces for each state of the file (their number,"
        " then per state: Uc0 shear Up(3) spin(3) UTurb(3)), the particle at the"
        " centre of the cell holding -position, the carrier (Uc0 + shear (x - x_p)) e_z"
    );
    argList::addOption("steps", "label", "then apply the cloud functions' postMove this many times");
    argList::addOption("dt", "scalar", "step of those postMove calls");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "readGravitationalAcceleration.H"

    const point position(args.getOrDefault<point>("position", point(0, 0, 0.3)));
    const vector Up(args.getOrDefault<vector>("Up", Zero));
    const vector spin(args.getOrDefault<vector>("spin", Zero));
    const vector UTurb(args.getOrDefault<vector>("UTurb", Zero));
    scalar Uc0(args.getOrDefault<scalar>("Uc0", 0));
    scalar shear(args.getOrDefault<scalar>("shear", 0));
    const scalar strain(args.getOrDefault<scalar>("strain", 0));
    scalar xOrigin = 0;  // -states: the particle's x, so that it sees Uc0
    auto carrierU = [&](const point& x)
    {
        return vector(0, 0, Uc0 + shear*(x.x() - xOrigin) + strain*x.z());
    };
    const scalar d(args.getOrDefault<scalar>("d", 2e-3));
    const scalar rhoP(args.getOrDefault<scalar>("rhoP", 2450));
    const scalar alpha(args.getOrDefault<scalar>("alpha", 1));
    const vector pressureGradient(args.getOrDefault<vector>("pressureGradient", Zero));

    auto carrierField = [&](const word& name, const dimensionSet& dims, const scalar value)
    {
        return volScalarField
        (
            IOobject(name, runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(name, dims, value)
        );
    };
    const scalar rhoWater = 998.2;
    volScalarField rhoc(carrierField("rho.water", dimDensity, rhoWater));
    volScalarField muc(carrierField("mu.water", dimDynamicViscosity, 1e-3));
    volScalarField alphac(carrierField("alpha.water", dimless, alpha));

    // The solver's p: kinematic, the hydrostatic head removed
    volScalarField pressure(carrierField("p", dimPressure/dimDensity, 0));
    pressure.primitiveFieldRef() = (mesh.C().primitiveField() & pressureGradient)/rhoWater;
    forAll(pressure.boundaryField(), patchi)
    {
        pressure.boundaryFieldRef()[patchi] ==
            (mesh.C().boundaryField()[patchi] & pressureGradient)/rhoWater;
    }

    volVectorField Uc
    (
        IOobject("U.water", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    );
    const volVectorField& C = mesh.C();
    auto setCarrier = [&]()
    {
        forAll(Uc, celli)
        {
            Uc[celli] = carrierU(C[celli]);
        }
        forAll(Uc.boundaryField(), patchi)
        {
            fvPatchVectorField& Up = Uc.boundaryFieldRef()[patchi];
            const fvPatchVectorField& Cp = C.boundaryField()[patchi];
            forAll(Up, facei)
            {
                Up[facei] = carrierU(Cp[facei]);
            }
        }
    };
    setCarrier();

    pipeCloud cloud("kinematicCloud", rhoc, Uc, muc, g);

    const label celli = mesh.findCell(position);
    if (celli < 0)
    {
        FatalErrorInFunction
            << "position " << position << " is outside the mesh" << exit(FatalError);
    }
    if (args.found("states"))
    {
        // One JSON line per state of the file: the carrier
        // (Uc0 + shear (x - x_p)) e_z, the particle's velocity, spin and u'.
        // The particle sits at the centre of the cell holding -position,
        // where the cellPoint interpolation gives the cell's own value, so
        // that it sees Uc0 exactly; the interpolations and the cached
        // fields (vorticity) are rebuilt for each carrier.
        const point centre = mesh.C()[celli];
        xOrigin = centre.x();
        IFstream is(args.get<fileName>("states"));
        Sout.precision(12);
        label nStates = 0;
        is >> nStates;
        scalarList state(11);
        for (label statei = 0; statei < nStates; ++statei)
        {
            for (scalar& value : state)
            {
                is >> value;
            }
            Uc0 = state[0];
            shear = state[1];
            setCarrier();
            pipeCloud::parcelType q(mesh, centre, celli);
            q.d() = d;
            q.rho() = rhoP;
            q.nParticle() = 1;
            q.U() = vector(state[2], state[3], state[4]);
            q.angularMomentum() =
                q.momentOfInertia()*vector(state[5], state[6], state[7]);
            cloud.forces().cacheFields(true);
            pipeCloud::parcelType::trackingData td(cloud);
            q.setCellValues(cloud, td);
            q.UTurb() = vector(state[8], state[9], state[10]);
            td.Uc() += q.UTurb();
            const scalar mass = q.mass();
            const scalar Re = q.Re(td);
            Sout<< "{\"Uc\": [" << td.Uc().x() << ", " << td.Uc().y() << ", "
                << td.Uc().z() << "], \"Re\": " << Re << ", \"forces\": {";
            const char* sep = "";
            forAll(cloud.forces(), i)
            {
                const auto& force = cloud.forces()[i];
                const forceSuSp f = force.calcCoupled
                (
                    q, td, runTime.deltaTValue(), mass, Re, td.muc()
                );
                Sout<< sep << "\"" << force.type() << "\": {\"Su\": [" << f.Su().x()
                    << ", " << f.Su().y() << ", " << f.Su().z() << "], \"Sp\": "
                    << f.Sp() << "}";
                sep = ", ";
            }
            Sout<< "}}" << endl;
            cloud.forces().cacheFields(false);
        }
        return 0;
    }

    pipeCloud::parcelType p(mesh, position, celli);
    p.d() = d;
    p.rho() = rhoP;
    p.nParticle() = 1;
    p.U() = Up;
    p.angularMomentum() = p.momentOfInertia()*spin;

    pipeCloud::parcelType::trackingData td(cloud);
    cloud.forces().cacheFields(true);
    p.setCellValues(cloud, td);
    // As KinematicParcel::calcDispersion leaves it: the eddy's u' held by the
    // particle and added to the carrier velocity every force sees
    p.UTurb() = UTurb;
    td.Uc() += UTurb;

    const scalar mass = p.mass();
    const scalar Re = p.Re(td);
    const vector omega
    (
        fvc::curl(Uc)()[celli]
    );

    // The cached pressure gradient in the particle's cell (fullPressureGradient)
    const volVectorField* gradpPtr = mesh.findObject<volVectorField>("gradp");
    const vector gradpCell(gradpPtr ? (*gradpPtr)[celli] : vector::zero);

    Sout.precision(12);
    Sout<< "{\"Uc\": [" << td.Uc().x() << ", " << td.Uc().y() << ", " << td.Uc().z()
        << "], \"omega_cell\": [" << omega.x() << ", " << omega.y() << ", " << omega.z()
        << "], \"gradp_cell\": [" << gradpCell.x() << ", " << gradpCell.y() << ", " << gradpCell.z()
        << "], \"Re\": " << Re << ", \"mass\": " << mass;
    // Crowe's sources of this one particle per second, with the cloud's
    // modulationSlip reading (PipeParcel::croweEnergies)
    const Pair<scalar> crowe = p.croweEnergies
    (
        td, 1, 1,
        pipeCfdDem::dividedCoupling::readModulationMeanSlip
        (
            cloud.solution().dict()
        )
    );
    Sout<< ", \"crowe\": {\"k_power_W\": " << crowe.first()
        << ", \"epsilon_rate\": " << crowe.second() << "}, \"forces\": {";
    const char* sep = "";
    forAll(cloud.forces(), i)
    {
        const auto& force = cloud.forces()[i];
        const scalar dt = runTime.deltaTValue();
        const forceSuSp f = force.calcCoupled(p, td, dt, mass, Re, td.muc());
        const forceSuSp nc = force.calcNonCoupled(p, td, dt, mass, Re, td.muc());
        Sout<< sep << "\"" << force.type() << "\": {\"Su\": [" << f.Su().x() << ", "
            << f.Su().y() << ", " << f.Su().z() << "], \"Sp\": " << f.Sp()
            << ", \"Su_noncoupled\": [" << nc.Su().x() << ", " << nc.Su().y() << ", "
            << nc.Su().z() << "]}";
        sep = ", ";
    }
    Sout<< "}";

    // The cloud functions' per-step action on the particle (fluidTorque:
    // the spin under the fluid torque), as the tracking applies it.
    const label nSteps(args.getOrDefault<label>("steps", 0));
    const scalar stepDt(args.getOrDefault<scalar>("dt", 1e-4));
    Sout<< ", \"spin_history\": [";
    cloud.functions().preEvolve();
    for (label stepi = 0; stepi <= nSteps; ++stepi)
    {
        const vector w(p.omega());
        Sout<< (stepi ? ", " : "") << "[" << stepi*stepDt << ", " << w.x() << ", "
            << w.y() << ", " << w.z() << "]";
        bool keep = true;
        if (stepi < nSteps)
        {
            cloud.functions().postMove(p, stepDt, p.position(), keep);
        }
    }
    Sout<< "]}" << endl;

    cloud.forces().cacheFields(false);
    return 0;
}
