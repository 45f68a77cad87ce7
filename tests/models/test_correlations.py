"""The compiled correlations (pipeCorrelations.H, through correlationsEval)
against hand values and analytic limits written here (docs/models.md, Particle motion and Turbulence modulation)."""
import math

import pytest

from pycase.models import ModelInputError, evaluate

pytestmark = pytest.mark.solver
# Hand values below carry 5-6 significant figures: rel=1e-5 checks the
# formula, not round-off.
HAND = 1e-5


def test_difelice_hand_values():
    # Re = 1: C_d0 = (0.63 + 4.8)^2 = 29.4849 (the issue text's 29.46 is a
    # rounding slip); chi = 3.7 - 0.65 exp(-1.5^2/2) = 3.7 - 0.65*0.324652 = 3.488976
    out = evaluate("difelice", re=1.0)
    assert out["Cd0"] == pytest.approx(29.4849, rel=HAND)
    assert out["chi"] == pytest.approx(3.488976, rel=HAND)
    # chi has its minimum 3.7 - 0.65 = 3.05 at log10 Re = 1.5 (Re = 31.62),
    # symmetric in log10 Re about it.
    assert evaluate("difelice", re=10**1.5)["chi"] == pytest.approx(3.05, rel=HAND)
    for dx in (0.3, 1.0):
        lo, hi = evaluate("difelice", re=10 ** (1.5 - dx))["chi"], evaluate("difelice", re=10 ** (1.5 + dx))["chi"]
        assert lo == pytest.approx(hi, rel=1e-9) and lo > 3.05
    # Re -> 0: chi -> 3.7, C_d0 grows like 23.04/Re (Stokes-like), no NaN.
    zero = evaluate("difelice", re=0.0)
    assert zero["chi"] == 3.7 and math.isfinite(zero["Cd0"])
    assert evaluate("difelice", re=1e-8)["Cd0"] * 1e-8 == pytest.approx(23.04, rel=1e-3)


def test_saffman_mei():
    # Re_p -> 0: C_ls -> 1, Saffman's 1.615 coefficient unchanged.
    assert evaluate("saffman-mei", re=1e-6, beta=0.1)["C_ls"] == pytest.approx(1.0, abs=1e-6)
    # Re_p = 10, beta = 0.25: (1 - 0.3314*0.5) e^-1 + 0.3314*0.5 = 0.8343*0.3678794 + 0.1657 = 0.472622
    assert evaluate("saffman-mei", re=10, beta=0.25)["C_ls"] == pytest.approx(0.472622, rel=HAND)
    # Re_p = 100, beta = 0.25: 0.0524 sqrt(25) = 0.262
    assert evaluate("saffman-mei", re=100, beta=0.25)["C_ls"] == pytest.approx(0.262, rel=HAND)
    # The paper's exp(+Re/10) typo would make C_ls grow with Re: it must fall.
    assert evaluate("saffman-mei", re=30, beta=0.1)["C_ls"] < evaluate("saffman-mei", re=3, beta=0.1)["C_ls"]
    # Equivalent lift coefficient: (12.92/pi) sqrt(2 beta/Re) C_ls
    out = evaluate("saffman-mei", re=10, beta=0.25)
    assert out["C_L_equivalent"] == pytest.approx(12.92 / math.pi * math.sqrt(0.05) * 0.472622, rel=HAND)


def test_loth_shear_lift():
    # Re_p -> 0: J* -> 1 and C_L -> (12.92/pi) eps_s, Saffman's limit.
    re, w = 1e-4, 0.1
    eps = math.sqrt(w / re)
    assert evaluate("loth", re=re, omega_star=w)["C_L_shear"] == pytest.approx(12.92 / math.pi * eps, rel=1e-3)
    # Re_p = 100, omega* = 0.2: -(0.2)^(1/3) [0.0525 + 0.0575 tanh(5 log10(100/120))]
    #   = -0.5848035 * (0.0525 + 0.0575*tanh(-0.3959062)) = -0.5848035 * (0.0525 - 0.0575*0.3764407) = -0.0180439
    assert evaluate("loth", re=100, omega_star=0.2)["C_L_shear"] == pytest.approx(-0.0180439, rel=HAND)
    # Sign: positive (towards the faster fluid) when the shear is strong against
    # the slip (Re_p = 1, omega* = 0.2: eps_s = 0.447, J* = 0.245, C_L = +0.45);
    # McLaughlin's J* turns slightly negative for eps_s below ~0.2 (Re_p = 10,
    # omega* = 0.2: eps_s = 0.141, C_L = -0.0015); negative above Re_p ~ 59.
    assert evaluate("loth", re=1, omega_star=0.2)["C_L_shear"] == pytest.approx(0.45, abs=0.01)
    assert -0.005 < evaluate("loth", re=10, omega_star=0.2)["C_L_shear"] < 0
    assert evaluate("loth", re=200, omega_star=0.2)["C_L_shear"] < 0
    # The two branches nearly meet at Re_p = 50: both within 0.005 of each
    # other (the shear lift is ~0.1-1 at low Re).
    for w in (0.05, 0.2, 0.5):
        below = evaluate("loth", re=50.0, omega_star=w)["C_L_shear"]
        above = evaluate("loth", re=50.0 + 1e-9, omega_star=w)["C_L_shear"]
        assert abs(below - above) < 0.005
    # No shear, no shear lift.
    assert evaluate("loth", re=10, omega_star=0.0)["C_L_shear"] == 0.0


def test_loth_spin_lift():
    # Re_p -> 0: C_L = Omega* (Rubinow-Keller).
    assert evaluate("loth", re=0.0, spin_star=0.7)["C_L_spin"] == pytest.approx(0.7, rel=1e-12)
    # Re_p = 100, Omega* = 2: 2 (1 - 0.825 tanh(1.8)) = 2 (1 - 0.825*0.9468060) = 0.4377701
    assert evaluate("loth", re=100, spin_star=2.0)["C_L_spin"] == pytest.approx(0.4377701, rel=HAND)
    assert evaluate("loth", re=100, spin_star=0.0)["C_L_spin"] == 0.0


def test_magnus():
    # Re_p = 100, Re_r = 50: exp(-0.05684 * 50^0.4 * 100^0.3) = exp(-0.05684*4.781762*3.981072)
    #   = exp(-1.082048) = 0.338900; C_lm = 0.45 + 0.05*0.338900 = 0.466945
    assert evaluate("magnus", re=100, re_r=50)["C_lm"] == pytest.approx(0.466945, rel=HAND)
    # Low Re: C_lm -> Re_r/Re_p, so F -> (pi/8) rho d^3 (Omega_rel x u_r) (Rubinow-Keller).
    assert evaluate("magnus", re=1e-4, re_r=2e-4)["C_lm"] == pytest.approx(2.0, rel=1e-3)


def test_rotational_drag():
    # Re_r = 1: 64 pi = 201.0619; Re_r = 100: 12.9/10 + 128.4/100 = 2.574
    assert evaluate("torque", re_r=1.0)["C_R"] == pytest.approx(201.0619, rel=HAND)
    assert evaluate("torque", re_r=100.0)["C_R"] == pytest.approx(2.574, rel=HAND)
    # Stokes limit: (rho/2)(d/2)^5 C_R Omega^2 = pi mu d^3 Omega for a 2 mm bead in water.
    rho, mu, d = 998.2, 1.0e-3, 2e-3
    omega = 0.01 * (mu / rho) / d**2  # Re_r = 0.01
    torque = rho / 2 * (d / 2) ** 5 * evaluate("torque", re_r=0.01)["C_R"] * omega**2
    assert torque == pytest.approx(math.pi * mu * d**3 * omega, rel=1e-9)


def test_crowe():
    # Re_p = 100: f_p = 1 + 0.15 * 100^0.687 = 1 + 0.15*23.65919 = 4.548879;
    # C'_eps3 = 1.92*0.085 * 100^1.416 = 0.1632 * 679.2036 = 110.8460
    out = evaluate("crowe", re=100)
    assert out["f_p"] == pytest.approx(4.548879, rel=HAND)
    assert out["C_eps3"] == pytest.approx(110.8460, rel=HAND)
    assert evaluate("crowe", re=0.0) == {"f_p": 1.0, "C_eps3": 0.0}


def test_bad_model_inputs():
    with pytest.raises(ModelInputError, match="unknown model"):
        evaluate("stokes", re=1)
    with pytest.raises(ModelInputError, match="does not apply"):
        evaluate("difelice", beta=0.1)
    with pytest.raises(ModelInputError, match="must be a number >= 0"):
        evaluate("difelice", re=-1)


def test_models_cli(tmp_path, capsys):
    import json

    from pycase import cli

    assert cli.main(["models", "eval", "torque", "--re-r", "1"]) == 0
    assert json.loads(capsys.readouterr().out)["C_R"] == pytest.approx(64 * math.pi, rel=1e-12)
    assert cli.main(["models", "eval", "difelice", "--beta", "1"]) == 2
    assert "does not apply to difelice" in capsys.readouterr().err
    png = tmp_path / "lift.png"
    assert cli.main(["models", "plot", "--out", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000
