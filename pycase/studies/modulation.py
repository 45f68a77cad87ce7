"""The turbulence-modulation study: Crowe's sources off, on with each Re_p
reading (docs/models.md, Turbulence modulation), and water alone at the
same U_f, for one case or for each of several Table 2 rows."""
from __future__ import annotations

from pathlib import Path

from .. import plots
from ..config import TABLE2, ConfigError, make_config
from .base import PlannedRun, RunResult, Study, case_of, case_options, finished, rows_of, run_plan, \
    timing_options, write_study_record, write_summary


# alone at the same U_f is planned beside them
MODULATION_STUDY_SETS = (
    ("modulation-off", False, "instantaneous", "modulation off"),
    ("modulation-on", True, "instantaneous", "modulation on, instantaneous slip"),
    ("modulation-on-mean-slip", True, "mean", "modulation on, mean slip"),
)
WATER_RUN = "water"


def modulation_plan(preset: str, n_procs: int | None = None, end_time: float | None = None,
                    window: float | None = None, rows: list[int] | None = None,
                    dem_loop: str | None = None, **case) -> list[PlannedRun]:
    """Crowe's turbulence modulation off, on with each Re_p reading
    (MODULATION_STUDY_SETS), and water alone at the same U_f: for one case (a
    Table 2 row or C_v/U_f/d; the preset's unless given), or for each of
    `rows` (their runs named rowN-..., and one water run per U_f)."""
    cases = [(f"row{row}-", f"row {row}, ", dict(table2_row=row)) for row in rows] if rows else [("", "", case)]
    plan, speeds = [], {}
    for prefix, label_prefix, one in cases:
        for name, on, slip, label in MODULATION_STUDY_SETS:
            cfg = make_config(preset, n_procs=n_procs, end_time=end_time, window=window, dem_loop=dem_loop,
                              turbulence_modulation=on, modulation_slip=slip, **one)
            plan.append(PlannedRun(prefix + name, cfg, (one["table2_row"],) if rows else (), label_prefix + label))
        speeds.setdefault(cfg.uf, cfg.dp)
    for uf, dp in speeds.items():
        name = WATER_RUN if len(speeds) == 1 else f"{WATER_RUN}-uf{uf:g}"
        plan.append(PlannedRun(name, make_config(preset, n_procs=n_procs, end_time=end_time, window=window,
                                                 dem_loop=dem_loop, cv=0.0, uf=uf, dp=dp), (),
                               f"water alone, U_f {uf:g} m/s"))
    return plan


def modulation_study(preset: str, folder: Path, jobs: int = 1, n_procs: int | None = None, quiet: bool = False,
                     log=print, end_time: float | None = None, window: float | None = None,
                     rows: list[int] | None = None, dem_loop: str | None = None,
                     **case) -> tuple[list[RunResult], list[Path]]:
    """Crowe's modulation off, on with each Re_p reading, and water alone, for
    one case or each Table 2 row of `rows`: summary.csv, study.json and one
    figure set per case (its three runs with the water)."""
    for row in rows or ():
        if row not in TABLE2:
            raise ConfigError("rows", row, "no such Table 2 row", f"{min(TABLE2)}-{max(TABLE2)}")
    plan = modulation_plan(preset, n_procs, end_time, window, rows, dem_loop, **case)
    results = run_plan(plan, folder, jobs, quiet, log)
    paths = [write_summary(folder, results, by_row=False),
             write_study_record(folder, "modulation", preset, plan, rows=list(rows or []))]
    return results, paths + modulation_figures(folder, preset, results, rows)


def modulation_figures(folder: Path, preset: str, results: list[RunResult], rows: list[int] | None) -> list[Path]:
    """One figure set per case: its runs with the water run at its U_f."""
    paths = []
    water = [r for r in results if r.run.name.startswith(WATER_RUN) and r.ok]
    for row in rows or [None]:
        runs = [r for r in results if r.ok and not r.run.name.startswith(WATER_RUN)
                and (row is None or r.run.rows == (row,))]
        if not runs:
            continue
        cfg = runs[0].run.cfg
        same_speed = [w for w in water if w.run.cfg.uf == cfg.uf]
        title = (f"Turbulence modulation: C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s, "
                 f"d {cfg.dp * 1e3:g} mm (preset {preset})")
        paths += plots.compare_runs(Path(folder) / "figures", "modulation-study" + (f"-row{row}" if row else ""),
                                    title, [(r.run.label, r.directory) for r in runs + same_speed])
    return paths


def _add_options(parser) -> None:
    timing_options(parser)
    case_options(parser)
    parser.add_argument("--rows", metavar="N,N,...",
                        help="each of these Table 2 rows (e.g. 1,2,3: u_RMS against C_v for each reading), "
                             "instead of one case")


def _run(args, folder: Path) -> int:
    rows = rows_of(args.rows)
    if rows and any(v is not None for v in (args.case, args.cv, args.uf, args.dp)):
        raise ConfigError("rows", args.rows, "Table 2 rows set C_v, U_f and d themselves",
                          "either --rows or --case/--cv/--uf/--dp")
    return finished(*modulation_study(args.preset, folder, jobs=args.jobs, n_procs=args.n_procs,
                                      end_time=args.end_time, window=args.window, rows=rows,
                                      dem_loop=args.dem_loop, **case_of(args)))


STUDY = Study(
    "modulation-study", "modulation", "one case, or Table 2 rows, with Crowe's turbulence modulation off, "
                                      "on with each slip reading, and water alone",
    """  run-case modulation-study --preset quick --case 3     one case: off, on (two slips), water
  run-case modulation-study --preset quick --rows 1,2,3 u_RMS against C_v for each reading
  run-case report runs/modulation-study-quick-rows1_2_3
""", _add_options, _run,
    lambda folder, record, results: modulation_figures(folder, record["preset"], results, record.get("rows") or None))
