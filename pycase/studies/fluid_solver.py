"""The fluid-solver study: one case with the water's PIMPLE step made
cheaper two ways, each alone and both together, against the case's settings
(the reference, last): no momentum predictor, and the last pressure
corrector solved to a relative tolerance of 0.01.  Both were measured per
step on the paper mesh (docs/performance.md); this study measures what they
do to a whole run's results, and what they save on it."""
from __future__ import annotations

from ..config import CaseConfig
from .base import PlannedRun, case_config
from .convergence import AgainstTheLast, against_study


# The cheaper final pressure solve: to 1 % of its initial residual (about
# 4e-5 on the paper mesh) instead of the absolute 1e-5
LEAN_P_FINAL_REL_TOL = 0.01
# name, momentum predictor, the final pressure solve's relTol, label; the
# case's own settings (the reference) last
FLUID_SOLVER_VARIANTS = (
    ("fluid-no-predictor", False, None, "no momentum predictor"),
    ("fluid-p-final-0.01", True, LEAN_P_FINAL_REL_TOL, f"final pressure solve to relTol {LEAN_P_FINAL_REL_TOL:g}"),
    ("fluid-both", False, LEAN_P_FINAL_REL_TOL, f"both (no predictor, relTol {LEAN_P_FINAL_REL_TOL:g})"),
    ("fluid-case", None, None, "the case's settings"),
)


def fluid_solver_plan(preset: str, **case) -> list[PlannedRun]:
    """One case with each of FLUID_SOLVER_VARIANTS (None: the case's own
    value), the case's settings last."""
    base = case_config(preset, **case)
    plan = []
    for name, predictor, rel_tol, label in FLUID_SOLVER_VARIANTS:
        cfg = CaseConfig.from_dict(base.to_dict())
        if predictor is not None:
            cfg.fluid_solver.momentum_predictor = predictor
        if rel_tol is not None:
            cfg.fluid_solver.p_final_rel_tol = rel_tol
        plan.append(PlannedRun(name, cfg.validate(), (), label))
    return plan


AGAINST = AgainstTheLast(
    "fluid-solver-study", "fluid-solver", "one case without the momentum predictor, with the final pressure "
    "solve to relTol 0.01, and with both: each against the case's settings, with each run's momentum balance "
    "and solver time", "Fluid-solver", "the case's fluid-solver settings", fluid_solver_plan,
    examples="""  run-case fluid-solver-study --preset quick --case 1 --end-time 1 --window 0.4 --jobs 2 --np 1
  run-case report runs/fluid-solver-study-quick-row1-1s-w0.4s
""")
STUDY = against_study(AGAINST)
