"""Four-way coupling by the divided method, Crowe's turbulence sources and the
paper's random walk, run by the compiled cloud in still water (demEval).

Independent numbers: particle volumes pi d^3/6, symmetry (a sphere centred on
a cell corner puts 1/8 of its volume in each of the 8 cells), the momentum
the particles lose, Crowe's formulas (PHYSICS.md 4) written out here, and the
random walk's variance 2k/3 and eddy time (PHYSICS.md 5).
"""
import math

import numpy as np
import pytest
import pyvista as pv
from foamlib import FoamFile
from scipy.spatial import cKDTree

from pycase import contacts
from pycase.config import WATER_VISCOSITY
from pycase.contacts import POS, TTURB, UTURB, VEL
from pycase.post.results import equal_area_edges, ring_means

from test_contacts import D, FINE, PAPER_CFD, PAPER_DEM, Z0, dem_case, facet_normal, inscribed, particle

pytestmark = pytest.mark.solver

VP = math.pi * D**3 / 6
RHO_DEMEVAL = 998.2  # demEval's water


def with_forces(case, forces):
    with FoamFile(case / "constant" / "kinematicCloudProperties") as f:
        f["subModels"]["particleForces"] = forces


def with_dispersion(case, model):
    with FoamFile(case / "constant" / "kinematicCloudProperties") as f:
        f["subModels"]["dispersionModel"] = model


def test_sphere_on_a_cell_corner_gives_each_cell_one_eighth(tmp_path, built):
    # (0, 0, 0.3) is a corner of 8 core cells (the O-grid's core lines x = 0,
    # y = 0 and the face layer z = 0.3 m); the 64 parts are 8 per octant.
    case, cfg = dem_case(tmp_path)
    state = contacts.evolve(case, [particle((0.0, 0.0, Z0))], steps=0, cells=True)[0]
    cells = state.cells
    assert len(cells) == 8
    np.testing.assert_allclose(cells[:, 4], VP / 8, rtol=1e-12)
    octants = {tuple(np.sign(c[:3] - [0, 0, Z0]).astype(int)) for c in cells}
    assert len(octants) == 8
    assert state.solid == pytest.approx(VP, rel=1e-12)


@pytest.mark.parametrize("n_procs", [1, 2])
def test_solid_volume_is_conserved(tmp_path, built, n_procs):
    """Particles in the core, touching and overlapping the faceted wall, and
    straddling z = 0.3 m (the processor cut on 2 processes): the cells hold
    exactly the particles' volume, sum (1 - alpha) V = sum V_p to 1e-10."""
    case, cfg = dem_case(tmp_path, n_procs=n_procs)
    rng = np.random.default_rng(7)
    pts = [particle((0.0, 0.0, Z0)), particle((2e-3, -1e-3, Z0 + 2e-4))]
    for k in range(0, 32, 3):  # at the wall: touching, and half a radius into it
        w = facet_normal(k)
        pts.append(particle((inscribed(cfg) - D / 2) * w + [0, 0, Z0 + 0.004 * (k % 2)]))
        pts.append(particle((inscribed(cfg) - D / 4) * w + [0, 0, Z0 - 0.02]))
    for _ in range(100):  # anywhere in the section around the cut
        r, phi = (inscribed(cfg) - D / 2) * math.sqrt(rng.random()), 2 * math.pi * rng.random()
        pts.append(particle((r * math.cos(phi), r * math.sin(phi), Z0 + rng.uniform(-0.01, 0.01))))
    state = contacts.evolve(case, pts, steps=0, n_procs=n_procs, cells=True)[0]
    assert state.particle_volume == pytest.approx(len(pts) * VP, rel=1e-12)
    assert state.solid == pytest.approx(state.particle_volume, rel=1e-10)
    assert state.cells[:, 4].sum() == pytest.approx(state.particle_volume, rel=1e-10)


def test_uniform_particles_give_a_flat_solid_fraction(tmp_path, built):
    """72,000 beads of 1 mm with centres uniformly random (a Poisson process,
    so beads may overlap: only their volume counts here, nothing moves) in
    r < R_c = R_inscribed - d/2: wherever the sphere of radius d/2 round a
    point lies inside that centre domain, the expected solid fraction is
    exactly n V_p (n = N / (pi R_c^2 L)), here 10 %.  The divided method's cell
    values, averaged over equal-area rings (volume-weighted, the post's
    ring_means), are flat at that value out to r/R = 0.866, within 4 Poisson
    standard errors of each ring's bead count; the wall ring holds less, as
    the centre domain ends inside it.  (Non-overlapping placement would not
    do as a reference: random sequential addition packs the domain's edge
    denser, and the inner rings came out 1 % low.)"""
    case, cfg = dem_case(tmp_path)
    d, target = 1e-3, 0.10
    r_c, z_lo, z_hi = inscribed(cfg) - d / 2, 0.02, 0.58
    vp = math.pi * d**3 / 6
    n = int(round(target * math.pi * r_c**2 * (z_hi - z_lo) / vp))
    rng = np.random.default_rng(11)
    r, phi = r_c * np.sqrt(rng.random(n)), 2 * math.pi * rng.random(n)
    centres = np.column_stack([r * np.cos(phi), r * np.sin(phi), rng.uniform(z_lo, z_hi, n)])
    state = contacts.evolve(case, [particle(c, d=d) for c in centres], steps=0, cells=True)[0]
    assert state.solid == pytest.approx(n * vp, rel=1e-10)
    expected = n * vp / (math.pi * r_c**2 * (z_hi - z_lo))
    assert expected == pytest.approx(target, rel=1e-3)

    (case / "case.foam").touch()
    reader = pv.OpenFOAMReader(str(case / "case.foam"))
    reader.disable_all_cell_arrays()  # the mesh only
    mesh = reader.read()["internalMesh"]
    centre = np.asarray(mesh.cell_centers().points)
    volume = np.asarray(mesh.compute_cell_sizes(length=False, area=False)["Volume"])
    solid = np.zeros(len(centre))
    _, index = cKDTree(centre).query(state.cells[:, :3])
    np.add.at(solid, index, state.cells[:, 4])
    # Cells whose whole length lies where the expectation holds axially (10 mm cells)
    layer = (centre[:, 2] > z_lo + d / 2 + 0.005) & (centre[:, 2] < z_hi - d / 2 - 0.005)
    edges = equal_area_edges(8)
    r = np.hypot(centre[layer, 0], centre[layer, 1]) / (cfg.mesh.diameter / 2)
    alpha = ring_means(r, solid[layer] / volume[layer], edges, weights=volume[layer])
    ring_volume = math.pi * (cfg.mesh.diameter / 2) ** 2 / 8 * (np.ptp(centre[layer, 2]) + 0.01)
    sigma = expected / math.sqrt(expected * ring_volume / vp)  # Poisson, about 2,600 beads per ring
    flat = edges[1:] <= 0.8661  # ring's outer edge + a cell + d/2 inside R_c - d/2
    assert flat.sum() == 6
    np.testing.assert_allclose(alpha[flat], expected, atol=4 * sigma)
    assert abs(alpha[flat].mean() - expected) < 4 * sigma / math.sqrt(flat.sum())
    assert alpha[-1] < expected - 10 * sigma  # the wall ring holds less


def test_parts_across_the_processor_cut_reach_the_other_side(tmp_path, built):
    # A particle centred on the cut at z = 0.3 m: half of it in the cells
    # below, half above, exactly as in the serial run (cell by cell).
    at = particle((3e-3, 1e-3, Z0))
    serial = contacts.evolve(dem_case(tmp_path / "s")[0], [at], steps=0, cells=True)[0].cells
    parallel = contacts.evolve(dem_case(tmp_path / "p", n_procs=2)[0], [at], steps=0, n_procs=2, cells=True)[0].cells
    for cells in (serial, parallel):
        below = cells[cells[:, 2] < Z0, 4].sum()
        assert below == pytest.approx(VP / 2, rel=1e-12)
    order = lambda c: c[np.lexsort(c[:, :3].T)]  # noqa: E731
    np.testing.assert_allclose(order(parallel)[:, :5], order(serial)[:, :5], rtol=1e-9, atol=1e-18)


@pytest.mark.parametrize("n_procs", [1, 2])
def test_momentum_balance(tmp_path, built, n_procs):
    """Drag only, particles moving through still water (some across the
    processor cut): what the water gains each step is what the particles lose,
    sum UTrans = -sum m (v_new - v_old), to round-off."""
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, n_procs=n_procs)
    with_forces(case, {"DiFeliceDrag": {"alphac": "alpha.water"}})
    rng = np.random.default_rng(3)
    pts = []  # 2.1 mm apart on a grid round the cut: some collide, none reach the wall
    for x in np.arange(-3, 4) * 2.1e-3:
        for y in np.arange(-3, 4) * 2.1e-3:
            for z in Z0 + np.array([-1.05e-3, 1.05e-3]):
                pts.append(particle((x, y, z), rng.normal(0, 0.5, 3) + [0, 0, 1.0]))
    states = contacts.evolve(case, pts, steps=5, n_procs=n_procs)
    mass = 2450.0 * VP
    for before, after in zip(states[:-1], states[1:]):
        assert len(after.rows) == len(pts)
        lost = mass * (after.rows[:, VEL] - before.rows[:, VEL]).sum(axis=0)
        scale = mass * np.abs(after.rows[:, VEL] - before.rows[:, VEL]).sum()
        assert scale > 0
        np.testing.assert_allclose(after.momentum_source, -lost, atol=1e-10 * scale)


def test_crowe_sources_of_one_particle(tmp_path, built):
    """A 0.5 mm bead at 0.5 m/s in still water, inside one core cell, no
    forces (its velocity stays): Re = 0.5*5e-4/nu = 249.5,
    f_p = 1 + 0.15 Re^0.687, C'_eps3 = 1.92*0.085*Re^1.416 (PHYSICS.md 4),
        S_k   = 3 pi mu d f_p |u - v|^2 / V_cell,
        S_eps = rho C'_eps3 nu^2 f_p |u - v|^2 / (d V_cell)."""
    d, v = 0.5e-3, 0.5
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM)
    state = contacts.evolve(case, [particle((0.8e-3, 0.8e-3, 0.3048), (0, 0, v), d=d)], steps=1, cells=True)[-1]
    sources = state.cells[state.cells[:, 5] > 0]
    assert len(sources) == 1
    volume = sources[0, 3]
    mu, rho = WATER_VISCOSITY, RHO_DEMEVAL
    nu = mu / rho
    re = v * d / nu
    fp = 1 + 0.15 * re**0.687
    ceps3 = 1.92 * 0.085 * re**1.416
    assert sources[0, 5] == pytest.approx(3 * math.pi * mu * d * fp * v**2 / volume, rel=1e-9)
    assert sources[0, 6] == pytest.approx(rho * ceps3 * nu**2 * fp * v**2 / (d * volume), rel=1e-9)
    # Both sources sit where the particle's volume is
    assert sources[0, 4] == pytest.approx(math.pi * d**3 / 6, rel=1e-12)


K, EPSILON = 0.01, 1.0  # m^2/s^2, m^2/s^3: sigma = sqrt(2k/3) = 0.0816 m/s, eddy times ~2 ms


def test_random_walk_variance_is_two_thirds_k(tmp_path, built):
    """4000 particles at rest in a frozen uniform k: every component of the
    u' they see has variance 2k/3 over time (OpenFOAM's stochasticDispersionRAS
    gives 2k/9) and zero mean; 3 % on the variance is 4 standard errors of the
    ~40,000 snapshots (10 per particle, about one per eddy)."""
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM)
    with_dispersion(case, "paperRandomWalk")
    rng = np.random.default_rng(11)
    pts = []
    for i in range(4000):
        r, phi = 0.012 * math.sqrt(rng.random()), 2 * math.pi * rng.random()
        pts.append(particle((r * math.cos(phi), r * math.sin(phi), rng.uniform(0.05, 0.55)), d=0.1e-3))
    states = contacts.evolve(case, pts, steps=100, every=10, k=K, epsilon=EPSILON)
    u = np.concatenate([s.rows[:, UTURB] for s in states[1:]])
    var = (u**2).mean(axis=0)
    np.testing.assert_allclose(var, 2 * K / 3, rtol=0.03)
    # Zero mean within 3 % of sigma (snapshots of long eddies are correlated:
    # about 10,000 independent draws, standard error ~1 % of sigma)
    np.testing.assert_allclose(u.mean(axis=0), 0, atol=0.03 * math.sqrt(2 * K / 3))


def test_random_walk_renews_on_the_eddy_time(tmp_path, built):
    """A fluctuation lasts tau = min(k/eps, C_mu^(3/4) k^1.5/(eps |u_r|))
    (C_mu^(3/4) = 0.09^0.75), to within one step, u_r being the slip the
    particle had when it was drawn: for a particle at rest in still water,
    the previous fluctuation."""
    case, cfg = dem_case(tmp_path)  # DEM = CFD step = 2e-6 s: durations to 1 step
    with_dispersion(case, "paperRandomWalk")
    pts = [particle((0.001 * i - 0.01, 0.0, Z0), d=0.1e-3) for i in range(20)]
    epsilon = 10.0  # k/eps = 1 ms (the first draw, from rest), then ~0.1 ms: about 50 steps
    states = contacts.evolve(case, pts, steps=2500, k=K, epsilon=epsilon)
    checked = 0
    for i in range(len(pts)):
        u = np.array([s.rows[i, UTURB] for s in states[1:]])
        changes = np.flatnonzero(np.any(np.diff(u, axis=0) != 0, axis=1)) + 1
        for start, end in zip(changes[:-1], changes[1:]):  # complete eddies only
            speed = np.linalg.norm(u[start - 1])
            tau = min(K / epsilon, 0.09**0.75 * K**1.5 / (epsilon * speed))
            assert (end - start) * FINE == pytest.approx(tau, abs=1.01 * FINE)
            checked += 1
    assert checked >= 20
