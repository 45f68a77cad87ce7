"""The paper's Table 2 matrix: nine rows as seven runs (rows 2, 6 and 9 are
one case), summary.csv and one figure set per group of rows (paper Figs.
4-14)."""
from __future__ import annotations

from pathlib import Path

from .. import plots
from ..config import TABLE2, ConfigError, make_config
from .base import PlannedRun, RunResult, Study, as_found, finished, rows_of, run_plan, timing_options, \
    write_study_record, write_summary


# The Table 2 groups: which rows vary which parameter (paper Figs. 4-14)
TABLE2_GROUPS = {
    "cv": ((1, 2, 3), "inlet solids fraction C_v (%)", lambda cfg: cfg.cv * 100),
    "uf": ((4, 5, 6), "inlet water velocity U_f (m/s)", lambda cfg: cfg.uf),
    "dp": ((7, 8, 9), "particle diameter d (mm)", lambda cfg: cfg.dp * 1e3),
}


def table2_plan(preset: str, n_procs: int | None = None, end_time: float | None = None,
                window: float | None = None, dem_loop: str | None = None) -> list[PlannedRun]:
    """The nine rows of Table 2 as seven runs: rows with the same C_v, U_f and
    d (2, 6 and 9) are one run.  end_time and window (the averaging window's
    length, ending at the end time) and the DEM loop override the preset's."""
    plan: dict[tuple, PlannedRun] = {}
    for row, (cv, uf, dp) in sorted(TABLE2.items()):
        key = (cv, uf, dp)
        if key in plan:
            plan[key].rows += (row,)
            continue
        cfg = make_config(preset, table2_row=row, n_procs=n_procs, end_time=end_time, window=window,
                          dem_loop=dem_loop)
        plan[key] = PlannedRun(f"row{row}", cfg, (row,),
                               f"C_v {cv * 100:g} %, U_f {uf:g} m/s, d {dp * 1e3:g} mm")
    return list(plan.values())


def table2(preset: str, folder: Path, jobs: int = 1, n_procs: int | None = None, quiet: bool = False,
           log=print, end_time: float | None = None, window: float | None = None,
           rows: list[int] | None = None, dem_loop: str | None = None) -> tuple[list[RunResult], list[Path]]:
    """Run (or resume) the Table 2 matrix, or only the runs of `rows` (a run
    shared by rows 2, 6 and 9 counts for each); write summary.csv and the
    figure sets of the whole folder (runs finished before included).  Returns
    the results of the runs asked for."""
    for row in rows or ():
        if row not in TABLE2:
            raise ConfigError("rows", row, "no such Table 2 row", f"{min(TABLE2)}-{max(TABLE2)}")
    plan = table2_plan(preset, n_procs, end_time, window, dem_loop)
    chosen = [run for run in plan if rows is None or set(run.rows) & set(rows)]
    results = run_plan(chosen, folder, jobs, quiet, log)
    asked = {res.run.name for res in results}
    everything = results + [as_found(run, folder) for run in plan if run.name not in asked]
    paths = [write_summary(folder, everything, by_row=True), write_study_record(folder, "table2", preset, plan)]
    return results, paths + table2_figures(folder, preset, everything)


def table2_figures(folder: Path, preset: str, results: list[RunResult]) -> list[Path]:
    """One figure set per group of TABLE2_GROUPS, of its finished runs."""
    paths = []
    by_row = {row: res for res in results for row in res.run.rows}
    for group, (rows, xlabel, value) in TABLE2_GROUPS.items():
        runs = [by_row[row] for row in rows if row in by_row and by_row[row].ok]
        if runs:
            title = f"Table 2 rows {', '.join(map(str, rows))} (preset {preset}): {xlabel}"
            paths += plots.compare_runs(Path(folder) / "figures", f"table2-{group}", title,
                                        [(r.run.label, r.directory) for r in runs],
                                        parameter=(xlabel, [value(r.run.cfg) for r in runs]))
    return paths


def _add_options(parser) -> None:
    timing_options(parser)
    parser.add_argument("--rows", metavar="N,N,...",
                        help="only these Table 2 rows (e.g. 4,5,6: the U_f group); the summary and figures "
                             "still cover every run finished in the folder")


def _run(args, folder: Path) -> int:
    return finished(*table2(args.preset, folder, jobs=args.jobs, n_procs=args.n_procs, end_time=args.end_time,
                            window=args.window, rows=rows_of(args.rows), dem_loop=args.dem_loop))


STUDY = Study(
    "table2", "table2", "the paper's Table 2 matrix: nine rows as seven runs, then summary.csv and figures",
    """  run-case table2 --preset quick --np 2                 the nine rows as seven runs
  run-case table2 --preset quick --rows 4,5,6 --end-time 3 --window 1
  run-case report runs/table2-quick
""", _add_options, _run, lambda folder, record, results: table2_figures(folder, record["preset"], results))
