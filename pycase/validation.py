"""Single-phase verification (issue 7): water alone in the pipe against the
smooth-pipe friction law and the law of the wall.

References, independent of the solver:
- Colebrook (1939), smooth pipe: 1/sqrt(f) = -2 log10(2.51 / (Re sqrt(f))),
  frictional gradient dp/dz = f rho U^2 / (2 D);
- the log law u+ = ln(y+)/kappa + B (kappa 0.41, B 5.2) for 30 < y+ < 0.2 Re_tau;
- Nikuradse's smooth-pipe profiles as power laws u/U_c = (y/R)^(1/n), with
  the measured U_bulk/U_c (Schlichting, Boundary-Layer Theory, Table 20.1):
  Re 4.0e3, 2.3e4, 1.1e5, 1.1e6 -> n 6.0, 6.6, 7.0, 8.8 and U_bulk/U_c 0.791,
  0.807, 0.817, 0.850 (interpolated in ln Re).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .mesh import ogrid
from .post.readers import plane_samples

KAPPA, B_LOG = 0.41, 5.2


def colebrook_friction_factor(re: float) -> float:
    """Darcy friction factor of a smooth pipe (Colebrook), Re > 4000."""
    if not re > 4000:
        raise ValueError(f"Colebrook needs turbulent flow, Re = {re:g} <= 4000")
    from scipy.optimize import brentq  # over a second to import: only when Colebrook is asked for

    return brentq(lambda f: 1 / math.sqrt(f) + 2 * math.log10(2.51 / (re * math.sqrt(f))), 1e-4, 0.2, xtol=1e-14)


def log_law(y_plus):
    return np.log(np.asarray(y_plus, dtype=float)) / KAPPA + B_LOG


NIKURADSE = {"Re": (4.0e3, 2.3e4, 1.1e5, 1.1e6), "n": (6.0, 6.6, 7.0, 8.8),
             "bulk_over_centre": (0.791, 0.807, 0.817, 0.850)}


def nikuradse(re: float) -> tuple[float, float]:
    """(n, U_bulk/U_c) of Nikuradse's smooth-pipe data at Re."""
    x = np.log(NIKURADSE["Re"])
    return (float(np.interp(math.log(re), x, NIKURADSE["n"])),
            float(np.interp(math.log(re), x, NIKURADSE["bulk_over_centre"])))


def pipe_flow(cfg) -> tuple[float, float]:
    """The case's pipe Reynolds number U_f D / nu_f and the scale that turns
    a Darcy friction factor into a frictional gradient, rho_f U_f^2 / (2 D)
    (Pa/m per unit f)."""
    d = cfg.mesh.diameter
    return cfg.uf * d / cfg.nu_f, 0.5 * cfg.rho_f * cfg.uf**2 / d


def colebrook_gradient(cfg) -> float:
    """Water alone's frictional pressure gradient at the case's U_f in a
    smooth pipe (Colebrook), Pa/m: f rho_f U_f^2 / (2 D)."""
    re, scale = pipe_flow(cfg)
    return colebrook_friction_factor(re) * scale


def friction(summary: dict, cfg) -> dict:
    """The run's frictional pressure gradient between the pressure planes (the
    static drop less the water column), its Darcy friction factor and
    Colebrook's, wall shear velocity, Re."""
    p = summary["pressure"]
    dz = p["z_high_m"] - p["z_low_m"]
    u = cfg.uf
    re, scale = pipe_flow(cfg)
    gradient = (p["dp_Pa"] - p["water_column_Pa"]) / dz
    gradient_err = p["dp_Pa_stderr"] / dz
    f_colebrook = colebrook_friction_factor(re)
    colebrook = f_colebrook * scale
    tau_w = gradient * cfg.mesh.diameter / 4
    u_tau = math.sqrt(tau_w / cfg.rho_f) if tau_w > 0 else math.nan
    return {"uf_m_s": u, "Re": re, "frictional_gradient_Pa_m": gradient,
            "frictional_gradient_Pa_m_stderr": gradient_err, "f": gradient / scale, "f_stderr": gradient_err / scale,
            "f_colebrook": f_colebrook, "colebrook_gradient_Pa_m": colebrook,
            "error_vs_colebrook": gradient / colebrook - 1,
            "u_tau_m_s": u_tau, "Re_tau": u_tau * cfg.mesh.diameter / 2 / cfg.nu_f}


def wall_profile(run_dir: Path, cfg, u_tau: float) -> dict:
    """The axial velocity on the profile plane at the last sampled time in
    wall units: y+ = (R - r) u_tau / nu, u+ = U_z / u_tau, for every cut face
    (the faceted wall: y from the inscribed circle's radius is within 0.5 %
    of R here), and the centre-line velocity."""

    samples = plane_samples(Path(run_dir))
    section = samples[max(samples)]
    centres = np.asarray(section.cell_centers().points)
    r = np.hypot(centres[:, 0], centres[:, 1])
    wall_r = ogrid(cfg.mesh).inscribed_radius
    y = np.maximum(wall_r - r, 1e-12)
    uz = np.asarray(section.cell_data["U.water"])[:, 2]
    order = np.argsort(y)
    return {"y_m": y[order], "y_plus": (y * u_tau / cfg.nu_f)[order], "u_plus": (uz / u_tau)[order],
            "u_centre_m_s": float(uz[np.argmin(r)]),
            # the wall cell's centre sits half its thickness from the wall
            "y_plus_first_cell": 0.5 * cfg.mesh.wall_cell * u_tau / cfg.nu_f}


def log_law_deviation(profile: dict, re_tau: float) -> float:
    """RMS of u+ - log law over the faces with 30 < y+ < 0.2 Re_tau (the log
    region), NaN if none lie there."""
    y_plus, u_plus = profile["y_plus"], profile["u_plus"]
    sel = (y_plus > 30) & (y_plus < 0.2 * re_tau)
    if not sel.any():
        return math.nan
    return float(np.sqrt(np.mean((u_plus[sel] - log_law(y_plus[sel])) ** 2)))
