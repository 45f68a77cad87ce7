"""Hertz-Mindlin contacts, collision counting and the inlet injection, run by
the compiled cloud in still water (openfoam/tests/demEval, pycase.contacts).

Reference numbers are written here, independent of the C++: Hertz's contact
time T_h = 2.87 (m*^2/(R* E*^2 v))^(1/5) (docs/models.md, Contacts), rigid-body impulse
theory for oblique impacts, and the restitution the contact law must give.
The DEM step in the precise tests is 2e-6 s (100-160 steps per contact, so a
contact time is read to about 1 %); the paper's 2e-5 s step is tested too.
"""
import math

import numpy as np
import pytest
from foamlib import FoamFile

from pycase import casegen, contacts, foamenv
from pycase.config import WATER_DENSITY, make_config
from pycase.contacts import POS, SPIN, VEL
from pycase.mesh import insertion_radius, ogrid

pytestmark = pytest.mark.solver

D = 2e-3
R = D / 2
RHO_P = 2450.0
MASS = RHO_P * math.pi * D**3 / 6
E_STAR = 1.0 / (2 * (1 - 0.3**2) / 1e7)  # particle-particle and particle-wall (same material)
Z0 = 0.3  # mid-pipe of the smoke mesh, inside the counting window below
WINDOW = (0.2, 0.4)
FINE = 2e-6  # s, DEM (= CFD) step of the precise tests
PAPER_DEM, PAPER_CFD = 2e-5, 2e-4


def hertz_time(m_star, r_star, v):
    return 2.87 * (m_star**2 / (r_star * E_STAR**2 * v)) ** 0.2


def dem_case(tmp, *, dt_cfd=FINE, dt_dem=FINE, e=0.85, mu_pp=0.1, mu_pw=0.2, mu_roll=0.0, gravity=None, cv=0.01,
             uf=4.5, injection=False, n_procs=1, volume_spread=None, dem_loop="openfoam", flat_wall=None,
             smoothing_width=0.0):
    """The smoke case's mesh and cloud with only the contact models (no fluid
    forces, no dispersion, no fluid torque), optionally gravity and injection,
    with either DEM loop (the flat loop's wall is the round pipe unless
    flat_wall says "mesh")."""
    cfg = make_config("smoke", cv=cv, uf=uf, n_procs=n_procs, volume_spread=volume_spread, dem_loop=dem_loop,
                      flat_wall=flat_wall)
    cfg.timing.dt_cfd, cfg.timing.dt_dem = dt_cfd, dt_dem
    cfg.material.restitution_pp = cfg.material.restitution_pw = e
    cfg.material.friction_pp, cfg.material.friction_pw = mu_pp, mu_pw
    cfg.material.rolling_friction_pp = cfg.material.rolling_friction_pw = mu_roll
    cfg.sampling.collision_z_min, cfg.sampling.collision_z_max = WINDOW
    cfg.smoothing_width = smoothing_width
    cfg.validate()
    case = casegen.generate(cfg, tmp / "case")
    with FoamFile(case / "constant" / "kinematicCloudProperties") as f:
        f["subModels"]["particleForces"] = {"gravity": None} if gravity is not None else {}
        f["subModels"]["dispersionModel"] = "none"
        if not injection:
            f["subModels"]["injectionModels"] = {}
        f["cloudFunctions"] = {"collisionCounter": {"type": "collisionCounter", "zMin": WINDOW[0],
                                                    "zMax": WINDOW[1]}}
    with FoamFile(case / "constant" / "g") as f:
        f["value"] = list(gravity if gravity is not None else (0.0, 0.0, -9.81))
    env = foamenv.environment()
    import subprocess
    subprocess.run(["blockMesh"], cwd=case, env=env, capture_output=True, check=True)
    if n_procs > 1:
        subprocess.run(["decomposePar", "-force"], cwd=case, env=env, capture_output=True, check=True)
    return case, cfg


def facet_normal(k=0):
    """Outward unit normal of wall facet k: the 32 wall points sit at multiples
    of 11.25 deg from 0 (block corners at 45 deg), the facet middles between."""
    phi = math.pi / 32 + k * math.pi / 16
    return np.array([math.cos(phi), math.sin(phi), 0.0])


def inscribed(cfg):
    return ogrid(cfg.mesh).inscribed_radius


def particle(pos, vel=(0, 0, 0), spin=(0, 0, 0), d=D):
    return [*pos, *vel, *spin, d]


def wall_overlaps(states, cfg, w, tag=0):
    """Overlap with the facet of outward normal w at every output time."""
    return np.array([R - (inscribed(cfg) - rows[tag, POS] @ w) for _, rows, *_ in states])


def fire_at_wall(tmp, v, e=0.85, steps=None, dt=FINE, v_t=0.0, mu_pw=0.2):
    case, cfg = dem_case(tmp, dt_cfd=dt, dt_dem=dt, e=e, mu_pw=mu_pw)
    w = facet_normal(0)
    gap = 0.05e-3
    start = (inscribed(cfg) - R - gap) * w + np.array([0, 0, Z0])
    contact = hertz_time(MASS, R, v)
    steps = steps or int((gap / v + 1.5 * contact) / dt) + 5
    states = contacts.evolve(case, [particle(start, v * w + np.array([0, 0, v_t]))], steps)
    return case, cfg, w, states


@pytest.mark.parametrize("v", [0.1, 1.0])
def test_head_on_wall_impact(tmp_path, built, v):
    case, cfg, w, states = fire_at_wall(tmp_path, v)
    after = states[-1][1][0]
    assert wall_overlaps(states, cfg, w)[-1] < 0, "the particle must have left the wall"
    # Rebound straight back along the normal, e = 0.85 +- 0.01 (the law gives 0.8546)
    assert after[VEL] @ w == pytest.approx(-0.85 * v, abs=0.01 * v)
    assert np.linalg.norm(after[VEL] - (after[VEL] @ w) * w) < 1e-6 * v
    # Contact time within 5 % of Hertz's (the damped law: +1.7 %)
    duration = np.count_nonzero(wall_overlaps(states, cfg, w) > 0) * FINE
    assert duration == pytest.approx(hertz_time(MASS, R, v), rel=0.05)
    # Never attractive: the wall only ever pushes the particle away (-w)
    normal_speed = np.array([rows[0, VEL] @ w for _, rows, *_ in states])
    assert np.all(np.diff(normal_speed) <= 1e-12)
    counts = contacts.collision_totals(case)
    assert counts == {"pp_window": 0, "pw_window": 1, "pp_all": 0, "pw_all": 1}


def test_elastic_wall_impact_conserves_energy(tmp_path, built):
    v = 1.0
    case, cfg, w, states = fire_at_wall(tmp_path, v, e=1.0)
    after = states[-1][1][0]
    # Undamped: the energy is kept to the integrator's error (2e-7 measured);
    # 1e-4 would catch a restitution of 0.99995
    assert 0.5 * MASS * after[VEL] @ after[VEL] == pytest.approx(0.5 * MASS * v**2, rel=1e-4)
    # and the contact lasts Hertz's time: 117 steps, within one (0.85 %)
    duration = np.count_nonzero(wall_overlaps(states, cfg, w) > 0) * FINE
    assert duration == pytest.approx(hertz_time(MASS, R, v), rel=0.01)


def pair_states(tmp, v_rel, e=0.85, dt_cfd=FINE, dt_dem=FINE, n_procs=1, along=(1.0, 0.0, 0.0), gap=0.05e-3):
    """Two particles approaching head on at relative speed v_rel along `along`, through (0, 0, Z0)."""
    case, cfg = dem_case(tmp, dt_cfd=dt_cfd, dt_dem=dt_dem, e=e, n_procs=n_procs)
    n = np.array(along)
    centre = np.array([0.0, 0.0, Z0])
    steps = int((gap / v_rel + 1.5 * hertz_time(MASS / 2, R / 2, v_rel)) / dt_cfd) + 5
    pts = [particle(centre - (R + gap / 2) * n, 0.5 * v_rel * n),
           particle(centre + (R + gap / 2) * n, -0.5 * v_rel * n)]
    return case, n, contacts.evolve(case, pts, steps)


def separation(rows, n):
    return (rows[1, POS] - rows[0, POS]) @ n


@pytest.mark.parametrize("v", [0.1, 1.0])
def test_head_on_pair_impact(tmp_path, built, v):
    case, n, states = pair_states(tmp_path, v)
    after = states[-1][1]
    assert separation(after, n) > D
    v_rel_after = (after[1, VEL] - after[0, VEL]) @ n
    assert v_rel_after == pytest.approx(0.85 * v, abs=0.01 * v)
    # Momentum is conserved exactly (equal and opposite contact forces)
    assert np.linalg.norm(after[0, VEL] + after[1, VEL]) < 1e-9 * v
    duration = sum(separation(rows, n) < D for _, rows, *_ in states) * FINE
    assert duration == pytest.approx(hertz_time(MASS / 2, R / 2, v), rel=0.05)
    assert contacts.collision_totals(case)["pp_window"] == 1


def test_elastic_pair_impact_conserves_energy(tmp_path, built):
    case, n, states = pair_states(tmp_path, 1.0, e=1.0)
    after = states[-1][1]
    energy = 0.5 * MASS * sum(after[i, VEL] @ after[i, VEL] for i in range(2))
    assert energy == pytest.approx(2 * 0.5 * MASS * 0.5**2, rel=1e-4)  # kept to 1.1e-6 measured; as the wall's


def test_paper_dem_step_still_resolves_the_contact(tmp_path, built):
    # 2 mm beads at 1 m/s with the paper's 2e-5 s step: 10 steps per contact
    case, n, states = pair_states(tmp_path, 1.0, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM)
    after = states[-1][1]
    assert (after[1, VEL] - after[0, VEL]) @ n == pytest.approx(0.85, abs=0.02)


def assert_sliding_rebound(after, w, v_n, v_t, mu):
    """Impulse theory of an impact that slides throughout, for the bead's
    state `after` it, fired at v_n along w with v_t along the pipe."""
    e = -(after[VEL] @ w) / v_n  # the normal rebound of this very impact
    assert e == pytest.approx(0.85, abs=0.01)
    jt = mu * (1 + e) * v_n
    assert after[VEL][2] == pytest.approx(v_t - jt, rel=0.01)
    spin_axis = -np.cross(w, [0.0, 0.0, 1.0])
    assert after[SPIN] @ spin_axis == pytest.approx(2.5 * jt / R, rel=0.02)
    assert np.linalg.norm(after[SPIN] - (after[SPIN] @ spin_axis) * spin_axis) < 1e-6 * np.linalg.norm(after[SPIN])


def test_oblique_sliding_wall_impact(tmp_path, built):
    """v_n = 1 m/s into the wall, v_t = 3 m/s along it, mu = 0.2: the contact
    slides throughout (v_t > 3.5 mu (1 + e) v_n = 1.29 m/s), so impulse theory
    gives J_t = mu J_n, J_n = m (1 + e) v_n:
        v_t' = v_t - mu (1 + e) v_n,  omega' = (5/2) mu (1 + e) v_n / R about -(w x e_z)."""
    v_n, v_t, mu = 1.0, 3.0, 0.2
    case, cfg, w, states = fire_at_wall(tmp_path, v_n, v_t=v_t, mu_pw=mu)
    assert_sliding_rebound(states[-1][1][0], w, v_n, v_t, mu)


def test_oblique_sticking_wall_impact(tmp_path, built):
    """v_t = 0.2 m/s < 3.5 mu (1 + e) v_n: rigid-body theory would end in
    rolling, v_t' = (5/7) v_t, omega' R = v_t'; the Mindlin spring is
    compliant (Maw, Barber & Fawcett 1976), its tangential oscillation faster
    than the normal one, so where the contact point ends is not the rigid
    limit (here it leaves still slipping forward at about half v_t).  What
    holds for any tangential law at a flat facet: the wall's tangential force
    acts at the contact point, so the angular momentum about it is kept,
    m R v_t' + I omega' = m R v_t with I = (2/5) m R^2, i.e.
    v_t' + (2/5) omega' R = v_t (to round-off: the torque is R x F_t of the
    same force); the bead slows and spins forwards, and the friction only
    ever lowers the contact point's slip, 0 <= v_t' - omega' R < v_t."""
    v_n, v_t = 1.0, 0.2
    case, cfg, w, states = fire_at_wall(tmp_path, v_n, v_t=v_t)
    after = states[-1][1][0]
    spin_axis = -np.cross(w, [0.0, 0.0, 1.0])
    spin_r = (after[SPIN] @ spin_axis) * R
    assert 0 < after[VEL][2] < v_t and spin_r > 0
    assert after[VEL][2] + 0.4 * spin_r == pytest.approx(v_t, rel=1e-9)
    assert 0 <= after[VEL][2] - spin_r < v_t
    print(f"sticking impact: v_t' = {after[VEL][2]:.4f} m/s (rigid {5 / 7 * v_t:.4f}), omega' R = {spin_r:.4f} m/s")


def test_wall_collisions_are_counted_once_each(tmp_path, built):
    """8 particles fired at 8 facets inside the window and 2 below it, with the
    paper's steps: exactly 8 wall collisions in the window, 10 in the pipe."""
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM)
    pts = []
    for k, z in [(k, Z0) for k in range(0, 32, 4)] + [(2, 0.1), (18, 0.1)]:
        w = facet_normal(k)
        pts.append(particle((inscribed(cfg) - R - 0.2e-3) * w + [0, 0, z], 0.5 * w))
    states = contacts.evolve(case, pts, steps=50)
    assert contacts.collision_totals(case) == {"pp_window": 0, "pw_window": 8, "pp_all": 0, "pw_all": 10}
    assert len(states[-1][1]) == 10


def test_resting_contacts_count_once(tmp_path, built):
    """Gravity presses a stack of two particles against a facet: A on the wall,
    B on A, both placed at their static Hertz overlaps delta = (F/k)^(2/3),
    k = (4/3) E* sqrt(R*).  Over 0.04 s (2000 DEM steps) in contact: one
    wall and one pair collision, and they stay put."""
    w = facet_normal(0)
    g = 9.81
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, gravity=tuple(g * w))
    weight = MASS * g * (1 - WATER_DENSITY / RHO_P)  # OpenFOAM's gravity force includes buoyancy
    delta_wall = (2 * weight / (4 / 3 * E_STAR * math.sqrt(R))) ** (2 / 3)
    delta_pair = (weight / (4 / 3 * E_STAR * math.sqrt(R / 2))) ** (2 / 3)
    a = (inscribed(cfg) - R + delta_wall) * w + [0, 0, Z0]
    b = a - (D - delta_pair) * w
    states = contacts.evolve(case, [particle(a), particle(b)], steps=200, every=200)
    assert contacts.collision_totals(case) == {"pp_window": 1, "pw_window": 1, "pp_all": 1, "pw_all": 1}
    moved = np.abs(states[-1][1][:, POS] - states[0][1][:, POS]).max()
    assert moved < 0.01 * delta_pair


@pytest.mark.parametrize("mu_roll", [0.0, 0.01])
def test_rolling_friction_brakes_a_spinning_resting_particle(tmp_path, built, mu_roll):
    """A particle resting on a facet under gravity spins about the facet normal
    (no slip at the contact point, so no sliding friction): rolling friction
    brakes it at the constant rate mu_r F_n R / I, I = (2/5) m R^2; without it
    the spin stays."""
    w = facet_normal(0)
    g = 9.81
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, gravity=tuple(g * w), mu_roll=mu_roll)
    weight = MASS * g * (1 - WATER_DENSITY / RHO_P)
    delta = (weight / (4 / 3 * E_STAR * math.sqrt(R))) ** (2 / 3)
    a = (inscribed(cfg) - R + delta) * w + [0, 0, Z0]
    omega0, steps = 100.0, 200
    states = contacts.evolve(case, [particle(a, spin=omega0 * w)], steps=steps, every=steps)
    braking = mu_roll * weight * R / (0.4 * MASS * R**2)  # 145 rad/s^2 for mu_r = 0.01
    assert states[-1][1][0, SPIN] @ w == pytest.approx(omega0 - braking * steps * PAPER_CFD, rel=2e-3)


def test_slow_pair_contact_over_many_steps_counts_once(tmp_path, built):
    # 5 mm/s: the contact lasts T_h = 5.9e-4 s, 29 DEM steps over 3 CFD steps
    case, n, states = pair_states(tmp_path, 0.005, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, gap=0.005e-3)
    assert separation(states[-1][1], n) > D
    assert contacts.collision_totals(case)["pp_all"] == 1


def test_pair_across_processor_boundary_counted_once(tmp_path, built):
    """The smoke mesh on 2 processors is cut at z = 0.3 m (simple 1 1 2): a pair
    colliding across the cut is one collision and rebounds as in serial."""
    serial_case, n, serial = pair_states(tmp_path / "serial", 1.0, along=(0.0, 0.0, 1.0))
    parallel_case, n, parallel = pair_states(tmp_path / "parallel", 1.0, along=(0.0, 0.0, 1.0), n_procs=2)
    assert contacts.collision_totals(parallel_case) == contacts.collision_totals(serial_case)
    assert contacts.collision_totals(parallel_case)["pp_all"] == 1
    assert len(parallel[-1][1]) == 2
    np.testing.assert_allclose(parallel[-1][1][:, VEL], serial[-1][1][:, VEL], atol=1e-9)


@pytest.mark.parametrize("loop", ["openfoam", "flat"])
@pytest.mark.parametrize("dt_cfd", [PAPER_CFD, 1e-3])
def test_injected_particles_never_meet_at_the_inlet(tmp_path, built, dt_cfd, loop):
    """No fluid forces: every injected bead must keep U0 = 4.5 m/s exactly,
    at every step, and none comes within d of another.  A new bead waits at
    its insertion place until its injection time within the step, then
    moves; a clearance checked at the step's end alone let beads enter on
    top of waiting ones: at 1e-3 s steps (longer than d/U0 = 0.44 ms) they
    flew apart at 13-30 m/s, and at the paper's 2e-4 s with C_v 5 % at up to
    8.6 m/s (a waiting bead under one of the step before, < U0 dt above it)."""
    case, cfg = dem_case(tmp_path, dt_cfd=dt_cfd, dt_dem=PAPER_DEM, cv=0.05, uf=4.5, injection=True, dem_loop=loop)
    from scipy.spatial import cKDTree
    states = contacts.evolve(case, [], steps=int(round(6e-3 / dt_cfd)), every=1, timeout=300)
    for t, rows, *_ in states[1:]:
        assert np.abs(rows[:, VEL] - np.array([0.0, 0.0, 4.5])).max() < 1e-9, t
        nearest, _ = cKDTree(rows[:, POS]).query(rows[:, POS], k=2)
        assert nearest[:, 1].min() >= D * (1 - 1e-3), t
    assert len(states[-1][1]) == math.floor(cfg.injection_rate * 6e-3 + 1e-9)


@pytest.mark.parametrize("cv,uf", [(0.05, 1.5), (0.05, 4.5)])
def test_injection_exact_rate_without_overlaps(tmp_path, built, cv, uf):
    """At C_v = 5 % the inlet injection inserts floor(N t) particles by time t,
    none within d (1 - 0.1 %) of another, all clear of the wall.  With no fluid
    forces every particle keeps U0, so the spacing seen later is the spacing
    at insertion."""
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, cv=cv, uf=uf, injection=True)
    # N = C_v U_f (pi D^2/4) / (pi d^3/6), by hand: 0.05 x 4.5 x 7.2583e-4 m^2
    # / 4.18879e-9 m^3 = 38,988 /s at 4.5 m/s, 12,996 /s at 1.5 m/s
    assert cfg.injection_rate == pytest.approx({4.5: 38988.0, 1.5: 12996.0}[uf], rel=1e-5)
    states = contacts.evolve(case, [], steps=50, every=5)
    from scipy.spatial import cKDTree
    for t, rows, *_ in states[1:]:
        assert len(rows) == math.floor(cfg.injection_rate * t + 1e-9)
        pts = rows[:, POS]
        nearest, _ = cKDTree(pts).query(pts, k=2)
        assert nearest[:, 1].min() >= D * (1 - 1e-3)
        assert np.hypot(pts[:, 0], pts[:, 1]).max() <= insertion_radius(cfg) + 1e-9
    print(f"C_v {cv}, U_f {uf}: {len(states[-1][1])} particles, closest pair {nearest[:, 1].min() / D:.4f} d")


@pytest.mark.parametrize("n_procs", [1, 2])
def test_pipe_pair_collision_gives_openfoams_pair_collision_results(tmp_path, built, n_procs):
    """pipePairCollision (the case's default) is OpenFOAM's pairCollision with
    positions computed once per DEM sub-step and distance pre-checks (issue 8):
    the same interaction lists, models and loop order.  The smoke case with all
    the physics, C_v 5 %, 0.03 s: both give bit-identical particles (position,
    velocity, spin, contact records) and the same collision counts, with particle-particle and
    wall contacts in the run, on one process and on two (referred particles
    across the cut)."""
    from pycase import runner

    written = {}
    for model in ("pairCollision", "pipePairCollision"):
        cfg = make_config("smoke", cv=0.05, uf=4.5, n_procs=n_procs)
        cfg.timing.end_time = cfg.timing.write_interval = cfg.timing.average_end = 0.03
        cfg.timing.average_start = 0.0
        cfg.validate()
        case = casegen.generate(cfg, tmp_path / model)
        with FoamFile(case / "system" / "caseParameters") as f:
            f["collisionModel"] = model
        runner.run_case(case, quiet=True)
        assert f"Selecting collision model {model}\n" in (case / "log.denseParticleFoamLoth").read_text()
        cloud = case / "0.03" / "lagrangian" / "kinematicCloud"
        written[model] = ({name: (cloud / name).read_bytes() for name in
                           ("coordinates", "U", "angularMomentum", "collisionRecordsPairData",
                            "collisionRecordsWallData")},
                          contacts.collision_totals(case))
    stock, ours = written["pairCollision"], written["pipePairCollision"]
    for name in stock[0]:
        assert ours[0][name] == stock[0][name], f"{name} differs"
    assert ours[1] == stock[1]
    assert stock[1]["pp_all"] > 50 and stock[1]["pw_all"] > 5, stock[1]
    print(f"np {n_procs}: collisions {stock[1]}")


@pytest.mark.parametrize("v,tangential,kind", [(0.1, 0.0, "wall"), (1.0, 0.5, "wall"), (0.1, 0.0, "pair"),
                                               (1.0, 0.0, "pair")])
def test_each_contact_is_binned_by_its_normal_impact_speed(tmp_path, built, v, tangential, kind):
    """A bead fired at a facet at normal speed v (with a tangential speed
    along the pipe besides: only the normal part counts), or two beads
    approaching head on at relative speed v, in still water with no fluid
    forces: the one contact falls in the bin of v (edges 0, 0.05, 0.5 and 2
    m/s) and counts as an impact only above impactSpeed 0.3 m/s."""
    case, cfg = dem_case(tmp_path, dt_cfd=FINE, dt_dem=FINE)
    with FoamFile(case / "constant" / "kinematicCloudProperties") as f:
        f["cloudFunctions"]["collisionCounter"]["impactSpeed"] = 0.3
        f["cloudFunctions"]["collisionCounter"]["impactSpeedEdges"] = [0.0, 0.05, 0.5, 2.0]
    gap = 0.05e-3
    if kind == "wall":
        w = facet_normal(0)
        start = (inscribed(cfg) - R - gap) * w + np.array([0, 0, Z0])
        pts = [particle(start, v * w + np.array([0, 0, tangential]))]
        steps = int((gap / v + 1.5 * hertz_time(MASS, R, v)) / FINE) + 5
    else:
        n, centre = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, Z0])
        pts = [particle(centre - (R + gap / 2) * n, 0.5 * v * n), particle(centre + (R + gap / 2) * n, -0.5 * v * n)]
        steps = int((gap / v + 1.5 * hertz_time(MASS / 2, R / 2, v)) / FINE) + 5
    contacts.evolve(case, pts, steps)
    impacts = contacts.impact_totals(case)
    assert impacts["edges"] == [0.0, 0.05, 0.5, 2.0]
    expected = [0, 1, 0, 0] if v == 0.1 else [0, 0, 1, 0]
    assert impacts["pw" if kind == "wall" else "pp"] == expected
    assert impacts["pp" if kind == "wall" else "pw"] == [0, 0, 0, 0]
    assert impacts[f"{'pw' if kind == 'wall' else 'pp'}_impacts"] == (1 if v > 0.3 else 0)


# ---- the flat DEM loop (demLoop flat: PipeCloud) ----
# Its wall is the round pipe of the case's diameter, not the facets; its
# pairs and leapfrog are OpenFOAM's loop's, so without fluid forces the two
# loops must give the same particles to rounding.

def radial(angle):
    """A unit vector across the pipe at `angle` (0.3 rad is no facet's normal:
    the facet normals sit at pi/32 + k pi/16)."""
    return np.array([math.cos(angle), math.sin(angle), 0.0])


def fire_at_cylinder(tmp, v, angle=0.3, v_t=0.0, mu_pw=0.2, dt=FINE):
    case, cfg = dem_case(tmp, dt_cfd=dt, dt_dem=dt, mu_pw=mu_pw, dem_loop="flat")
    w = radial(angle)
    gap = 0.05e-3
    wall = cfg.mesh.diameter / 2
    start = (wall - R - gap) * w + np.array([0, 0, Z0])
    steps = int((gap / v + 1.5 * hertz_time(MASS, R, v)) / dt) + 5
    states = contacts.evolve(case, [particle(start, v * w + np.array([0, 0, v_t]))], steps)
    overlaps = np.array([R - (wall - np.hypot(*rows[0, POS][:2])) for _, rows, *_ in states])
    return case, cfg, w, states, overlaps


@pytest.mark.parametrize("v", [0.1, 1.0])
def test_flat_loop_head_on_impact_on_the_round_wall(tmp_path, built, v):
    """A bead fired radially at the round wall, between two facet normals:
    it rebounds straight back with e = 0.85 (the law: 0.8546), in Hertz's
    contact time (+1.7 % for the damped law; 5 % tolerance), and counts once."""
    case, cfg, w, states, overlaps = fire_at_cylinder(tmp_path, v)
    after = states[-1][1][0]
    assert overlaps[-1] < 0, "the particle must have left the wall"
    assert after[VEL] @ w == pytest.approx(-0.85 * v, abs=0.01 * v)
    assert np.linalg.norm(after[VEL] - (after[VEL] @ w) * w) < 1e-6 * v
    duration = np.count_nonzero(overlaps > 0) * FINE
    assert duration == pytest.approx(hertz_time(MASS, R, v), rel=0.05)
    normal_speed = np.array([rows[0, VEL] @ w for _, rows, *_ in states])
    assert np.all(np.diff(normal_speed) <= 1e-12), "the wall only ever pushes inwards"
    assert contacts.collision_totals(case) == {"pp_window": 0, "pw_window": 1, "pp_all": 0, "pw_all": 1}
    assert "DEM loop: flat arrays" in (case / "log.demEval").read_text()


def test_flat_loop_stops_a_bead_that_leaves_through_the_wall(tmp_path, built):
    """A bead whose motion has blown up leaves the round wall: fired radially
    at 100 m/s, Hertz's law lets it in by about 3 mm (15 m* v^2/(16 E* R^0.5))^0.4
    = (1.55/2.78e6)^0.4, beyond the facets 0.98 mm past its contact.  The
    mesh tracking then reaches a wall face.  The run stops there, naming the
    bead, instead of tracking into the face forever (a CFD step of 1e-3 s
    on quick row 1 hung so at t = 1.314 s).  timeout: the hang guard."""
    case, cfg = dem_case(tmp_path, dem_loop="flat")
    start = 0.012 * radial(0.3) + np.array([0, 0, Z0])
    with pytest.raises(RuntimeError, match="through the pipe wall") as e:
        contacts.evolve(case, [particle(start, 100.0 * radial(0.3))], 200, timeout=300)
    assert "flat DEM loop moved parcel 0" in str(e.value)


def test_flat_loop_oblique_sliding_impact_on_the_round_wall(tmp_path, built):
    """As test_oblique_sliding_wall_impact, on the round wall: v_n = 1 m/s,
    v_t = 3 m/s along the pipe, mu = 0.2, sliding throughout, so
    v_t' = v_t - mu (1 + e) v_n and omega' = (5/2) mu (1 + e) v_n / R about
    -(w x e_z)."""
    v_n, v_t, mu = 1.0, 3.0, 0.2
    case, cfg, w, states, _ = fire_at_cylinder(tmp_path, v_n, v_t=v_t, mu_pw=mu)
    assert_sliding_rebound(states[-1][1][0], w, v_n, v_t, mu)


def test_flat_loop_counts_wall_collisions_once_each(tmp_path, built):
    """8 beads fired at the round wall at 8 angles inside the window and 2
    below it, with the paper's steps (10 DEM sub-steps per CFD step): 8 wall
    collisions in the window, 10 in the pipe."""
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, dem_loop="flat")
    wall = cfg.mesh.diameter / 2
    pts = [particle((wall - R - 0.2e-3) * radial(a) + [0, 0, z], 0.5 * radial(a))
           for a, z in [(0.1 + k * math.pi / 4, Z0) for k in range(8)] + [(1.0, 0.1), (4.0, 0.1)]]
    states = contacts.evolve(case, pts, steps=50)
    assert contacts.collision_totals(case) == {"pp_window": 0, "pw_window": 8, "pp_all": 0, "pw_all": 10}
    assert len(states[-1][1]) == 10
    assert max(np.hypot(*rows[POS][:2]) for rows in states[-1][1]) < wall - R


def loop_pair_states(tmp, dem_loop, gravity=None):
    """Two beads meeting off-centre (impact parameter R/2) with spin, away
    from the wall, 10 DEM sub-steps per CFD step."""
    case, cfg = dem_case(tmp / dem_loop, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, dem_loop=dem_loop, gravity=gravity)
    centre = np.array([0.0, 0.0, Z0])
    pts = [particle(centre + [-R - 0.1e-3, -R / 4, 0], (0.5, 0.0, 0.1), spin=(0, 0, 200.0)),
           particle(centre + [R + 0.1e-3, R / 4, 0], (-0.5, 0.0, -0.1), spin=(50.0, 0, 0))]
    return case, contacts.evolve(case, pts, steps=10)


def test_flat_loop_pairs_match_openfoams_loop(tmp_path, built):
    """An oblique, spinning pair impact with the paper's steps: the flat loop
    gives OpenFOAM's loop's positions, velocities and spins to rounding (the
    same leapfrog, contact law and sub-steps; OpenFOAM tracks through the
    mesh in barycentric coordinates, hence 1e-12 m, not bit for bit)."""
    ref_case, ref = loop_pair_states(tmp_path, "openfoam")
    flat_case, flat = loop_pair_states(tmp_path, "flat")
    assert len(flat) == len(ref) == 11  # t = 0 and 10 steps
    spun = np.abs(ref[-1][1][:, SPIN] - ref[0][1][:, SPIN]).max()
    assert spun > 10, "the contact must have changed the spins"
    for (_, a, *_), (_, b, *_) in zip(ref, flat):
        np.testing.assert_allclose(b[:, POS], a[:, POS], rtol=0, atol=1e-12)
        np.testing.assert_allclose(b[:, VEL], a[:, VEL], rtol=0, atol=1e-9)
        np.testing.assert_allclose(b[:, SPIN], a[:, SPIN], rtol=0, atol=1e-6)
    assert contacts.collision_totals(flat_case) == contacts.collision_totals(ref_case)
    assert contacts.collision_totals(flat_case)["pp_all"] == 1


def facet_vertex(k=0):
    """Unit vector to wall point k of the smoke mesh's 32-gon (at k 11.25 deg):
    a bead fired there lands in the corner between two facets."""
    phi = k * math.pi / 16
    return np.array([math.cos(phi), math.sin(phi), 0.0])


# Beads fired at the facets with the paper's steps (10 sub-steps a CFD step):
# (direction from the axis, velocity (into the wall, sideways, along the
# pipe), spin, start height from Z0).  Their centres start 14 mm from the
# axis: 0.18 mm from a facet (inscribed radius 15.1755 mm), 0.24 mm from the
# two facets of a corner (15.1755 - 14 cos(pi/32) - 1 mm).  Z0 = 0.3 m is the edge between two rows of wall
# faces (the smoke mesh's 10 mm cells).
_R_START = 0.0140
MESH_WALL_SHOTS = {
    # head on at a facet's middle, on the edge between two rows of faces:
    # both faces see the same nearest point, one contact
    "facet": (facet_normal(0), (1.0, 0.0, 0.0), (0, 0, 0), 0.0),
    # sliding along the pipe: in contact from 0.17 mm below the rows' edge
    # (0.18 mm at 1 m/s, rising 3 m/s) for Hertz's 0.23 ms, to about 0.5 mm
    # above it
    "across-rows": (facet_normal(3), (1.0, 0.0, 3.0), (0, 0, 0), -0.7e-3),
    # into the corner between two facets, spinning: two contacts at once
    "corner": (facet_vertex(5), (1.0, 0.4, 0.5), (0, 300.0, 0), -0.2e-3),
}


def mesh_wall_states(tmp, loop, shot):
    direction, (v_n, v_side, v_z), spin, dz = MESH_WALL_SHOTS[shot]
    case, cfg = dem_case(tmp / loop, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, dem_loop=loop, flat_wall="mesh",
                         e=0.85, mu_pw=0.2)
    side = np.cross([0.0, 0.0, 1.0], direction)
    start = _R_START * direction + np.array([0, 0, Z0 + dz])
    velocity = v_n * direction + v_side * side + np.array([0, 0, v_z])
    return case, cfg, contacts.evolve(case, [particle(start, velocity, spin)], steps=12)


@pytest.mark.parametrize("shot", list(MESH_WALL_SHOTS))
def test_flat_loop_mesh_wall_matches_openfoams_loop(tmp_path, built, shot):
    """flatDemCoeffs wall mesh: the flat loop against the mesh's facets gives
    OpenFOAM's loop's bead to rounding (the same sites, contact law, histories
    and counts; 1e-12 m as the pair test), head on, sliding across the edge
    between two rows of faces, and in a corner, where it touches two facets
    at once, each contact with its own tangential history: the bead leaves
    the corner along neither facet's normal, and it is one wall collision."""
    ref_case, cfg, ref = mesh_wall_states(tmp_path, "openfoam", shot)
    flat_case, _, flat = mesh_wall_states(tmp_path, "flat", shot)
    assert "DEM loop: flat arrays, mesh wall of" in (flat_case / "log.demEval").read_text()
    assert len(flat) == len(ref) == 13
    direction = MESH_WALL_SHOTS[shot][0]
    # it has hit the wall and left it: the normal velocity reversed
    assert ref[-1][1][0, VEL] @ direction < -0.5
    for (_, a, *_), (_, b, *_) in zip(ref, flat):
        np.testing.assert_allclose(b[:, POS], a[:, POS], rtol=0, atol=1e-12)
        np.testing.assert_allclose(b[:, VEL], a[:, VEL], rtol=0, atol=1e-9)
        np.testing.assert_allclose(b[:, SPIN], a[:, SPIN], rtol=0, atol=1e-6)
    assert contacts.collision_totals(flat_case) == contacts.collision_totals(ref_case) == \
        {"pp_window": 0, "pw_window": 1, "pp_all": 0, "pw_all": 1}
    after = flat[-1][1][0]
    if shot == "corner":
        # both facets pushed: the rebound is back towards the axis, between
        # the two normals, with the tangential impulses of both contacts
        normals = [facet_normal(4), facet_normal(5)]
        assert all(after[VEL] @ n < -0.3 for n in normals)


# Two processors cut the smoke mesh at z = Z0 (simple 1 1 2): what the flat
# loop's halos and end-of-step migration must get right, with the paper's
# steps (10 sub-steps a CFD step, so beads cross the cut within a step).
CUT_SHOTS = {
    # an oblique, spinning pair meeting on the cut, one bead on each side
    "pair-on-the-cut": [particle((-R / 4, 0, Z0 - R - 0.1e-3), (0.1, 0.0, 0.5), spin=(0, 0, 200.0)),
                        particle((R / 4, 0, Z0 + R + 0.1e-3), (-0.1, 0.0, -0.5), spin=(50.0, 0, 0))],
    # a bead 0.15 mm below the cut hits one resting beyond it (0.13 mm
    # apart) and crosses the cut during the contact: the contact and its
    # history start across processors and go on on one
    "hit-then-cross": [particle((0, 0, Z0 - 0.15e-3), (0.0, 0.0, 2.0), spin=(0, 100.0, 0)),
                       particle((R / 3, 0, Z0 - 0.15e-3 + 2.1e-3), (0.0, 0.0, 0.0))],
    # a bead sliding along the facets across the cut (mesh wall below)
    "wall-across-the-cut": [particle(_R_START * facet_normal(3) + np.array([0, 0, Z0 - 0.7e-3]),
                                     facet_normal(3) + np.array([0, 0, 3.0]))],
}


@pytest.mark.parametrize("shot", list(CUT_SHOTS))
def test_flat_loop_on_two_processors_gives_serials_beads(tmp_path, built, shot):
    """The flat loop on two processors: the same beads as on one, to
    rounding (1e-12 m, 1e-9 m/s, 1e-6 rad/s, as the loops' comparison), and
    the same counts: a pair on the cut is one collision, evaluated on both
    sides; a bead that crosses the cut during a contact with a bead beyond it
    is where it would be (it took the rest of its displacement to the other
    processor) and the contact's history goes on there; the facets beyond
    the cut are the other processor's, and a bead sliding across it touches
    them. The mesh wall throughout (the round wall needs no faces)."""
    states = {}
    for n_procs in (1, 2):
        case, cfg = dem_case(tmp_path / f"np{n_procs}", dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, dem_loop="flat",
                             flat_wall="mesh", n_procs=n_procs)
        states[n_procs] = (case, contacts.evolve(case, CUT_SHOTS[shot], steps=12, n_procs=n_procs))
    (serial_case, serial), (parallel_case, parallel) = states[1], states[2]
    assert len(serial) == len(parallel) == 13
    for (_, a, *_), (_, b, *_) in zip(serial, parallel):
        assert len(b) == len(a)
        np.testing.assert_allclose(b[:, POS], a[:, POS], rtol=0, atol=1e-12)
        np.testing.assert_allclose(b[:, VEL], a[:, VEL], rtol=0, atol=1e-9)
        np.testing.assert_allclose(b[:, SPIN], a[:, SPIN], rtol=0, atol=1e-6)
    totals = contacts.collision_totals(parallel_case)
    assert totals == contacts.collision_totals(serial_case)
    assert totals["pp_all"] + totals["pw_all"] == 1
    first, last = serial[0][1], serial[-1][1]
    if shot == "hit-then-cross":
        assert first[0, POS][2] < Z0 < serial[1][1][0, POS][2], "the first bead must cross the cut in step 1"
        assert last[1, VEL][2] > 0.5, "having hit the second"
    if shot == "wall-across-the-cut":
        assert totals["pw_all"] == 1


def test_flat_loop_injects_as_openfoams_loop(tmp_path, built):
    """The inlet injection at C_v 5 %, no fluid forces: each parcel waits for
    its entry time within the CFD step in both loops, so the same parcels sit
    at the same places (to rounding) after 20 CFD steps."""
    states = {}
    for loop in ("openfoam", "flat"):
        case, cfg = dem_case(tmp_path / loop, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, cv=0.05, uf=4.5,
                             injection=True, dem_loop=loop)
        rows = contacts.evolve(case, [], steps=20, every=20)[-1][1]
        states[loop] = rows[np.lexsort(rows[:, POS].T)]
    assert len(states["flat"]) == len(states["openfoam"]) == math.floor(cfg.injection_rate * 20 * PAPER_CFD + 1e-9)
    np.testing.assert_allclose(states["flat"][:, POS], states["openfoam"][:, POS], rtol=0, atol=1e-12)
    np.testing.assert_allclose(states["flat"][:, VEL], states["openfoam"][:, VEL], rtol=0, atol=1e-9)


def test_the_flat_loop_is_the_default_on_the_presets_processes():
    """The flat loop is the default DEM loop (OpenFOAM's when asked), on the
    preset's processes (quick: 2) or the ones asked for, whichever loop."""
    assert make_config("quick").dem_loop == "flat" and make_config("quick").n_procs == 2
    assert make_config("quick", dem_loop="openfoam").n_procs == 2
    assert make_config("quick", n_procs=1).n_procs == 1
    assert make_config("smoke", n_procs=2, dem_loop="flat").n_procs == 2
