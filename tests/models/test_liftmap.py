"""The lift map (`run-case models lift-map`, pycase.liftmap) against a hand
calculation written here, at two radii of a developed water profile.

The profile's values are the quick preset's water run at 4.5 m/s (its map
at r/R 0.3 and 0.9), given as inputs, so the test needs no run.  The hand
calculation assembles Loth's lift, docs/models.md, Particle motion,
    F = (pi/8) rho d^2 |u_r| [C_Lw (u_r x w)/|w| + C_LW (u_r x W)/|W|],
for a bead on the +x radius lagging by the slip, spinning at W = w/2, and
averages it over u' (each component normal with variance 2k/3) on the same
Gauss-Hermite nodes; the coefficients come from the C++ correlations
(test_correlations pins those).  What is tested is the map's assembly:
the states it hands the force classes, the average, the sign (centre-ward
positive) and the unit (the buoyant weight)."""
import math

import numpy as np
import pytest

from pycase import liftmap
from pycase.config import WATER_DENSITY as RHO, WATER_VISCOSITY as MU
from pycase.models import evaluate as coeff

pytestmark = pytest.mark.solver
D, RHO_P, G = 2e-3, 2450.0, 9.81
# quick-water at 4.5 m/s: r/R, U_z (m/s), dU_z/dr (1/s), k (m^2/s^2); frictional gradient Pa/m
PROFILE = liftmap.WaterProfile(r_over_R=np.array([0.3, 0.9]), radius=0.0152, uz=np.array([5.126, 4.014]),
                               duz_dr=np.array([-39.97, -401.2]), k=np.array([0.06155, 0.1366]),
                               frictional_gradient=5495.5, rho_f=RHO, mu_f=MU, gravity=G, source="test")
WEIGHT = (RHO_P - RHO) * math.pi * D**3 / 6 * G


@pytest.fixture(scope="module")
def lift_map(tmp_path_factory, built):
    return liftmap.lift_map(PROFILE, tmp_path_factory.mktemp("lift-map"), D, RHO_P, log=lambda *_: None)


def hand_slip():
    """Drag = buoyant weight - V_p G_fric, with Di Felice at alpha = 1:
    F = (pi/8) C_d0 rho d^2 s^2 (docs/models.md, Particle motion), solved by bisection."""
    load = WEIGHT - math.pi * D**3 / 6 * PROFILE.frictional_gradient
    lo, hi = 1e-3, 2.0
    for _ in range(50):
        s = 0.5 * (lo + hi)
        drag = math.pi / 8 * coeff("difelice", re=RHO * s * D / MU)["Cd0"] * RHO * D**2 * s**2
        lo, hi = (s, hi) if drag < load else (lo, s)
    return 0.5 * (lo + hi)


def hand_loth(slip_velocity, shear, k, instantaneous):
    """Centre-ward Loth lift / buoyant weight, averaged over u' if instantaneous."""
    omega = np.array([0.0, -shear, 0.0])  # curl of (U + shear x) e_z
    spin = omega / 2
    nodes, weights = np.polynomial.hermite_e.hermegauss(5 if instantaneous else 1)
    weights = weights / weights.sum()
    sigma = math.sqrt(2 * k / 3) if instantaneous else 0.0
    total = 0.0
    for a, wa in zip(nodes, weights):
        for b, wb in zip(nodes, weights):
            for c, wc in zip(nodes, weights):
                ur = np.array([sigma * a, sigma * b, slip_velocity + sigma * c])
                magur = np.linalg.norm(ur)
                re = RHO * magur * D / MU
                c_shear = coeff("loth", re=re, omega_star=np.linalg.norm(omega) * D / magur)["C_L_shear"]
                c_spin = coeff("loth", re=re, spin_star=np.linalg.norm(spin) * D / magur)["C_L_spin"]
                force = math.pi / 8 * RHO * D**2 * magur * (
                    c_shear * np.cross(ur, omega) / np.linalg.norm(omega)
                    + c_spin * np.cross(ur, spin) / np.linalg.norm(spin))
                total += wa * wb * wc * -force[0] / WEIGHT
    return total


def test_equilibrium_slip(lift_map):
    assert lift_map["meta"]["equilibrium_slip_m_s"] == pytest.approx(hand_slip(), rel=0.01)  # the map interpolates a table
    assert lift_map["meta"]["buoyant_weight_N"] == pytest.approx(WEIGHT, rel=1e-12)


@pytest.mark.parametrize("instantaneous", [False, True])
def test_loth_lift_against_the_hand_calculation(lift_map, instantaneous):
    slip_velocity = lift_map["meta"]["equilibrium_slip_m_s"]
    name = liftmap.column("loth", "absolute", "instantaneous" if instantaneous else "mean")
    for i in range(2):
        hand = hand_loth(slip_velocity, PROFILE.duz_dr[i], PROFILE.k[i], instantaneous)
        # 1e-3 of the weight: the class interpolates the carrier at the bead
        assert lift_map[name][i] == pytest.approx(hand, abs=1e-3)


def test_directions_of_the_readings(lift_map):
    """What the audit of the readings expects (docs/models.md, Readings of the
    lift): with the instantaneous slip Loth's net lift is wall-ward in the
    core (r/R 0.3) and centre-ward near the wall (0.9), so the beads gather
    in an annulus between; with the relative spin it is wall-ward at both;
    Saffman-Mei + Magnus is centre-ward at both, and stronger near the wall."""
    loth = lift_map[liftmap.column("loth", "absolute", "instantaneous")]
    assert loth[0] < -0.01 and loth[1] > 0.01
    assert np.all(lift_map[liftmap.column("loth", "relative", "instantaneous")] < -0.01)
    saffman = lift_map[liftmap.column("saffman-magnus", "absolute", "instantaneous")]
    assert np.all(saffman > 0.01) and saffman[1] > saffman[0]
    # Loth with the relative spin is Loth with the spin part removed: more wall-ward
    assert np.all(lift_map[liftmap.column("loth", "relative", "mean")] < lift_map[liftmap.column("loth", "absolute", "mean")])


def test_bad_water_runs_are_refused_before_anything_runs(tmp_path):
    from pycase import cli
    from pycase.config import ConfigError

    with pytest.raises(ConfigError, match="no case.json"):
        liftmap.water_profile(tmp_path / "nothing")
    assert cli.main(["models", "lift-map", str(tmp_path / "nothing")]) == 2


def test_a_laden_run_needs_laden(tmp_path):
    """A run with particles is refused as a water run, naming --laden; with
    it, the same run is read as far as its results (here: none yet)."""
    import json

    from pycase import casegen, cli
    from pycase.config import ConfigError, make_config

    run = tmp_path / "laden"
    run.mkdir()
    (run / "case.json").write_text(json.dumps(casegen.case_record(make_config("smoke", cv=0.025))))
    with pytest.raises(ConfigError, match=r"has particles \(C_v 2.5 %\).*--laden"):
        liftmap.water_profile(run)
    with pytest.raises(ConfigError, match="not post-processed"):
        liftmap.water_profile(run, laden=True)
    assert cli.main(["models", "lift-map", str(run), "--laden"]) == 2
    # the measured slip needs beads: refused without --laden, before the run is read
    with pytest.raises(ConfigError, match="a water run has no beads to measure"):
        cli.cmd_models(cli._parser().parse_args(["models", "lift-map", str(tmp_path / "none"),
                                                      "--measured-slip"]))


def test_a_leading_bead_feels_the_lift_reversed(lift_map, tmp_path):
    """With the measured slip: at r/R 0.3 the bead lags by the equilibrium
    slip, the map's own value there; at 0.9 it leads the water by as much,
    as beads next to the wall do (they come from the fast core). Every force
    term is odd in the slip (u_r x omega, u_r x Omega) and the u' nodes are
    symmetric, so the lift there is the equilibrium map's with its sign
    turned, in every model and reading; a NaN slip (no beads) gives no lift."""
    s = lift_map["meta"]["equilibrium_slip_m_s"]
    measured = liftmap.lift_map(PROFILE, tmp_path, D, RHO_P, log=lambda *_: None, slip_profile=np.array([s, -s]))
    assert measured["meta"]["slip"] == "measured" and list(measured["slip_m_s"]) == [s, -s]
    for lift, spin, _ in liftmap.LIFT_READINGS:
        for reading in liftmap.SLIPS:
            name = liftmap.column(lift, spin, reading)
            assert measured[name][0] == pytest.approx(lift_map[name][0], abs=1e-9)
            assert measured[name][1] == pytest.approx(-lift_map[name][1], abs=1e-9)
    # Loth's default, centre-ward at 0.9 for a lagging bead, is wall-ward for a leading one
    assert measured[liftmap.column("loth", "absolute", "instantaneous")][1] < -0.01
    none = liftmap.lift_map(PROFILE, tmp_path, D, RHO_P, log=lambda *_: None, slip_profile=np.array([s, np.nan]))
    assert math.isnan(none[liftmap.column("loth", "absolute", "mean")][1])


def test_measured_slip_reads_the_rings(tmp_path):
    """Ring slips 0.12, 0.08, -0.10 m/s at r/R 0.2, 0.6, 0.9 and no beads in
    the wall ring (0.97): the centre ring's value inside it, linear between,
    NaN beyond 0.9."""
    run = tmp_path / "run"
    (run / "results").mkdir(parents=True)
    (run / "results" / "profiles.csv").write_text(
        "r_over_R,Uz_fluid_m_s,Uz_particle_m_s\n0.2,5.12,5.0\n0.6,4.58,4.5\n0.9,3.9,4.0\n0.97,3.2,nan\n")
    slips = liftmap.measured_slip(run, [0.1, 0.4, 0.75, 0.9, 0.95])
    assert slips[:4] == pytest.approx([0.12, 0.10, -0.01, -0.10])
    assert math.isnan(slips[4])
