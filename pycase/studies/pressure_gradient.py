"""The pressure-gradient study: one case with the paper's F_p = -V_p grad p
(Eq. 20) and with OpenFOAM's rho_f V_p DU_f/Dt, the reference, each run's
momentum balance beside."""
from __future__ import annotations

from ..config import CaseConfig
from .base import PlannedRun, case_config
from .convergence import AgainstTheLast, against_study


# The pressure-gradient study's forms (config.PRESSURE_GRADIENT_FORCES), the
# reference last: OpenFOAM's form, the one every earlier result used.
PRESSURE_GRADIENT_STUDY_FORMS = ("full", "carrier-acceleration")
PRESSURE_GRADIENT_LABELS = {"full": "F_p = -V_p grad p (paper Eq. 20)",
                            "carrier-acceleration": "rho_f V_p DU_f/Dt (OpenFOAM's)"}


def pressure_gradient_plan(preset: str, **case) -> list[PlannedRun]:
    """One case with the paper's pressure-gradient force F_p = -V_p grad p
    (Eq. 20) and with OpenFOAM's rho_f V_p DU_f/Dt (the reference, last:
    the form every earlier result used)."""
    base = case_config(preset, **case)
    plan = []
    for form in PRESSURE_GRADIENT_STUDY_FORMS:
        cfg = CaseConfig.from_dict(base.to_dict())
        cfg.pressure_gradient = form
        plan.append(PlannedRun(f"pg-{form}", cfg.validate(), (), PRESSURE_GRADIENT_LABELS[form]))
    return plan


AGAINST = AgainstTheLast(
    "pressure-gradient-study", "pressure-gradient", "one case with the paper's F_p = -V_p grad p and with "
    "OpenFOAM's rho_f V_p DU_f/Dt: the paper's against OpenFOAM's, with each run's momentum balance",
    "Pressure-gradient", "OpenFOAM's pressure-gradient force, the form of every earlier run", pressure_gradient_plan,
    examples="""  run-case pressure-gradient-study --preset quick --case 1 --end-time 3 --window 1 --jobs 2 --dem-loop flat
  run-case report runs/pressure-gradient-study-quick-row1-3s-w1s
""")
STUDY = against_study(AGAINST)
