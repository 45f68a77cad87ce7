"""The compiled force classes on one particle in a prescribed flow
(particleForcesEval): magnitudes against the force formulas of docs/models.md, Particle motion
written out here, and directions.  Coefficients come from the C++
correlations, which test_correlations.py pins to hand values; what is tested
here is how each class assembles its force: prefactors, vectors, signs."""
import math

import numpy as np
import pytest
from foamlib import FoamFile

from pycase import forces, liftmap
from pycase.config import WATER_DENSITY as RHO, WATER_VISCOSITY as MU
from pycase.models import evaluate as coeff

pytestmark = pytest.mark.solver
D = 2e-3
# The carrier velocity at the particle is interpolated on a real mesh; the
# forces are compared with the formulas evaluated at the values the
# application reports, to 1e-6.  Shear lifts to 1e-4: the classes interpolate
# the vorticity (cellPoint) where the application reports its cell value
# (a uniform shear makes them agree to about 1e-5).
REL = 1e-6


def case_with_lift(tmp_path_factory, lift, pressure_gradient="full", **readings):
    name = "-".join([lift, pressure_gradient, *readings.values()])
    return liftmap.force_case(tmp_path_factory.mktemp(name) / "case", lift, pressure_gradient=pressure_gradient,
                              **readings)


@pytest.fixture(scope="module")
def loth(tmp_path_factory, built):
    return case_with_lift(tmp_path_factory, "loth")


@pytest.fixture(scope="module")
def carrier_acceleration(tmp_path_factory, built):
    """The Loth case with OpenFOAM's rho_c V DU_c/Dt instead of the paper's F_p."""
    return case_with_lift(tmp_path_factory, "loth", "carrier-acceleration")


@pytest.fixture(scope="module")
def saffman_magnus(tmp_path_factory, built):
    return case_with_lift(tmp_path_factory, "saffman-magnus")


@pytest.fixture(scope="module")
def loth_relative_spin(tmp_path_factory, built):
    return case_with_lift(tmp_path_factory, "loth", loth_spin="relative")


@pytest.fixture(scope="module")
def loth_equilibrium_spin(tmp_path_factory, built):
    return case_with_lift(tmp_path_factory, "loth", loth_spin="equilibrium")


@pytest.fixture(scope="module")
def mean_slip(tmp_path_factory, built):
    """Loth lift and Crowe's sources fed with the mean slip (u' removed)."""
    return case_with_lift(tmp_path_factory, "loth", lift_slip="mean", modulation_slip="mean")


def slip(out, up):
    return np.array(out["Uc"]) - np.array(up)


def test_di_felice_drag(loth):
    # Dilute limit (alpha = 1): F = (pi/8) C_d0 rho d^2 |u_r| u_r, as Sp u_r.
    up = (0.0, 0.0, 4.0)
    out = forces.evaluate(loth, up=up, uc0=4.5)
    ur = slip(out, up)
    re = RHO * np.linalg.norm(ur) * D / MU
    assert out["Re"] == pytest.approx(re, rel=REL)
    cd0 = coeff("difelice", re=re)["Cd0"]
    drag = out["forces"]["DiFeliceDrag"]
    assert drag["Su"] == [0, 0, 0]
    assert drag["Sp"] * ur == pytest.approx(math.pi / 8 * cd0 * RHO * D**2 * np.linalg.norm(ur) * ur, rel=REL)
    # Hand value: u_r = 0.5 m/s, Re = 998.2, C_d0 = (0.63 + 4.8/31.594)^2 = 0.611415,
    # F = 0.392699 * 0.611415 * 998.2 * 4e-6 * 0.25 = 2.3967e-4 N, upwards (drag on a lagging bead).
    assert drag["Sp"] * ur[2] == pytest.approx(2.3967e-4, rel=5e-5)  # the 5 figures' rounding, 2e-5


def test_di_felice_voidage_term(loth):
    """At a carrier volume fraction eps < 1 (paper's Di Felice, 1994):
    Re = eps rho d |u_r|/mu, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2),
    F = (pi/8) C_d0 rho d^2 eps^(2 - chi) |u_r| u_r.  Hand values at
    eps = 0.8, u_r = 0.5 m/s, d = 2 mm: Re = 798.56, log10 Re = 2.90232,
    chi = 3.7 - 0.65 exp(-0.98325) = 3.45684, eps^(2 - chi) = 0.8^-1.45684
    = 1.38415, C_d0 = (0.63 + 4.8/28.2588)^2 = 0.639774, so
    F = 0.392699 * 0.639774 * 998.2 * 4e-6 * 1.38415 * 0.25 = 3.4712e-4 N,
    upwards on a lagging bead: 1.45 times the dilute force at the same slip
    (2.3967e-4 N, test_di_felice_drag), more than the voidage alone in Re
    would give (the dilute C_d0 at Re 798.56 is 4.6 % above that at 998.2)."""
    up = (0.0, 0.0, 4.0)
    out = forces.evaluate(loth, up=up, uc0=4.5, alpha=0.8)
    ur = slip(out, up)
    assert out["Re"] == pytest.approx(RHO * np.linalg.norm(ur) * D / MU, rel=REL)  # reported without voidage
    drag = out["forces"]["DiFeliceDrag"]
    assert drag["Sp"] * ur[2] == pytest.approx(3.4712e-4, rel=5e-5)  # the 5 figures' rounding, 1.5e-5
    assert drag["Sp"] * ur[2] > 0
    dilute = forces.evaluate(loth, up=up, uc0=4.5)["forces"]["DiFeliceDrag"]["Sp"] * ur[2]
    assert drag["Sp"] * ur[2] / dilute == pytest.approx(3.4712 / 2.3967, rel=1e-4)  # both roundings


@pytest.mark.parametrize("form, pressure_force", [("full", "fullPressureGradient"),
                                                  ("carrier-acceleration", "carrierPressureGradient")])
def test_buoyancy_counted_once(form, pressure_force, request):
    # gravity acts with (1 - rho_c/rho_p): m g (1 - rho_c/rho_p) = (rho_p - rho_c) V g, downwards.
    out = forces.evaluate(request.getfixturevalue({"full": "loth", "carrier-acceleration": "carrier_acceleration"}[form]))
    weight = np.array(out["forces"]["gravity"]["Su_noncoupled"])
    volume = math.pi * D**3 / 6
    assert weight == pytest.approx([0, 0, -(2450.0 - RHO) * volume * 9.81], rel=REL)
    # Still water, no pressure gradient beyond the hydrostatic head: no
    # pressure-gradient or added-mass force (the buoyancy is not counted again).
    assert pressure_force in out["forces"]
    for name in (pressure_force, "virtualMass"):
        f = out["forces"][name]
        assert np.allclose(f["Su"], 0) and np.allclose(f["Su_noncoupled"], 0)


# A uniform gradient of the pressure less the hydrostatic head on a real
# mesh: the solver's reconstruct(snGrad p |S_f|) is exact for a linear field
# only to the non-orthogonality of the O-grid's cells (the corrected snGrad's
# interpolated cell gradients): measured 1.6e-7 of |F| sideways at the axis,
# 1.9e-4 in a ring cell; 1e-3 of |F| = 2.3e-8 N.
def test_full_pressure_gradient_force_hand_numbers(loth):
    """The paper's F_p = -V_p grad p (Eq. 20).  Upflow at 4.5 m/s loses
    5.4 kPa/m to friction: grad p = (0, 0, -5400) Pa/m (a sideways 1000 Pa/m
    as well, for the direction).  A 2 mm bead, V_p = pi d^3/6 = 4.18879e-9
    m^3: F = (-4.18879e-6, 0, +2.26195e-5) N, 37.9 % of its buoyant weight
    (2450 - 998.2) V g = 5.96574e-5 N, upwards.  On the particle only: no part
    of it goes to the water (Su, the coupled part, is zero)."""
    # At the axis and in two non-orthogonal core cells: there OpenFOAM v1912's
    # own fvc::reconstruct, as compiled into the library, gave a sideways
    # 0.9e-3 and 8.6e-3 N (its aliasing, cellReconstruct.H)
    for position in ((0.0, 0.0, 0.3), (0.002, 0.003, 0.31), (0.008, 0.003, 0.3)):
        out = forces.evaluate(loth, position=position, pressure_gradient=(1000.0, 0.0, -5400.0))
        f = out["forces"]["fullPressureGradient"]
        assert np.allclose(f["Su"], 0) and f["Sp"] == 0
        assert np.array(f["Su_noncoupled"]) == pytest.approx([-4.18879e-6, 0.0, 2.26195e-5], rel=1e-3, abs=2.3e-8)
        weight = -out["forces"]["gravity"]["Su_noncoupled"][2]
        assert f["Su_noncoupled"][2] / weight == pytest.approx(0.37916, rel=1e-4)


def test_equilibrium_slip_in_developed_flow(loth, carrier_acceleration):
    """A bead held in developed upflow, water at 4.5 m/s, frictional
    gradient 5,400 Pa/m.  With the paper's F_p its slip u_s solves
        (rho_p - rho_f) V g - V G_fric = (pi/8) C_d0(Re) rho_f d^2 u_s^2,
    C_d0 = (0.63 + 4.8/sqrt(Re))^2, Re = rho_f u_s d/mu (Di Felice at
    alpha = 1): u_s = 0.17303 m/s (Re 345.4), against 0.22816 m/s (Re 455.5)
    in still water, which is what OpenFOAM's rho_f V DU_f/Dt gives, zero in
    developed flow.  The test's own root of that equation (scipy), then the
    code's forces at that slip sum to zero (to 1e-4 of the weight: the root's
    digits), and at the other form's slip they do not."""
    from scipy.optimize import brentq

    volume = math.pi * D**3 / 6
    weight = (2450.0 - RHO) * volume * 9.81

    def drag(u):
        re = RHO * u * D / MU
        return math.pi / 8 * (0.63 + 4.8 / math.sqrt(re)) ** 2 * RHO * D**2 * u * u

    grad = (0.0, 0.0, -5400.0)
    for case, g_fric, expected in ((loth, 5400.0, 0.17303), (carrier_acceleration, 0.0, 0.22816)):
        u_s = brentq(lambda u: drag(u) - (weight - volume * g_fric), 1e-4, 2.0, xtol=1e-12)
        assert u_s == pytest.approx(expected, rel=1e-4)
        out = forces.evaluate(case, up=(0.0, 0.0, 4.5 - u_s), uc0=4.5, pressure_gradient=grad)
        assert out["Uc"][2] == pytest.approx(4.5, rel=1e-9)
        total = 0.0
        for name, f in out["forces"].items():
            total += f["Su"][2] + f["Su_noncoupled"][2] + f["Sp"] * (out["Uc"][2] - (4.5 - u_s))
        assert abs(total) < 1e-4 * weight, out["forces"]
        other = 0.22816 if g_fric else 0.17303
        out = forces.evaluate(case, up=(0.0, 0.0, 4.5 - other), uc0=4.5, pressure_gradient=grad)
        total = sum(f["Su"][2] + f["Su_noncoupled"][2] + f["Sp"] * (out["Uc"][2] - (4.5 - other))
                    for f in out["forces"].values())
        # The difference is the frictional gradient's force, V_p G_fric = 0.379 of the weight:
        # up at the still-water slip with F_p (too much drag), down at the smaller slip without it
        assert abs(total) == pytest.approx(volume * 5400.0, rel=2e-3)
        assert (total > 0) == (g_fric > 0)


def test_loth_shear_lift_direction_and_sign_change(loth):
    # Carrier (4.5 - 100 x) e_z: faster towards -x; vorticity +100 e_y.
    position = (0.002, 0.001, 0.305)
    for lag, towards_faster in ((0.01, True), (0.3, False)):  # Re_p ~ 20, then ~ 600 (> 59: negative C_L)
        probe = forces.evaluate(loth, position=position, uc0=4.5, shear=-100)
        up = (0.0, 0.0, probe["Uc"][2] - lag)
        out = forces.evaluate(loth, position=position, up=up, uc0=4.5, shear=-100)
        ur, omega = slip(out, up), np.array(out["omega_cell"])
        assert omega[1] == pytest.approx(100, rel=1e-3)
        magur, magw = np.linalg.norm(ur), np.linalg.norm(omega)
        re = RHO * magur * D / MU  # Re_p of the slip, written here (the code's must agree)
        assert out["Re"] == pytest.approx(re, rel=1e-9)
        cl = coeff("loth", re=re, omega_star=magw * D / magur)["C_L_shear"]
        expected = math.pi / 8 * RHO * D**2 * magur * cl * np.cross(ur, omega) / magw
        lift = np.array(out["forces"]["LothLift"]["Su"])
        assert lift == pytest.approx(expected, rel=1e-4, abs=1e-12)
        assert (lift[0] < 0) == towards_faster and abs(lift[0]) > 100 * abs(lift[1])


def test_spin_lift_direction(loth, saffman_magnus):
    # Spinning about +z, moving along +x through still water: pushed along
    # u_r x Omega_p = (-0.1, 0, 0) x (0, 0, 100) = (0, +10, 0): +y.
    up, spin = (0.1, 0.0, 0.0), (0.0, 0.0, 100.0)
    out = forces.evaluate(loth, up=up, spin=spin)
    ur, w = slip(out, up), np.array(spin)
    magur = np.linalg.norm(ur)
    assert magur == pytest.approx(0.1, rel=1e-9) and out["Re"] == pytest.approx(RHO * 0.1 * D / MU, rel=1e-9)
    cl = coeff("loth", re=RHO * 0.1 * D / MU, spin_star=np.linalg.norm(w) * D / magur)["C_L_spin"]
    expected = math.pi / 8 * RHO * D**2 * magur * cl * np.cross(ur, w) / np.linalg.norm(w)
    lift = np.array(out["forces"]["LothLift"]["Su"])
    assert lift == pytest.approx(expected, rel=REL, abs=1e-15)
    assert lift[1] > 0
    # Magnus (Oesterle & Bui Dinh): Omega_rel = -Omega_p in still water;
    # F = (pi/8) rho d^3 (Re_p/Re_r) C_lm (Omega_rel x u_r), also along +y.
    out = forces.evaluate(saffman_magnus, up=up, spin=spin)
    w_rel = -w
    re_r = RHO * np.linalg.norm(w_rel) * D**2 / MU
    re = RHO * 0.1 * D / MU
    assert out["Re"] == pytest.approx(re, rel=1e-9)
    c_lm = coeff("magnus", re=re, re_r=re_r)["C_lm"]
    expected = math.pi / 8 * RHO * D**3 * re / re_r * c_lm * np.cross(w_rel, ur)
    magnus = np.array(out["forces"]["MagnusLift"]["Su"])
    assert magnus == pytest.approx(expected, rel=REL, abs=1e-15)
    assert magnus[1] > 0
    # Without shear there is no Saffman-Mei force.
    assert np.allclose(out["forces"]["SaffmanMeiLift"]["Su"], 0)


def loth_parts(out, ur, spin):
    """Loth's shear and spin parts (N) for slip ur, the cell's vorticity and
    the spin `spin`, from the C++ coefficients (test_correlations pins them)."""
    omega = np.array(out["omega_cell"])
    magur, magw, mags = np.linalg.norm(ur), np.linalg.norm(omega), np.linalg.norm(spin)
    scale = math.pi / 8 * RHO * D**2 * magur
    cl_shear = coeff("loth", re=out["Re_lift"], omega_star=magw * D / magur)["C_L_shear"]
    shear = scale * cl_shear * np.cross(ur, omega) / magw
    if mags == 0:
        return shear, np.zeros(3)
    cl_spin = coeff("loth", re=out["Re_lift"], spin_star=mags * D / magur)["C_L_spin"]
    return shear, scale * cl_spin * np.cross(ur, spin) / mags


def test_loth_spin_readings(loth, loth_relative_spin, loth_equilibrium_spin):
    """The spin of Loth's spin part, by the reading (docs/models.md, Readings
    of the lift).  Carrier (4.5 - 100 x) e_z, vorticity +100 e_y, the bead
    lagging by 0.3 m/s (Re_p about 600).  A bead spinning at half the
    vorticity: absolute gives shear + spin part, relative the shear part only.
    A bead spun by a collision about z: equilibrium ignores it and takes
    half the vorticity.  The spin part of omega_f/2 pushes the lagging bead
    towards the faster water (-x); relative with a bead at rest reverses it."""
    position = (0.002, 0.001, 0.305)
    probe = forces.evaluate(loth, position=position, uc0=4.5, shear=-100)
    up = (0.0, 0.0, probe["Uc"][2] - 0.3)
    half_vorticity = np.array([0.0, 50.0, 0.0])

    def run(case, spin):
        out = forces.evaluate(case, position=position, up=up, spin=tuple(spin), uc0=4.5, shear=-100)
        out["Re_lift"] = RHO * np.linalg.norm(slip(out, up)) * D / MU  # written here, the code's must agree
        assert out["Re"] == pytest.approx(out["Re_lift"], rel=1e-9)
        assert out["omega_cell"][1] == pytest.approx(100, rel=1e-3)
        return out, slip(out, up), np.array(out["forces"]["LothLift"]["Su"])

    out, ur, absolute = run(loth, half_vorticity)
    shear, spin_part = loth_parts(out, ur, half_vorticity)
    assert absolute == pytest.approx(shear + spin_part, rel=1e-4, abs=1e-12)
    assert spin_part[0] < 0 and abs(spin_part[0]) > 100 * abs(spin_part[1])  # towards the faster water

    # The readings take half the vorticity the class sees, the cell's (which
    # is 100 to 1e-3 on this mesh): a bead spun at exactly 50 rad/s keeps a
    # relative spin of that difference.
    out, ur, relative = run(loth_relative_spin, half_vorticity)
    shear, residual = loth_parts(out, ur, half_vorticity - np.array(out["omega_cell"]) / 2)
    assert relative == pytest.approx(shear + residual, rel=1e-4, abs=1e-12)
    assert np.linalg.norm(relative - shear) < 0.01 * np.linalg.norm(spin_part)  # the spin part is gone
    out, ur, relative_at_rest = run(loth_relative_spin, np.zeros(3))
    shear, reversed_spin = loth_parts(out, ur, -np.array(out["omega_cell"]) / 2)
    assert relative_at_rest == pytest.approx(shear + reversed_spin, rel=1e-4, abs=1e-12)
    assert reversed_spin[0] > 0  # towards the slower water

    out, ur, equilibrium = run(loth_equilibrium_spin, (0.0, 0.0, 300.0))
    assert equilibrium == pytest.approx(sum(loth_parts(out, ur, np.array(out["omega_cell"]) / 2)), rel=1e-4,
                                        abs=1e-12)
    assert np.linalg.norm(equilibrium - absolute) < 1e-3 * np.linalg.norm(absolute)


def test_lift_slip_readings(loth, mean_slip):
    """The slip the lift sees, by the reading: instantaneous takes the carrier
    velocity with the eddy's u' (as the drag does), mean without it, and
    Re_p from that slip.  Same bead, same eddy, different lifts."""
    position = (0.002, 0.001, 0.305)
    probe = forces.evaluate(loth, position=position, uc0=4.5, shear=-100)
    up = (0.0, 0.0, probe["Uc"][2] - 0.05)
    u_turb = np.array([0.04, 0.0, 0.15])
    lifts = {}
    for name, case in (("instantaneous", loth), ("mean", mean_slip)):
        out = forces.evaluate(case, position=position, up=up, u_turb=tuple(u_turb), uc0=4.5, shear=-100)
        assert out["Uc"] == pytest.approx(np.array(probe["Uc"]) + u_turb, rel=1e-12)  # the forces' carrier velocity
        ur = slip(out, up) - (u_turb if name == "mean" else 0)
        out["Re_lift"] = RHO * np.linalg.norm(ur) * D / MU
        if name == "instantaneous":
            assert out["Re_lift"] == pytest.approx(out["Re"], rel=1e-9)  # the drag's Re_p
        lifts[name] = np.array(out["forces"]["LothLift"]["Su"])
        assert lifts[name] == pytest.approx(loth_parts(out, ur, np.zeros(3))[0], rel=1e-4, abs=1e-12)
    # With u' = 0.15 m/s on a 0.05 m/s lag, the two differ in size and in Re_p branch
    assert np.linalg.norm(lifts["instantaneous"] - lifts["mean"]) > 0.5 * np.linalg.norm(lifts["mean"])


def test_crowe_source_slip_readings(loth, mean_slip):
    """Crowe's sources of one bead (paper Eqs. 5-9), written out here:
    S_k V = 3 pi mu d f_p |u - v|^2, S_eps V = rho C'eps3 nu^2 f_p |u - v|^2/d,
    f_p = 1 + 0.15 Re_p^0.687, C'eps3 = 1.92 x 0.085 Re_p^1.416, with the
    slip of the reading.  Their ratio is C'eps3 nu/(3 pi d^2), about
    4.3e-3 Re_p^1.416 1/s for 2 mm beads in water."""
    up = (0.0, 0.0, 0.1)
    u_turb = np.array([0.1, 0.0, 0.3])
    nu = MU / RHO
    for case, seen in ((loth, u_turb), (mean_slip, np.zeros(3))):
        out = forces.evaluate(case, up=up, uc0=1.0, u_turb=tuple(u_turb))
        ur2 = float(np.sum((np.array(out["Uc"]) - u_turb + seen - np.array(up)) ** 2))
        re = math.sqrt(ur2) * D / nu
        fp = 1 + 0.15 * re**0.687
        assert out["crowe"]["k_power_W"] == pytest.approx(3 * math.pi * MU * D * fp * ur2, rel=1e-9)
        assert out["crowe"]["epsilon_rate"] == pytest.approx(
            RHO * 1.92 * 0.085 * re**1.416 * nu**2 * fp * ur2 / D, rel=1e-9)
        ratio = out["crowe"]["epsilon_rate"] / out["crowe"]["k_power_W"]
        assert ratio / re**1.416 == pytest.approx(4.34e-3, rel=2e-3)


def test_saffman_mei_pushes_lagging_particle_to_faster_fluid(saffman_magnus):
    position = (0.002, 0.001, 0.305)
    probe = forces.evaluate(saffman_magnus, position=position, uc0=4.5, shear=-100)
    up = (0.0, 0.0, probe["Uc"][2] - 0.05)
    out = forces.evaluate(saffman_magnus, position=position, up=up, uc0=4.5, shear=-100)
    ur, omega = slip(out, up), np.array(out["omega_cell"])
    assert omega[1] == pytest.approx(100, rel=1e-3)  # the carrier's vorticity, +100 e_y
    magur, magw = np.linalg.norm(ur), np.linalg.norm(omega)
    re = RHO * magur * D / MU
    assert out["Re"] == pytest.approx(re, rel=1e-9)
    c_ls = coeff("saffman-mei", re=re, beta=D * magw / (2 * magur))["C_ls"]
    expected = 1.615 * D**2 * math.sqrt(RHO * MU / magw) * c_ls * np.cross(ur, omega)
    lift = np.array(out["forces"]["SaffmanMeiLift"]["Su"])
    assert lift == pytest.approx(expected, rel=1e-4, abs=1e-12)
    assert lift[0] < 0  # towards -x, where the water is faster


def test_spin_decays_under_dennis_torque(loth):
    # A 2 mm bead spinning at 200 rad/s about +z in still water.  The test
    # integrates I dOmega/dt = -(rho/2)(d/2)^5 C_R Omega^2 itself, with
    # Dennis et al.'s C_R = 64 pi/Re_r (Re_r <= 32), 12.9/sqrt(Re_r) + 128.4/Re_r
    # above, Re_r = Omega d^2/nu, and I = m d^2/10.
    from scipy.integrate import solve_ivp

    rho_p, omega0, dt, steps = 2450.0, 200.0, 2e-4, 1500
    out = forces.evaluate(loth, spin=(0, 0, omega0), steps=steps, dt=dt)
    history = np.array(out["spin_history"])
    t, w = history[:, 0], history[:, 3]
    assert np.allclose(history[:, 1:3], 0)  # the axis stays +z

    inertia = 0.1 * rho_p * math.pi * D**3 / 6 * D**2

    def rate(_, y):
        re_r = RHO * abs(y[0]) * D**2 / MU
        c_r = 64 * math.pi / re_r if re_r <= 32 else 12.9 / math.sqrt(re_r) + 128.4 / re_r
        return [-RHO / 2 * (D / 2) ** 5 * c_r * abs(y[0]) * y[0] / inertia]

    ode = solve_ivp(rate, (0, t[-1]), [omega0], t_eval=t, rtol=1e-10, atol=1e-10)
    # 0.3 s: from Re_r ~ 800 through the Re_r = 32 switch into the Stokes range.
    assert w[-1] < 0.1 * omega0 and w[-1] > 0
    # The step integrates exactly for the torque coefficient frozen over a
    # step; with 2e-4 s steps (time constant ~0.07 s) the spin follows the ODE
    # to 5.4e-4 (measured): 2e-3 here.
    assert w == pytest.approx(ode.y[0], rel=2e-3)


def test_spin_relaxes_to_half_the_vorticity_in_shear(loth):
    """The fluid torque acts on Omega_rel = omega_f/2 - Omega_p (docs/models.md,
    Particle motion): a bead at rest in a shear of vorticity +400 e_y spins up
    about +y towards omega_f/2 = 200 rad/s, and one spinning at 400 rad/s
    spins down to it; never past it.  The test integrates
    I dOmega/dt = (rho/2)(d/2)^5 C_R |Omega_rel| Omega_rel itself (Dennis et
    al.'s C_R as in test_spin_decays_under_dennis_torque)."""
    from scipy.integrate import solve_ivp

    rho_p, dt, steps = 2450.0, 2e-4, 1000
    inertia = 0.1 * rho_p * math.pi * D**3 / 6 * D**2
    position = (0.002, 0.001, 0.305)
    for start in (0.0, 400.0):
        out = forces.evaluate(loth, position=position, spin=(0, start, 0), uc0=4.5, shear=-400, steps=steps, dt=dt)
        half = out["omega_cell"][1] / 2
        assert half == pytest.approx(200, rel=1e-3)
        history = np.array(out["spin_history"])
        t, w = history[:, 0], history[:, 2]
        # The axis stays y (the cell's vorticity has an x part of 1e-4 of its y part)
        assert np.allclose(history[:, [1, 3]], 0, atol=1e-4 * half)

        def rate(_, y):
            rel = half - y[0]
            re_r = RHO * abs(rel) * D**2 / MU
            c_r = 64 * math.pi / re_r if re_r <= 32 else 12.9 / math.sqrt(re_r) + 128.4 / re_r
            return [RHO / 2 * (D / 2) ** 5 * c_r * abs(rel) * rel / inertia]

        ode = solve_ivp(rate, (0, t[-1]), [start], t_eval=t, rtol=1e-10, atol=1e-10)
        assert w == pytest.approx(ode.y[0], rel=2e-3, abs=1e-3 * half)  # as the still-water test
        # Monotone towards omega_f/2, and at least as fast as in Stokes flow, whose
        # torque pi mu d^3 Omega_rel gives the time constant I/(pi mu d^3) =
        # rho_p d^2/(60 mu) = 0.163 s (Dennis's C_R is above Stokes' at Re_r > 32)
        assert np.all(np.diff(np.sign(start - half) * w) <= 1e-9)
        tau = rho_p * D**2 / (60 * MU)
        assert np.all(np.abs(w - half) <= np.abs(start - half) * np.exp(-t / tau) * 1.001 + 1e-9)
        assert abs(w[-1] - half) < 0.35 * abs(start - half)


def test_pressure_gradient_and_added_mass_in_accelerating_water(carrier_acceleration):
    # U_c = (1 + 10 z) e_z: DU_c/Dt = U_z dU_z/dz = 10 U_z at the particle.
    # carrierPressureGradient is rho_c V DU_c/Dt (with gravity's buoyancy
    # factor this is the paper's -V grad p_static for inviscid water:
    # rho DU/Dt = -grad p + rho g), on the particle only: not returned to the
    # water, whose momentum has the whole -grad p in this form.
    # virtualMass is C_vm rho_c V DU_c/Dt with C_vm = 0.5 explicitly (its
    # -C_vm rho_c V dv/dt part implicit in the mass), returned to the water.
    position = (0.001, 0.001, 0.305)
    out = forces.evaluate(carrier_acceleration, position=position, uc0=1.0, strain=10.0, up=(0.0, 0.0, 4.0))
    uz = out["Uc"][2]
    assert uz == pytest.approx(1 + 10 * 0.305, rel=1e-3)
    volume = math.pi * D**3 / 6
    dudt = np.array([0.0, 0.0, 10.0 * uz])
    assert np.allclose(out["forces"]["carrierPressureGradient"]["Su"], 0)
    pg = np.array(out["forces"]["carrierPressureGradient"]["Su_noncoupled"])
    vm = np.array(out["forces"]["virtualMass"]["Su"])
    assert pg == pytest.approx(RHO * volume * dudt, rel=1e-3, abs=1e-12)
    assert vm == pytest.approx(0.5 * RHO * volume * dudt, rel=1e-3, abs=1e-12)


@pytest.mark.parametrize("entry,word,allowed", [
    ("lothSpin", "sideways", "spin sideways: expected absolute, relative or equilibrium"),
    ("liftSlip", "average", "slip average: expected instantaneous or mean"),
    ("modulationSlip", "average", "modulationSlip average: expected instantaneous or mean"),
])
def test_a_reading_that_is_not_one_stops_with_the_words_allowed(tmp_path, built, entry, word, allowed):
    """A dictionary reading outside its set (written by hand: the config
    layer never writes one) stops the compiled classes before anything is
    computed, naming the entry, the word and the words allowed."""
    case = liftmap.force_case(tmp_path / "case", "loth")
    with FoamFile(case / "system" / "caseParameters") as f:
        f[entry] = word
    with pytest.raises(RuntimeError, match=allowed):
        forces.evaluate(case, uc0=1.0)
