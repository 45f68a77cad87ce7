"""Single particles in real solver runs (docs/models.md, Particle motion): a bead settling in
still water reaches the Di Felice (Dallavalle) terminal velocity; a neutrally
buoyant one stays at rest (buoyancy counted exactly once)."""
import math

import numpy as np
import pytest
from foamlib import FoamFile
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from pycase import casegen, runner
from pycase.config import WATER_DENSITY, WATER_VISCOSITY, make_config
from pycase.post.readers import cloud_at_times

pytestmark = pytest.mark.solver
G = 9.81


def still_water_case(tmp_path, rho_p, z0=0.45, end_time=0.5, fluid_forces=None, write_interval=None,
                     dem_loop="openfoam"):
    """One particle at rest on the axis of a coarse, short pipe of still,
    laminar water; one-way coupled and without turbulent dispersion, so that
    only the particle forces act.  fluid_forces: the cloud's fluidForces
    (default: the case's); dem_loop: the DEM loop (docs/models.md, The DEM loop)."""
    cfg = make_config("smoke", end_time=end_time, dem_loop=dem_loop)
    cfg.mesh.n_core, cfg.mesh.n_radial, cfg.mesh.n_axial = 4, 3, 30
    cfg.material.rho_p = rho_p
    if write_interval:
        cfg.timing.write_interval = write_interval
    cfg.validate()
    case = casegen.generate(cfg, tmp_path / f"rho{rho_p:g}{fluid_forces or ''}-{dem_loop}")
    if fluid_forces:
        with FoamFile(case / "constant" / "kinematicCloudProperties") as f:
            f["solution"]["fluidForces"] = fluid_forces
    with FoamFile(case / "system" / "caseParameters") as f:
        f["Uf"] = 0.0
        f["injectionModel"] = "manual"
        f["cloudCoupled"] = False
        f["dispersionModel"] = "none"
    # Still water is laminar (k-epsilon has nothing to live on at U = 0).
    with FoamFile(case / "constant" / "turbulenceProperties.water") as f:
        f["simulationType"] = "laminar"
    positions = FoamFile(case / "constant" / "kinematicCloudPositions")
    positions[None] = [[0.0, 0.0, z0]]
    positions.class_ = "vectorField"
    runner.run_case(case, quiet=True)
    return case, cfg


def test_terminal_settling_velocity(tmp_path, built):
    # Terminal velocity of a 2 mm bead (rho 2450) in water with Di Felice's
    # C_d0 = (0.63 + 4.8/sqrt(Re))^2 (Dallavalle) at eps = 1:
    #   (rho_p - rho_f) g pi d^3/6 = (pi/8) C_d0 rho_f d^2 v^2
    # solved here for v (about 0.23 m/s, Re ~ 460).
    d, rho_p = 2e-3, 2450.0
    nu = WATER_VISCOSITY / WATER_DENSITY

    def balance(v):
        re = v * d / nu
        cd = (0.63 + 4.8 / math.sqrt(re)) ** 2
        return (rho_p - WATER_DENSITY) * G * d / 6 - cd * WATER_DENSITY * v**2 / 8

    v_terminal = brentq(balance, 0.01, 1.0)
    assert v_terminal == pytest.approx(0.23, abs=0.01)

    case, cfg = still_water_case(tmp_path, rho_p)
    clouds = cloud_at_times(case, [0.4, 0.45, 0.5])
    for t, c in clouds.items():
        assert c["U"].shape == (1, 3), f"one particle expected at t = {t}"
        # Falls straight down (still water, on the axis); within 2 % of terminal:
        # the fluid fraction at the particle (eps ~ 0.99 in its cell) changes
        # the drag by under 1 %.
        assert abs(c["U"][0, 0]) < 1e-3 and abs(c["U"][0, 1]) < 1e-3
        assert -c["U"][0, 2] == pytest.approx(v_terminal, rel=0.02)


def test_settling_from_rest_follows_the_drag_law(tmp_path, built):
    # A 2 mm bead (rho 2450) released from rest in still water, integrated here:
    #   (rho_p + C_vm rho_f) V dv/dt = (rho_p - rho_f) V g - (pi/8) rho_f d^2 C_d0 v^2
    # with Dallavalle's C_d0 (Di Felice at eps = 1) and C_vm = 0.5 (the case's
    # virtual mass).  It reaches 0.21, 0.39, 0.76 and 0.96 of terminal at 0.01,
    # 0.02, 0.05 and 0.1 s: the solver's velocity must follow within 0.5 %, with the
    # fluid forces evaluated once per CFD step (the case's default) and at
    # every DEM sub-step (OpenFOAM's way).  Measured: +0.01, -0.01, -0.11 and
    # -0.27 % at 0.01, 0.02, 0.05 and 0.1 s (the fluid fraction at the particle, eps ~ 0.99
    # in its cell, as in the terminal test).  The bead starts when it is
    # injected: v1912 tracked an injected parcel over its first step twice,
    # which gave it a head start of one CFD step (+1.9 % at 0.01 s, +0.9 % at
    # 0.02 s) until PipeParcel::move took the injection time as its start.
    # The two ways differ by the change of the drag coefficient over one
    # 2e-4 s step: measured under 0.05 %, asserted 0.1 %.  The flat DEM loop
    # holds the forces per CFD step too, and integrates each sub-step in one
    # implicit Euler piece where OpenFOAM's loop splits it in four (maxCo
    # 0.3); the two differ by about n (h/tau_p)^2 after n steps of h: measured
    # -3.5e-5 at 0.01 s to -1.7e-5 at 0.1 s, asserted 1e-4.
    d, rho_p, cvm = 2e-3, 2450.0, 0.5
    nu = WATER_VISCOSITY / WATER_DENSITY
    volume = math.pi * d**3 / 6

    def dvdt(_, v):
        drag = math.pi / 8 * WATER_DENSITY * d**2 * (0.63 * v[0] + 4.8 * math.sqrt(max(v[0], 0) * nu / d)) ** 2
        return [((rho_p - WATER_DENSITY) * volume * G - drag) / ((rho_p + cvm * WATER_DENSITY) * volume)]

    times = [0.01, 0.02, 0.05, 0.1]
    reference = solve_ivp(dvdt, (0, 0.1), [0.0], t_eval=times, rtol=1e-10, atol=1e-12).y[0]
    velocities = {}
    for mode, loop in (("perCfdStep", "openfoam"), ("perDemStep", "openfoam"), ("perCfdStep", "flat")):
        case, _ = still_water_case(tmp_path, rho_p, end_time=0.1, fluid_forces=mode, write_interval=0.01,
                                   dem_loop=loop)
        clouds = cloud_at_times(case, times)
        velocities[mode if loop == "openfoam" else loop] = np.array([-clouds[t]["U"][0, 2] for t in times])
        np.testing.assert_allclose(velocities[mode if loop == "openfoam" else loop], reference, rtol=0.005)
    np.testing.assert_allclose(velocities["perCfdStep"], velocities["perDemStep"], rtol=1e-3)
    np.testing.assert_allclose(velocities["flat"], velocities["perCfdStep"], rtol=1e-4)
    print("v/v_ref:", {m: np.round(v / reference, 5).tolist() for m, v in velocities.items()},
          "reference (m/s):", np.round(reference, 4).tolist())


def test_neutrally_buoyant_particle_stays_at_rest(tmp_path, built):
    # rho_p = rho_f: gravity (with its buoyancy factor 1 - rho_f/rho_p) is
    # zero, and so is the paper's pressure-gradient force -V_p grad p (the
    # solver's p has the hydrostatic head removed: still water has none left).
    case, _ = still_water_case(tmp_path, WATER_DENSITY, end_time=1.0)
    c = cloud_at_times(case, [1.0])[1.0]
    assert c["U"].shape == (1, 3)
    assert np.linalg.norm(c["U"][0]) < 1e-4
    assert c["points"][0, 2] == pytest.approx(0.45, abs=1e-4)
