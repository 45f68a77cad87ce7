"""The single-phase references (pycase.validation) against published numbers
and hand calculations."""
import math

import numpy as np
import pytest

from pycase import validation
from pycase.config import make_config


@pytest.mark.parametrize("re, f", [(1e4, 0.03089), (1e5, 0.01799), (1e6, 0.01165)])
def test_colebrook_smooth_pipe(re, f):
    # Smooth-pipe values of the Moody chart (Colebrook's equation solved to 4
    # figures, e.g. White, Fluid Mechanics, Eq. 6.48): 0.1 %
    assert validation.colebrook_friction_factor(re) == pytest.approx(f, rel=1e-3)


def test_colebrook_refuses_laminar_flow():
    with pytest.raises(ValueError, match="turbulent"):
        validation.colebrook_friction_factor(2000)


def test_log_law_and_nikuradse():
    assert validation.log_law(100.0) == pytest.approx(math.log(100) / 0.41 + 5.2)
    assert validation.nikuradse(1.1e5) == pytest.approx((7.0, 0.817))
    n, ratio = validation.nikuradse(5e4)  # between the table's 2.3e4 and 1.1e5
    assert 6.6 < n < 7.0 and 0.807 < ratio < 0.817


def test_friction_from_a_summary():
    """A static drop of water column + f rho U^2 dz/(2D) with f = 0.02 gives
    f back, the wall shear tau_w = gradient D/4 and u_tau = sqrt(tau_w/rho)."""
    cfg = make_config("quick", cv=0.0, uf=3.0)
    dz, column = 0.5, cfg.rho_f * 9.81 * 0.5
    gradient = 0.02 * cfg.rho_f * 9.0 / (2 * cfg.mesh.diameter)
    summary = {"pressure": {"z_low_m": 1.7, "z_high_m": 2.2, "dp_Pa": column + gradient * dz, "dp_Pa_stderr": 10.0,
                            "water_column_Pa": column}}
    fr = validation.friction(summary, cfg)
    assert fr["f"] == pytest.approx(0.02, rel=1e-9)
    assert fr["frictional_gradient_Pa_m"] == pytest.approx(gradient, rel=1e-9)
    assert fr["frictional_gradient_Pa_m_stderr"] == pytest.approx(20.0)
    assert fr["Re"] == pytest.approx(3.0 * 0.0304 / cfg.nu_f)
    u_tau = math.sqrt(gradient * cfg.mesh.diameter / 4 / cfg.rho_f)
    assert fr["u_tau_m_s"] == pytest.approx(u_tau)
    f_ref = validation.colebrook_friction_factor(fr["Re"])
    assert fr["error_vs_colebrook"] == pytest.approx(0.02 / f_ref - 1)


def test_log_law_deviation_is_zero_on_the_log_law():
    y_plus = np.logspace(0, 3.5, 50)
    profile = {"y_plus": y_plus, "u_plus": validation.log_law(y_plus)}
    assert validation.log_law_deviation(profile, re_tau=2000) == pytest.approx(0, abs=1e-12)
    profile["u_plus"] = profile["u_plus"] + 1.0
    assert validation.log_law_deviation(profile, re_tau=2000) == pytest.approx(1.0)
