"""The DEM-loop study: one case with the flat DEM loop against the round
wall and against the mesh's facets, and with OpenFOAM's loop (the facets),
the reference; all on the case's processes."""
from __future__ import annotations

from ..config import CaseConfig
from .base import PlannedRun, case_config
from .convergence import AgainstTheLast, against_study


def loop_plan(preset: str, **case) -> list[PlannedRun]:
    """One case with the flat DEM loop against each wall, and OpenFOAM's
    loop (the reference, last), all on the case's processes: the flat loop
    on the facets differs from the reference by the loop alone, on the round
    wall by the wall as well."""
    base = case_config(preset, **case)
    plan = []
    for name, loop, wall, label in (("dem-flat", "flat", "cylinder", "flat DEM loop, round wall"),
                                    ("dem-flat-mesh", "flat", "mesh", "flat DEM loop, the facets"),
                                    ("dem-openfoam", "openfoam", "cylinder", "OpenFOAM's DEM loop")):
        cfg = CaseConfig.from_dict(base.to_dict())
        cfg.dem_loop, cfg.flat_wall = loop, wall
        plan.append(PlannedRun(name, cfg.validate(), (), label))
    return plan


AGAINST = AgainstTheLast(
    "loop-study", "loop", "one case with the flat DEM loop on the round wall and on the "
    "facets, and OpenFOAM's loop: each flat run against OpenFOAM's", "DEM-loop", "OpenFOAM's DEM loop", loop_plan, dem_loop_option=False,
    examples="""  run-case loop-study --preset quick --case 1 --end-time 1 --window 0.4 --jobs 2 --np 1
  run-case report runs/loop-study-quick-row1-1s-w0.4s
""")
STUDY = against_study(AGAINST)
