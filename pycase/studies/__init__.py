"""Sets of runs: one module per study, each registering its command
(`STUDY`, a base.Study: its options, what it runs, its figures).  STUDIES
lists them in the order the CLI shows them; the CLI builds a subcommand of
each, `run-case figures` redraws through it, and the report reads the
AgainstTheLast studies' headings from AGAINST_THE_LAST.

A new study is a module here and one entry in STUDIES (docs/contributing.md).
"""
from __future__ import annotations

import json
from pathlib import Path

from .. import runner  # studies.runner: what the tests replace a solver run in
from ..casegen import read_config
from ..config import ConfigError
from ..post import results as post_results  # the module whose window_results tests replace
from . import (convergence, coupling, fluid_solver, lift, loop, mesh, modulation, pressure_gradient, single_phase, table2,
               time_study)


# The study modules, in the order of run-case --help (before the names below
# re-export their functions, some of which share a module's name)
_STUDY_MODULES = (table2, lift, modulation, single_phase, mesh, time_study, coupling, loop, pressure_gradient,
                  fluid_solver)
from .base import (PlannedRun, RunResult, Study, recorded_options, recording_options, rows_union, run_plan,
                   summary_rows, write_csv, write_study_record, write_summary)
from .convergence import (COLLISION_RATES, MOMENTUM_COLUMNS, P_SIGMAS, PAPER_DIFFERENCE, PROFILES,
                          SIGMAS, AgainstTheLast, convergence_verdict, relative_differences)
from .coupling import COUPLING_STUDY_STEPS, coupling_plan
from .fluid_solver import FLUID_SOLVER_VARIANTS, fluid_solver_plan
from .lift import LIFT_STUDY_DP, LIFT_STUDY_SETS, lift_plan, lift_study
from .loop import loop_plan
from .mesh import MESH_STUDY, mesh_plan
from .modulation import MODULATION_STUDY_SETS, WATER_RUN, modulation_plan, modulation_study
from .pressure_gradient import pressure_gradient_plan
from .single_phase import SINGLE_PHASE_END_TIME, single_phase, single_phase_plan
from .table2 import TABLE2_GROUPS, table2, table2_plan
from .time_study import TIME_STUDY_FACTORS, time_study


# What the package offers: the registry, each study's entry points and plans
__all__ = [
    "AGAINST_THE_LAST", "AgainstTheLast", "COLLISION_RATES", "COUPLING_STUDY_STEPS", "FLUID_SOLVER_VARIANTS", "LIFT_STUDY_DP",
    "LIFT_STUDY_SETS", "MESH_STUDY", "MODULATION_STUDY_SETS", "MOMENTUM_COLUMNS", "PAPER_DIFFERENCE",
    "PROFILES", "P_SIGMAS", "PlannedRun", "RunResult", "SIGMAS", "SINGLE_PHASE_END_TIME", "STUDIES", "Study",
    "TABLE2_GROUPS", "TIME_STUDY_FACTORS", "WATER_RUN", "against_the_last", "convergence_verdict",
    "coupling_plan", "fluid_solver_plan", "lift_plan", "lift_study", "loop_plan", "mesh_plan", "modulation_plan",
    "modulation_study", "post_results", "pressure_gradient_plan", "recorded_options", "recording_options",
    "relative_differences", "rows_union", "run_plan", "runner", "single_phase", "single_phase_plan", "study_figures",
    "summary_rows", "table2", "table2_plan", "time_study", "write_csv", "write_study_record", "write_summary"
]


# Every study command
STUDIES: dict[str, Study] = {module.STUDY.command: module.STUDY for module in _STUDY_MODULES}
# The studies that set each run against the last (the report's headings)
AGAINST_THE_LAST: dict[str, AgainstTheLast] = {module.AGAINST.command: module.AGAINST for module in _STUDY_MODULES
                                               if hasattr(module, "AGAINST")}


def against_the_last(command: str, preset: str, folder: Path, jobs: int = 1, n_procs: int | None = None,
                     quiet: bool = False, log=print, **case) -> tuple[list[dict], list[Path]]:
    """Run the study AGAINST_THE_LAST[command] on one case (convergence.against_the_last)."""
    return convergence.against_the_last(AGAINST_THE_LAST[command], preset, folder, jobs, n_procs, quiet, log,
                                        **case)


def study_figures(folder: Path) -> list[Path]:
    """Draw a study folder's figures again from its runs' result files
    (results/profiles.csv, collisions.csv, summary.json and case.json: what
    `run-case publish` keeps), as the study drew them: `run-case figures`.
    The study and its runs' labels and rows come from study.json."""
    folder = Path(folder)
    path = folder / "study.json"
    if not path.exists():
        raise ConfigError("folder", str(folder), "no study.json: not a study folder, or one written before "
                          "studies recorded themselves", "a folder made by a run-case study command")
    record = json.loads(path.read_text())
    results = []
    for run in record["runs"]:
        out = folder / run["name"]
        if (out / "results" / "summary.json").exists() and (out / "case.json").exists():
            planned = PlannedRun(run["name"], read_config(out), tuple(run.get("rows", ())), run.get("label", ""))
            results.append(RunResult(planned, out, "done"))
    study = next((s for s in STUDIES.values() if s.kind == record["study"]), None)
    if study is None or study.figures is None:
        redrawn = ", ".join(s.command for s in STUDIES.values() if s.figures is not None)
        raise ConfigError("folder", str(folder), f"the {record['study']} study's figures are drawn by the study itself",
                          f"a folder of {redrawn}")
    return study.figures(folder, record, results)
