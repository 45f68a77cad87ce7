"""The coupling-interval study: one case at CFD steps of 1e-3, 5e-4 and
2e-4 s (the paper's, the reference), the DEM step kept."""
from __future__ import annotations

from ..config import CaseConfig
from .base import PlannedRun, case_config
from .convergence import AgainstTheLast, against_study


# CFD steps of the coupling-interval study, the paper's last (the reference);
# the DEM step stays the case's (2e-5 s: 50, 25 and 10 DEM steps a CFD step,
# within the 10-100 that the paper's section 2.1 allows)
COUPLING_STUDY_STEPS = (1e-3, 5e-4, 2e-4)


def coupling_plan(preset: str, **case) -> list[PlannedRun]:
    """One case at the CFD steps of COUPLING_STUDY_STEPS, the DEM step kept."""
    base = case_config(preset, **case)
    plan = []
    for dt in COUPLING_STUDY_STEPS:
        cfg = CaseConfig.from_dict(base.to_dict())
        cfg.timing.dt_cfd = dt
        sub_steps = round(dt / cfg.timing.dt_dem)
        plan.append(PlannedRun(f"dt-{dt:g}", cfg.validate(), (), f"CFD step {dt:g} s ({sub_steps} DEM steps)"))
    return plan


AGAINST = AgainstTheLast(
    "coupling-study", "coupling", "one case at CFD steps of 1e-3, 5e-4 and 2e-4 s (the paper's), the DEM step "
    "kept: each against the paper's step", "Coupling-interval", "the paper's CFD step", coupling_plan,
    ("CFD step (s)", lambda cfg: cfg.timing.dt_cfd),
    examples="""  run-case coupling-study --preset quick --case 2 --end-time 3 --window 1 --jobs 2 --np 1
  run-case report runs/coupling-study-quick-row2-3s-w1s
""")
STUDY = against_study(AGAINST)
