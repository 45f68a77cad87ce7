"""DEM time-step checks, made before a run is written (docs/models.md, Contacts).

The DEM step must resolve the contacts: at most 40 % of the Rayleigh step
(paper Eq. 25) and at least 6 steps per Hertz contact at the expected impact
speed.  Past the hard limits (the Rayleigh step itself, 3 steps per contact)
the explicit contact integration loses energy conservation and stability, so
the run is refused; between the soft and hard limits it runs with a warning.

The expected impact speed is the conveying velocity U_f: particles enter at
U_f and can meet the wall or a slower particle at up to about that speed, so
it bounds the shortest contact.  The contact law itself is in C++
(openfoam/src/pipeCfdDem/contact/hertzMindlinLaw.H); these are its time
scales only.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .formulas import sphere_volume

RAYLEIGH_SOFT, RAYLEIGH_HARD = 0.40, 1.0  # DEM step / Rayleigh step
STEPS_SOFT, STEPS_HARD = 6.0, 3.0  # DEM steps per contact


def rayleigh_time_step(radius: float, rho: float, youngs_modulus: float, poissons_ratio: float) -> float:
    """Paper Eq. 25: pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu))."""
    shear_modulus = youngs_modulus / (2.0 * (1.0 + poissons_ratio))
    return math.pi * radius * math.sqrt(rho / shear_modulus) / (0.1631 * poissons_ratio + 0.8766)


def effective_modulus(e_i: float, nu_i: float, e_j: float, nu_j: float) -> float:
    """1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j."""
    return 1.0 / ((1.0 - nu_i**2) / e_i + (1.0 - nu_j**2) / e_j)


def hertz_contact_time(m_star: float, r_star: float, e_star: float, speed: float) -> float:
    """Hertz's elastic contact duration T_h = 2.87 (m*^2 / (R* E*^2 v))^(1/5)."""
    return 2.87 * (m_star**2 / (r_star * e_star**2 * speed)) ** 0.2


@dataclass(frozen=True)
class TimeStepCheck:
    dt_dem: float
    rayleigh: float
    contact_pp: float  # s, particle-particle contact at the impact speed
    contact_pw: float  # s, particle-wall
    impact_speed: float

    @property
    def rayleigh_fraction(self) -> float:
        return self.dt_dem / self.rayleigh

    @property
    def steps_per_contact(self) -> float:
        return min(self.contact_pp, self.contact_pw) / self.dt_dem

    def problems(self, soft: bool) -> list[str]:
        """What exceeds the soft (warning) or the hard (refusal) limits."""
        frac_limit, steps_limit = (RAYLEIGH_SOFT, STEPS_SOFT) if soft else (RAYLEIGH_HARD, STEPS_HARD)
        out = []
        if self.rayleigh_fraction > frac_limit:
            out.append(f"the DEM step {self.dt_dem:g} s is {self.rayleigh_fraction:.0%} of the Rayleigh step "
                       f"{self.rayleigh:.3g} s (limit {frac_limit:.0%})")
        if self.steps_per_contact < steps_limit:
            out.append(f"a contact at {self.impact_speed:g} m/s lasts {self.steps_per_contact:.1f} DEM steps "
                       f"(T_h {min(self.contact_pp, self.contact_pw):.3g} s; at least {steps_limit:g} needed)")
        return out


def check_time_step(dt_dem: float, dp: float, rho_p: float, youngs_modulus: float, poissons_ratio: float,
                    wall_youngs_modulus: float, wall_poissons_ratio: float, impact_speed: float) -> TimeStepCheck:
    radius = dp / 2.0
    mass = rho_p * sphere_volume(dp)
    e_pp = effective_modulus(youngs_modulus, poissons_ratio, youngs_modulus, poissons_ratio)
    e_pw = effective_modulus(youngs_modulus, poissons_ratio, wall_youngs_modulus, wall_poissons_ratio)
    return TimeStepCheck(
        dt_dem=dt_dem,
        rayleigh=rayleigh_time_step(radius, rho_p, youngs_modulus, poissons_ratio),
        contact_pp=hertz_contact_time(mass / 2.0, radius / 2.0, e_pp, impact_speed),
        contact_pw=hertz_contact_time(mass, radius, e_pw, impact_speed),
        impact_speed=impact_speed,
    )
