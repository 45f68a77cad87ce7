"""The mesh study: one case on the paper's three meshes, each against the
finest (paper: differences below 3 %)."""
from __future__ import annotations

from ..config import CaseConfig
from ..mesh import ogrid
from .base import PlannedRun, case_config
from .convergence import AgainstTheLast, against_study


# The paper's three meshes (about 6e4, 9e4 and 1.1e5 cells): the preset's
# radial and axial cell counts scaled, the core square kept.  On the paper
# mesh (8 core, 12 radial, 200 axial): 65,280, 89,600 and 112,640 cells.
MESH_STUDY = (("coarse", 10 / 12, 170 / 200), ("medium", 1.0, 1.0), ("fine", 14 / 12, 220 / 200))


def mesh_plan(preset: str, **case) -> list[PlannedRun]:
    """One case on the three meshes of MESH_STUDY."""
    base = case_config(preset, **case)
    plan = []
    for name, radial, axial in MESH_STUDY:
        cfg = CaseConfig.from_dict(base.to_dict())
        cfg.mesh.n_radial = max(2, round(base.mesh.n_radial * radial))
        cfg.mesh.n_axial = max(2, round(base.mesh.n_axial * axial))
        plan.append(PlannedRun(f"mesh-{name}", cfg.validate(), (), f"{name} mesh, {ogrid(cfg.mesh).n_cells} cells"))
    return plan


AGAINST = AgainstTheLast(
    "mesh-study", "mesh", "one case on the paper's three meshes (about 6e4, 9e4, 1.1e5 cells on paper)",
    "Mesh", "the finest mesh", mesh_plan, ("cells (–)", lambda cfg: ogrid(cfg.mesh).n_cells),
    examples="""  run-case mesh-study --preset paper --case 1 --end-time 4 --window 2 --jobs 2 --np 1
  run-case report runs/mesh-study-paper-row1-4s-w2s
""")
STUDY = against_study(AGAINST)
