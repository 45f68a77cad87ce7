"""The fluid-solver study: one case with the water's PIMPLE step made
cheaper, each way alone and two together, against the case's settings (the
reference, last): no momentum predictor, the last pressure corrector solved
to a relative tolerance of 0.01, the correctors before it to 0.1, and two
correctors a step instead of three.  The
first two were measured per step on the paper mesh (docs/performance.md);
the third is where a real run's pressure solve goes (the particles' moving
volume starts every corrector at an initial residual of about 0.5, water
alone's at 1e-5).  This study measures what they do to a whole run's
results, and what they save on it."""
from __future__ import annotations

from ..config import CaseConfig
from .base import PlannedRun, case_config
from .convergence import AgainstTheLast, against_study


# The cheaper final pressure solve: to 1 % of its initial residual (about
# 4e-5 on the paper mesh) instead of the absolute 1e-5
LEAN_P_FINAL_REL_TOL = 0.01
# The cheaper correctors before the last: to 10 % of their initial residual
# instead of 1 % (the last one still solves to its own tolerance)
LEAN_P_REL_TOL = 0.1
# name, the config.FluidSolver fields it changes, label; the case's own
# settings (the reference) last.  The order is that of the study's first
# runs, so a folder made before a variant was added resumes with it.
FLUID_SOLVER_VARIANTS = (
    ("fluid-no-predictor", {"momentum_predictor": False}, "no momentum predictor"),
    ("fluid-p-final-0.01", {"p_final_rel_tol": LEAN_P_FINAL_REL_TOL},
     f"final pressure solve to relTol {LEAN_P_FINAL_REL_TOL:g}"),
    ("fluid-both", {"momentum_predictor": False, "p_final_rel_tol": LEAN_P_FINAL_REL_TOL},
     f"both (no predictor, relTol {LEAN_P_FINAL_REL_TOL:g})"),
    ("fluid-p-0.1", {"p_rel_tol": LEAN_P_REL_TOL},
     f"pressure correctors before the last to relTol {LEAN_P_REL_TOL:g}"),
    ("fluid-2-correctors", {"n_correctors": 2}, "two pressure correctors a step instead of three"),
    ("fluid-case", {}, "the case's settings"),
)


def fluid_solver_plan(preset: str, **case) -> list[PlannedRun]:
    """One case with each of FLUID_SOLVER_VARIANTS, the case's settings last."""
    base = case_config(preset, **case)
    plan = []
    for name, changes, label in FLUID_SOLVER_VARIANTS:
        cfg = CaseConfig.from_dict(base.to_dict())
        for field, value in changes.items():
            setattr(cfg.fluid_solver, field, value)
        plan.append(PlannedRun(name, cfg.validate(), (), label))
    return plan


AGAINST = AgainstTheLast(
    "fluid-solver-study", "fluid-solver", "one case without the momentum predictor, with the final pressure "
    "solve to relTol 0.01, with both, with the correctors before it to relTol 0.1, and with two correctors: each "
    "against the case's settings, with each run's momentum balance and solver time", "Fluid-solver", "the case's fluid-solver settings", fluid_solver_plan,
    examples="""  run-case fluid-solver-study --preset quick --case 1 --end-time 1 --window 0.4 --jobs 2 --np 1
  run-case report runs/fluid-solver-study-quick-row1-1s-w0.4s
""")
STUDY = against_study(AGAINST)
