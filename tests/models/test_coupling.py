"""Four-way coupling by the divided method, Crowe's turbulence sources and the
paper's random walk, run by the compiled cloud in still water (demEval).

Independent numbers: particle volumes pi d^3/6, symmetry (a sphere centred on
a cell corner puts 1/8 of its volume in each of the 8 cells), the momentum
the particles lose, Crowe's formulas (docs/models.md, Turbulence modulation) written out here, and the
random walk's variance 2k/3 and eddy time (docs/models.md, Random walk).
"""
import json
import math
import subprocess

import numpy as np
import pytest
import pyvista as pv
from foamlib import FoamFile
from scipy.spatial import cKDTree

from pycase import casegen, contacts, foamenv
from pycase.config import WATER_VISCOSITY, make_config
from pycase.contacts import POS, UTURB, VEL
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
    case, cfg = dem_case(tmp_path, volume_spread="divided")
    state = contacts.evolve(case, [particle((0.0, 0.0, Z0))], steps=0, cells=True)[0]
    cells = state.cells
    assert len(cells) == 8
    np.testing.assert_allclose(cells[:, 4], VP / 8, rtol=1e-12)
    octants = {tuple(np.sign(c[:3] - [0, 0, Z0]).astype(int)) for c in cells}
    assert len(octants) == 8
    assert state.solid == pytest.approx(VP, rel=1e-12)


@pytest.mark.parametrize("spread", ["divided", "axial-spline"])
@pytest.mark.parametrize("n_procs", [1, 2])
def test_solid_volume_is_conserved(tmp_path, built, n_procs, spread):
    """Particles in the core, touching and overlapping the faceted wall, and
    straddling z = 0.3 m (the processor cut on 2 processes): the cells hold
    exactly the particles' volume, sum (1 - alpha) V = sum V_p to 1e-10."""
    case, cfg = dem_case(tmp_path, n_procs=n_procs, volume_spread=spread)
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


@pytest.mark.parametrize("n_procs", [1, 2])
def test_volume_smoothing_keeps_the_solids_and_widens_them_by_sigma(tmp_path, built, n_procs):
    """The volume smoothing (docs/models.md, The fluid fraction) solves
    phi - l^2 lap(phi) = phi0 with zero-gradient boundaries, l^2 = sigma^2/2.
    Independent numbers:
    - the total is kept (the Laplacian's face fluxes cancel and vanish at
      the boundary): the particles' volume, to the solver's 1e-12;
    - summing z^2 times the equation over the cells, the discrete Laplacian
      of z^2 on the uniform axial spacing is exactly 2 per unit volume and
      the cross-section's faces have no axial offset, so a bead far from the
      inlet and outlet gains exactly sigma^2 = 2 l^2 of axial second moment
      and keeps its axial centre;
    - at the wall the kernel is cut off and what it would have put outside
      stays inside: a bead touching the wall has its solids' mean radius
      moved towards the axis.
    The bead at the axis straddles the processor cut (z = 0.3 m) on 2
    processes."""
    sigma_d = 2.0
    pts = [particle((0.0, 0.0, Z0 + 1.3e-3))]
    case, cfg = dem_case(tmp_path / "plain", n_procs=n_procs, volume_spread="divided")
    sigma = sigma_d * cfg.dp
    plain = contacts.evolve(case, pts, steps=0, n_procs=n_procs, cells=True)[0]
    case, _ = dem_case(tmp_path / "smoothed", n_procs=n_procs, volume_spread="divided", smoothing_width=sigma_d)
    smoothed = contacts.evolve(case, pts, steps=0, n_procs=n_procs, cells=True)[0]
    assert len(smoothed.cells) > 4 * len(plain.cells)
    assert smoothed.solid == pytest.approx(VP, rel=1e-10)
    assert smoothed.cells[:, 4].sum() == pytest.approx(VP, rel=1e-10)

    def axial_moments(cells):
        w = cells[:, 4] / cells[:, 4].sum()
        mean = (w * cells[:, 2]).sum()
        return mean, (w * (cells[:, 2] - mean) ** 2).sum()

    mean0, var0 = axial_moments(plain.cells)
    mean1, var1 = axial_moments(smoothed.cells)
    assert mean1 == pytest.approx(mean0, abs=1e-9)
    assert var1 - var0 == pytest.approx(sigma**2, rel=1e-6)

    # A bead touching the wall (facet 0's middle): all of it stays inside,
    # its solids' centre moves towards the axis
    w = facet_normal(0)
    at_wall = [particle((inscribed(cfg) - D / 2) * w + [0, 0, Z0 - 0.02])]
    radius = {}
    for name, width in (("plain", 0.0), ("smoothed", sigma_d)):
        case, _ = dem_case(tmp_path / f"wall-{name}", n_procs=n_procs, volume_spread="divided", smoothing_width=width)
        cells = contacts.evolve(case, at_wall, steps=0, n_procs=n_procs, cells=True)[0].cells
        assert cells[:, 4].sum() == pytest.approx(VP, rel=1e-10)
        radius[name] = (cells[:, 4] * np.hypot(cells[:, 0], cells[:, 1])).sum() / cells[:, 4].sum()
    assert radius["smoothed"] < radius["plain"] - 0.05 * D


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


@pytest.mark.parametrize("spread", ["divided", "axial-spline"])
@pytest.mark.parametrize("z", [Z0, Z0 + 0.4e-3, Z0 - 4.6e-3])
def test_parts_across_the_processor_cut_reach_the_other_side(tmp_path, built, spread, z):
    # A particle centred on the cut at z = 0.3 m: half of it in the cells
    # below, half above (by symmetry, for either spread), and cell by cell
    # the same as the serial run: also off the cut, where the spline's shares
    # reach the cell beyond the one across the cut (z - 4.6 mm: parts in the
    # cell below the cut's cell, shares two cells up).
    at = particle((3e-3, 1e-3, z))
    serial = contacts.evolve(dem_case(tmp_path / "s", volume_spread=spread)[0], [at], steps=0, cells=True)[0].cells
    parallel = contacts.evolve(dem_case(tmp_path / "p", n_procs=2, volume_spread=spread)[0], [at], steps=0,
                               n_procs=2, cells=True)[0].cells
    for cells in (serial, parallel):
        assert cells[:, 4].sum() == pytest.approx(VP, rel=1e-12)
        if z == Z0:
            assert cells[cells[:, 2] < Z0, 4].sum() == pytest.approx(VP / 2, rel=1e-12)
    if spread == "axial-spline":
        assert np.ptp(serial[:, 2]) > 0.015  # three layers or more: the spline did spread
    order = lambda c: c[np.lexsort(c[:, :3].T)]  # noqa: E731
    np.testing.assert_allclose(order(parallel)[:, :5], order(serial)[:, :5], rtol=1e-9, atol=1e-18)


def _layers(cells):
    """Solid volume per axial cell layer (rows of demEval's cells output)."""
    z = np.round(cells[:, 2], 6)
    layers = np.unique(z)
    return layers, np.array([cells[z == layer, 4].sum() for layer in layers])


@pytest.mark.parametrize("xi", [-0.5, -0.2, 0.0, 0.3, 0.5])
def test_axial_spline_shares_hand_numbers(tmp_path, built, xi):
    """A small bead (d 0.1 mm, so its 64 parts lie within 0.05 mm of its centre,
    0.005 of the smoke mesh's 10 mm cells) in one core cell, at axial offset
    xi (cell lengths) from the mid-plane of the cell layer 0.30-0.31 m: the
    quadratic B-spline gives the layer below 0.5 (0.5 - xi)^2 of its volume,
    its own 0.75 - xi^2 and the layer above 0.5 (0.5 + xi)^2, written out here.
    Tolerance 1e-4 of the volume: the parts' spread about the centre shifts the
    quadratic shares by about (0.005)^2/4 (and the mesh's 1e-6 m rounding)."""
    d = 1e-4
    case, cfg = dem_case(tmp_path, volume_spread="axial-spline")
    z = Z0 + 0.005 + xi * 0.01
    state = contacts.evolve(case, [particle((0.8e-3, 0.8e-3, z), d=d)], steps=0, cells=True)[0]
    vp = math.pi * d**3 / 6
    layers, solid = _layers(state.cells)
    expected = {Z0 - 0.005: 0.5 * (0.5 - xi) ** 2, Z0 + 0.005: 0.75 - xi**2, Z0 + 0.015: 0.5 * (0.5 + xi) ** 2}
    got = dict(zip(layers, solid / vp))
    for layer, share in expected.items():
        assert got.get(round(layer, 6), 0.0) == pytest.approx(share, abs=1e-4), (layer, got)
    assert sum(got.values()) == pytest.approx(1.0, rel=1e-12)
    assert len(np.unique(np.round(state.cells[:, :2], 6), axis=0)) == 1  # one cell across the section
    # Direction: the bead above its layer's mid-plane gives more to the layer above
    if xi != 0:
        assert np.sign(got.get(round(Z0 + 0.015, 6), 0.0) - got.get(round(Z0 - 0.005, 6), 0.0)) == np.sign(xi)


@pytest.mark.parametrize("offset", [-1e-7, 1e-7, -3.7e-3, 2.1e-3])
def test_axial_spline_centre_of_mass_and_continuity(tmp_path, built, offset):
    """A 2 mm bead near the face z = 0.31 m: the shares' axial centre of mass,
    sum_c V_c z_c / V_p, is the bead's own z to round-off (the spline
    reproduces linear functions on uniform cells and the parts' centroids
    average to the centre); the divided method's is the parts' cells' centres,
    a staircase in z.  And the solids below the face are continuous as the bead centre crosses it: 0.1
    micron either side, the bead's own cell changes, and the volume below the
    face must match the other side's to 1e-4 of V_p (it moves by about
    V_p x 1.5 x 1e-7 m / 10 mm = 1.5e-5 V_p in that distance)."""
    face = Z0 + 0.01
    z = face + offset
    case, cfg = dem_case(tmp_path, volume_spread="axial-spline")
    cells = contacts.evolve(case, [particle((0.8e-3, 0.8e-3, z))], steps=0, cells=True)[0].cells
    assert cells[:, 4].sum() == pytest.approx(VP, rel=1e-12)
    assert (cells[:, 4] * cells[:, 2]).sum() / VP == pytest.approx(z, abs=1e-12)
    below = cells[cells[:, 2] < face, 4].sum() / VP
    # Hand value of the share below the face for the bead's centre itself
    # (cell 0.30-0.31 or 0.31-0.32): the parts' spread moves it by < 1e-3
    xi = (z - (face - 0.005)) / 0.01 if z < face else (z - (face + 0.005)) / 0.01
    below_centre = (0.75 - xi**2 + 0.5 * (0.5 - xi) ** 2) if z < face else 0.5 * (0.5 - xi) ** 2
    assert below == pytest.approx(below_centre, abs=2e-3)
    if abs(offset) < 1e-6:
        assert below == pytest.approx(0.5, abs=1e-4)  # the same from either side: continuous


@pytest.mark.parametrize("n_procs, smoothing", [(1, 0.0), (2, 0.0), (2, 2.0)])
def test_momentum_balance(tmp_path, built, n_procs, smoothing):
    """Drag only, particles moving through still water (some across the
    processor cut): what the water gains each step is what the particles lose,
    sum UTrans = -sum m (v_new - v_old), to round-off (with the volume
    smoothing, to its solver's 1e-12)."""
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, n_procs=n_procs, smoothing_width=smoothing)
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


@pytest.mark.parametrize("spread", ["divided", "axial-spline", "divided-smoothed"])
def test_crowe_sources_of_one_particle(tmp_path, built, spread):
    """A 0.5 mm bead at 0.5 m/s in still water, inside one core cell, no
    forces (its velocity stays): Re = 0.5*5e-4/nu = 249.5,
    f_p = 1 + 0.15 Re^0.687, C'_eps3 = 1.92*0.085*Re^1.416 (docs/models.md, Turbulence modulation),
        S_k   = 3 pi mu d f_p |u - v|^2 / V_cell,
        S_eps = rho C'_eps3 nu^2 f_p |u - v|^2 / (d V_cell).
    With the axial spline the cell and its two axial neighbours share those
    totals (S V_cell summed), spread as the bead's volume is but from where
    the bead was during the step: the sources' axial centre of mass lies
    below the volume's (the bead's end position) by at most the step's
    travel, v dt = 0.1 mm.  With the volume smoothing (a kernel of 4 d) the
    totals are kept and reach beyond the bead's cell."""
    d, v = 0.5e-3, 0.5
    smoothed = spread == "divided-smoothed"
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, volume_spread=spread.removesuffix("-smoothed"),
                         smoothing_width=4.0 if smoothed else 0.0)
    state = contacts.evolve(case, [particle((0.8e-3, 0.8e-3, 0.3048), (0, 0, v), d=d)], steps=1, cells=True)[-1]
    sources = state.cells[state.cells[:, 5] > 0]
    if smoothed:
        assert len(sources) > 1
    else:
        assert len(sources) == (1 if spread == "divided" else 3)
    volume = sources[:, 3]
    mu, rho = WATER_VISCOSITY, RHO_DEMEVAL
    nu = mu / rho
    re = v * d / nu
    fp = 1 + 0.15 * re**0.687
    ceps3 = 1.92 * 0.085 * re**1.416
    assert (sources[:, 5] * volume).sum() == pytest.approx(3 * math.pi * mu * d * fp * v**2, rel=1e-9)
    assert (sources[:, 6] * volume).sum() == pytest.approx(rho * ceps3 * nu**2 * fp * v**2 / d, rel=1e-9)
    # Both sources sit where the particle's volume is, in its shares
    vp = math.pi * d**3 / 6
    assert sources[:, 4].sum() == pytest.approx(vp, rel=1e-10 if smoothed else 1e-12)
    if spread != "axial-spline":
        return
    z_volume = (sources[:, 4] * sources[:, 2]).sum() / vp
    assert z_volume == pytest.approx(0.3048 + v * PAPER_CFD, abs=1e-9)  # its end position, exactly
    for column in (5, 6):
        z_source = (sources[:, column] * volume * sources[:, 2]).sum() / (sources[:, column] * volume).sum()
        assert 0 < z_volume - z_source <= v * PAPER_CFD * (1 + 1e-6)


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


MODULATION_APP = foamenv.PLATFORMS / "bin" / "modulationEval"
C_EPS2 = 1.92  # standard k-epsilon (Launder & Sharma), OpenFOAM's default C2
K0, EPS0, STEP = 0.01, 1.0, 2e-4  # m^2/s^2, m^2/s^3, s: nu_t = 0.09 k^2/eps = 9e-6 m^2/s
AT, REFERENCE = (0.8e-3, 0.8e-3, 0.3048), (0.8e-3, 0.8e-3, 0.2048)  # core cells, 0.1 m apart


@pytest.fixture(scope="module")
def modulation_case(tmp_path_factory, built):
    """The smoke case's mesh with uniform k and epsilon, and the k and epsilon
    solvers converged to round-off (the case's own relTol 0.1 would leave
    1e-5 of a step's change)."""
    case = casegen.generate(make_config("smoke"), tmp_path_factory.mktemp("modulation") / "case")
    subprocess.run(["blockMesh"], cwd=case, env=foamenv.environment(), capture_output=True, check=True)
    for name, value in (("k.water", K0), ("epsilon.water", EPS0)):
        with FoamFile(case / "0" / name) as f:
            f["internalField"] = value
    with FoamFile(case / "system" / "fvSolution") as f:
        f["solvers"]['"(U.water|k.water|epsilon.water)"'] = {
            "solver": "smoothSolver", "smoother": "symGaussSeidel", "tolerance": 1e-15, "relTol": 0,
            "maxIter": 200}
    return case


def run_modulation(case, *, modulation: bool, **options) -> dict[int, dict]:
    """One step of the case's carrier k-epsilon with the given sources
    (modulationEval); the cells it printed, by cell."""
    with FoamFile(case / "constant" / "turbulenceProperties.water") as f:
        f["RAS"]["kEpsilonCroweCoeffs"]["modulation"] = modulation
    args = [str(MODULATION_APP), "-case", str(case), "-position", "(%r %r %r)" % AT,
            "-reference", "(%r %r %r)" % REFERENCE, "-dt", repr(STEP)]
    for key, value in options.items():
        args += [f"-{key}"] if value is True else [f"-{key}", repr(value)]
    out = subprocess.run(args, capture_output=True, text=True, env=foamenv.environment())
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    line = next(line for line in reversed(out.stdout.splitlines()) if line.startswith("{"))
    return {c["cell"]: c for c in json.loads(line)["cells"]}


def implicit_step(k0, eps0, s_k, s_eps, alpha):
    """OpenFOAM's k-epsilon over one implicit Euler step in a still, uniform
    carrier (no production, convection or diffusion), written out: epsilon
    first, its sink C2 eps/k linearised on the old values, then k with the
    new epsilon, the sources per unit mixture volume on the right of the
    alpha-weighted equations (docs/models.md, Turbulence modulation):
        alpha (eps1 - eps0)/dt = -C2 alpha eps0/k0 eps1 + S_eps,
        alpha (k1 - k0)/dt     = -alpha eps1/k0 k1 + S_k."""
    eps1 = (eps0 + STEP * s_eps / alpha) / (1 + STEP * C_EPS2 * eps0 / k0)
    k1 = (k0 + STEP * s_k / alpha) / (1 + STEP * eps1 / k0)
    return k1, eps1


@pytest.mark.parametrize("alpha", [1.0, 0.8])
def test_uniform_crowe_sources_raise_k_and_epsilon_by_the_implicit_step(modulation_case, alpha):
    """The same Crowe sources in every cell, S_k = 5 m^2/s^3 and S_eps = 500
    m^2/s^4 (kinematic, per unit mixture volume: 4991 W/m^3 and 4.991e5 per
    m^3 and second with rho 998.2), deposited over 10 DEM sub-steps: in a
    core cell k and epsilon take the hand step to 1e-9 (round-off and the
    walls' influence, a few cells away, are far below it).  The sources
    raise both, by 10 % of k0 and eps0 over one step at alpha = 1 (their
    sizes, S dt/alpha, against k0 = 0.01 and eps0 = 1); with the
    modulation off they are given to the model and ignored."""
    rho = 998.2
    s_k, s_eps = 5.0, 500.0
    sources = dict(kPower=s_k * rho, epsilonRate=s_eps * rho, uniform=True, alpha=alpha)
    on = run_modulation(modulation_case, modulation=True, **sources)
    off = run_modulation(modulation_case, modulation=False, **sources)
    k_on, eps_on = implicit_step(K0, EPS0, s_k, s_eps, alpha)
    k_off, eps_off = implicit_step(K0, EPS0, 0.0, 0.0, alpha)
    for cell in on.values():
        assert cell["S_k"] == pytest.approx(s_k, rel=1e-12)
        assert cell["S_epsilon"] == pytest.approx(s_eps, rel=1e-12)
        assert cell["k"] == pytest.approx(k_on, rel=1e-9)
        assert cell["epsilon"] == pytest.approx(eps_on, rel=1e-9)
        assert off[cell["cell"]]["k"] == pytest.approx(k_off, rel=1e-9)
        assert off[cell["cell"]]["epsilon"] == pytest.approx(eps_off, rel=1e-9)
        # direction and size of the effect, by hand: epsilon's sink factor
        # 1 + dt C2 eps0/k0 = 1.0384, so the sources add (dt S_eps/alpha)/1.0384
        # = 0.1/alpha/1.0384 to epsilon; k gains (dt S_k/alpha)/(1 + dt eps1/k0)
        # less the extra dissipation of the raised epsilon (k_on 0.0107718,
        # k_off 0.0098110 at alpha 1; 0.0110114 at 0.8)
        dk, deps = HAND_EFFECT[alpha]
        assert cell["k"] - off[cell["cell"]]["k"] == pytest.approx(dk, rel=1e-5)  # 6 figures written
        assert cell["epsilon"] - off[cell["cell"]]["epsilon"] == pytest.approx(deps, rel=1e-5)


# The Crowe sources' effect over one step (k, epsilon), m^2/s^2 and m^2/s^3,
# worked by hand above for S_k = 5, S_eps = 500, k0 = 0.01, eps0 = 1, dt 2e-4
HAND_EFFECT = {1.0: (9.60749e-4, 0.0963020), 0.8: (1.200370e-3, 0.120378)}


def test_one_particles_crowe_sources_act_in_its_cell_only(modulation_case):
    """One bead of 2 mm inside one core cell with the k power and epsilon
    rate of a bead lagging by 0.3 m/s in water (Re 599, f_p = 1 + 0.15
    599^0.687 = 13.14: 3 pi mu d f_p u^2 = 2.23e-5 W; C'eps3 = 1.92 0.085
    599^1.416 = 1398, rho C'eps3 nu^2 f_p u^2/d = 8.28e-4 kg m^2/s^4,
    docs/models.md, Turbulence modulation), the modulation on:
    the cell's k and epsilon take the hand step with S = power/(rho V_cell)
    to 1 % of the change they make (the step's diffusion to the 6
    neighbours, dt (nu + nu_t)/dx^2 ~ 3e-4 each, takes a few 1e-3 of it);
    a core cell 0.1 m away decays as if there were no particle (1e-9)."""
    rho = 998.2
    power, rate = 2.23e-5, 8.28e-4
    cells = run_modulation(modulation_case, modulation=True, kPower=power, epsilonRate=rate)
    held = [c for c in cells.values() if c["weight"] > 0]
    assert len(held) == 1 and held[0]["weight"] == pytest.approx(1.0, rel=1e-12)
    cell = held[0]
    s_k, s_eps = power / (rho * cell["volume"]), rate / (rho * cell["volume"])
    # to the 12 figures modulationEval prints
    assert cell["S_k"] == pytest.approx(s_k, rel=1e-10) and cell["S_epsilon"] == pytest.approx(s_eps, rel=1e-10)
    k_on, eps_on = implicit_step(K0, EPS0, s_k, s_eps, 1.0)
    k_off, eps_off = implicit_step(K0, EPS0, 0.0, 0.0, 1.0)
    assert cell["k"] - k_off == pytest.approx(k_on - k_off, rel=0.01)
    assert cell["epsilon"] - eps_off == pytest.approx(eps_on - eps_off, rel=0.01)
    assert cell["k"] > k_off and cell["epsilon"] > eps_off
    reference = next(c for c in cells.values() if c["weight"] == 0)
    assert reference["k"] == pytest.approx(k_off, rel=1e-9)
    assert reference["epsilon"] == pytest.approx(eps_off, rel=1e-9)


def test_random_walk_disperses_tracers_as_the_eddy_lifetime_model(tmp_path, built):
    """1000 neutrally buoyant 50 um beads (tau_p = rho d^2/(18 mu) = 0.14
    ms) released at rest in still water of frozen, uniform k = 0.01 m^2/s^2
    and epsilon = 1 m^2/s^3, with drag only (no gravity).  A tracer ends each
    eddy with no slip, so every eddy lasts T = k/epsilon = 10 ms (the
    crossing-time branch never binds) and holds an independent Gaussian u'
    of variance sigma^2 = 2k/3 per component.  Over n whole eddies a tracer
    moves T sum u'_i less the lag tau_p u'_n (the velocity it has not yet
    taken up; the earlier lags telescope), so each component's mean square
    displacement is
        <x^2> = sigma^2 (n T^2 - 2 T tau_p + tau_p^2),
    linear in t = n T: diffusion with D = sigma^2 T/2, not the ballistic
    sigma^2 t^2 of a fluctuation never renewed (6x larger at 6 eddies) nor
    the 2k/9 variance of OpenFOAM's stochasticDispersionRAS (3x smaller).
    Tolerance 8 %: 3000 squared Gaussian displacements have a relative
    standard error of sqrt(2/3000) = 2.6 %.  No contacts (collisionModel
    none): the beads pass through one another, as tracers do."""
    case, cfg = dem_case(tmp_path, dt_cfd=PAPER_CFD, dt_dem=PAPER_DEM, gravity=(0.0, 0.0, 0.0))
    with_forces(case, {"DiFeliceDrag": {"alphac": "alpha.water"}})
    with_dispersion(case, "paperRandomWalk")
    rho = RHO_DEMEVAL
    with FoamFile(case / "constant" / "kinematicCloudProperties") as f:
        f["constantProperties"]["rho0"] = rho
        f["subModels"]["collisionModel"] = "none"
    d, k, epsilon = 50e-6, 0.01, 1.0
    tau_p, big_t = rho * d**2 / (18 * WATER_VISCOSITY), k / epsilon
    rng = np.random.default_rng(5)
    start = []
    for _ in range(1000):  # r < 7 mm: 3 rms displacements (2 mm at 0.06 s) from the wall
        r, phi = 0.007 * math.sqrt(rng.random()), 2 * math.pi * rng.random()
        start.append((r * math.cos(phi), r * math.sin(phi), rng.uniform(0.25, 0.35)))
    steps_per_eddy = round(big_t / PAPER_CFD)  # 50
    states = contacts.evolve(case, [particle(x, d=d) for x in start], steps=6 * steps_per_eddy,
                             every=3 * steps_per_eddy, k=k, epsilon=epsilon)
    sigma2 = 2 * k / 3
    x0 = states[0].rows[:, POS]
    assert len(states) == 3 and all(len(s.rows) == len(start) for s in states)
    for state, n in zip(states[1:], (3, 6)):
        msd = ((state.rows[:, POS] - x0) ** 2).mean()  # over particles and components
        expected = sigma2 * (n * big_t**2 - 2 * big_t * tau_p + tau_p**2)
        assert msd == pytest.approx(expected, rel=0.08), (n, msd, expected)
