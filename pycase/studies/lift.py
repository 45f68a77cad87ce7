"""The lift study (paper Fig. 2): one case, ceramic spheres of 2.32 mm
unless given, with lift off, Saffman-Mei + Magnus, and Loth with each slip
reading (docs/models.md, Readings of the lift)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import plots
from ..config import make_config
from ..verdicts import (finished_runs, greater, is_water_run, labelled, window_problems, profile_q, profiles_of,
                        summary_of, without_results)
from .base import PAPER_CONCLUSIONS, PlannedRun, RunResult, Study, Verdicts, case_of, case_options, finished, \
    run_plan, timing_options, water_run, write_study_record, write_summary


# Ceramic spheres of the lift validation (paper Fig. 2; docs/models.md, The case)
LIFT_STUDY_DP = 2.32e-3
# The lift study's sets (docs/models.md, Readings of the lift): run name,
# lift model, the slip it is fed, label.  Loth runs with both slip readings:
# the lift map puts the sign of its net lift on that reading.
LIFT_STUDY_SETS = (
    ("lift-none", "none", "instantaneous", "lift off"),
    ("lift-saffman-magnus", "saffman-magnus", "instantaneous", "Saffman-Mei + Magnus"),
    ("lift-loth", "loth", "instantaneous", "Loth, instantaneous slip"),
    ("lift-loth-mean-slip", "loth", "mean", "Loth, mean slip"),
)


def lift_plan(preset: str, n_procs: int | None = None, end_time: float | None = None,
              window: float | None = None, **case) -> list[PlannedRun]:
    """One case with each lift set of LIFT_STUDY_SETS: ceramic spheres of
    d = 2.32 mm at the preset's C_v and U_f unless the case (a Table 2 row or
    C_v/U_f/d) says otherwise; and water alone at its U_f, which u_RMS is
    set against."""
    if case.get("table2_row") is None and case.get("dp") is None:
        case = dict(case, dp=LIFT_STUDY_DP)
    plan = [PlannedRun(name, make_config(preset, n_procs=n_procs, end_time=end_time, window=window,
                                         lift=lift, lift_slip=slip, **case), (), label)
            for name, lift, slip, label in LIFT_STUDY_SETS]
    cfg = plan[0].cfg
    return plan + [water_run(preset, cfg.uf, cfg.dp, n_procs=n_procs, end_time=end_time, window=window,
                             dem_loop=case.get("dem_loop"))]


def lift_study(preset: str, folder: Path, jobs: int = 1, n_procs: int | None = None, quiet: bool = False,
               log=print, end_time: float | None = None, window: float | None = None,
               **case) -> tuple[list[RunResult], list[Path]]:
    """One case (2.32 mm ceramic spheres unless given) with each lift set of
    LIFT_STUDY_SETS: summary.csv, study.json and figures."""
    plan = lift_plan(preset, n_procs, end_time, window, **case)
    results = run_plan(plan, folder, jobs, quiet, log)
    paths = [write_summary(folder, results, by_row=False), write_study_record(folder, "lift", preset, plan)]
    return results, paths + lift_figures(folder, preset, results)


def lift_figures(folder: Path, preset: str, results: list[RunResult]) -> list[Path]:
    runs = [r for r in results if r.ok]
    if not runs:
        return []
    cfg = next((r.run.cfg for r in runs if r.run.cfg.cv > 0), runs[0].run.cfg)  # a run with beads names the case
    title = f"Lift models, d {cfg.dp * 1e3:g} mm, C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s (preset {preset})"
    return plots.compare_runs(Path(folder) / "figures", "lift-study", title, [(r.run.label, r.directory) for r in runs])


# The lift study's run names (studies.LIFT_STUDY_SETS); Loth's mean-slip run
# is judged where it ran (folders from before it was planned have none)
LOTH_RUNS = {"lift-loth": "Loth (instantaneous slip)", "lift-loth-mean-slip": "Loth (mean slip)"}


def lift_checks(folder: Path) -> list[tuple[str, str, str]]:
    """docs/models.md, What the paper concludes, item 1, for each Loth reading."""
    lines = finished_runs(folder)
    if not {"lift-none", "lift-saffman-magnus", "lift-loth"} <= set(lines):
        return [("lift comparison", without_results(folder, ["lift-none", "lift-saffman-magnus", "lift-loth"]),
                 "inconclusive")]
    prof = {name: profiles_of(folder / name) for name in lines}
    problems = window_problems({f"run {name}": summary_of(folder / name) for name in lines
                               if not is_water_run(name)})
    if problems:
        return [("lift comparison", problems, "inconclusive")]

    def centre(name):
        return profile_q(prof[name], "alpha_p", 0)

    def wall(name):
        return profile_q(prof[name], "alpha_p", -1)

    def highest_other(name):
        # the ring, other than the centre's, of the largest alpha_p: a centre peak
        # lies above it.  Not the wall ring alone: a bead's centre cannot come
        # within d/2 of the wall, so that ring holds few and lies below the centre
        # with no lift at all (quick, 2.32 mm, lift off: centre/wall 3.95 +- 0.59)
        i = 1 + int(np.nanargmax(prof[name]["alpha_p"][1:]))
        return profile_q(prof[name], "alpha_p", i), float(prof[name]["r_over_R"][i])

    checks = []
    for name, loth in LOTH_RUNS.items():
        if name not in lines:
            continue
        other, at = highest_other(name)
        checks += [
            (f"{loth}: solids fraction peaks at the centre (centre ring above every other ring)",
             labelled(("centre", centre(name)), (f"highest other ring (r/R {at:.2f})", other)), greater(centre(name), other)),
            (f"{loth} gives a more central peak than Saffman + Magnus (centre ring)",
             labelled(("Loth", centre(name)), ("Saffman-Magnus", centre("lift-saffman-magnus"))),
             greater(centre(name), centre("lift-saffman-magnus"))),
            (f"Without lift the centre peak is missing (centre lower than with {loth})",
             labelled(("none", centre("lift-none")), ("Loth", centre(name))), greater(centre(name), centre("lift-none"))),
            (f"Without lift the wall value is too high (higher than with {loth})",
             labelled(("none", wall("lift-none")), ("Loth", wall(name))), greater(wall("lift-none"), wall(name))),
        ]
    return checks


def _add_options(parser) -> None:
    timing_options(parser)
    case_options(parser)


def _run(args, folder: Path) -> int:
    return finished(*lift_study(args.preset, folder, jobs=args.jobs, n_procs=args.n_procs, end_time=args.end_time,
                                window=args.window, dem_loop=args.dem_loop, **case_of(args)))


STUDY = Study(
    "lift-study", "lift", "one case (ceramic spheres d = 2.32 mm unless given) with lift off, "
                          "Saffman-Mei + Magnus, and Loth with each slip reading",
    """  run-case lift-study --preset quick                    the 2.32 mm validation bead
  run-case lift-study --preset quick --case 2           Table 2 row 2's beads
  run-case report runs/lift-study-quick-row2
""", _add_options, _run, lambda folder, record, results: lift_figures(folder, record["preset"], results),
    verdicts=Verdicts("Lift study", PAPER_CONCLUSIONS, ("conclusion", "these results", "verdict"), lift_checks,
                      shapes=True))
