"""The simulated-time study: one case run once to 1.5 x its end time and
averaged over windows ending at 1, 1.25 and 1.5 x (paper: 4, 5, 6 s), each
window against the longest."""
from __future__ import annotations

from pathlib import Path

from .. import plots
from ..config import retimed
from ..mesh import ogrid
from ..post import results as post_results  # the module: tests replace its window_results
from .base import PlannedRun, Study, case_config, case_of, case_options, results_of, run_plan, timing_options, \
    write_study_record
from .convergence import convergence_lines, print_convergence, read_convergence, write_convergence


# Simulated times of the time study, as multiples of the preset's end time
# (paper: 4, 5 and 6 s, each averaged over the 2 s before it)
TIME_STUDY_FACTORS = (1.0, 1.25, 1.5)


def time_study(preset: str, folder: Path, n_procs: int | None = None, quiet: bool = False, log=print,
               **case) -> tuple[list[dict], list[Path]]:
    """The case run once to 1.5 x the end time (the preset's, or case's
    end_time) and averaged over the window length (the preset's, or case's
    window) ending at 1, 1.25 and 1.5 x (paper: 2-4, 3-5 and
    4-6 s; a run continued to 6 s passes through the 4 and 5 s runs' states);
    each window compared with the longest (convergence.csv, figures)."""
    base = case_config(preset, n_procs=n_procs, **case)
    length = base.timing.average_end - base.timing.average_start
    ends = [base.timing.end_time * f for f in TIME_STUDY_FACTORS]
    cfg = case_config(preset, n_procs=n_procs, **dict(case, end_time=ends[-1], window=length))
    [res] = run_plan([PlannedRun("run", cfg, (), f"to {ends[-1]:g} s")], folder, 1, quiet, log)
    entries, extra, dirs = [], [], []
    for end in ends:
        name = f"window-{end:g}s"
        if res.ok:
            window = retimed(cfg, end_time=end, window=length)
            dirs.append((f"averaged {end - length:g}-{end:g} s", post_results.window_results(res.directory, window,
                                                                                 Path(folder) / name)))
            entries.append((name, "done", "", results_of(dirs[-1][1])))
        else:
            entries.append((name, res.status, res.reason, {}))
        extra.append({"n_cells": ogrid(cfg.mesh).n_cells, "end_time_s": end})
    last = entries[-1][3]
    reference = (last["summary"], last["profiles"]) if last else None
    paths = [write_convergence(folder, convergence_lines(entries, reference, extra)),
             write_study_record(folder, "time", preset, [PlannedRun(f"window-{end:g}s", cfg, (),
                                                                    f"averaged {end - length:g}-{end:g} s")
                                                         for end in ends])]
    if dirs:
        title = (f"Time study: C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s, d {cfg.dp * 1e3:g} mm (preset {preset})")
        paths += plots.compare_runs(Path(folder) / "figures", "time-study", title, dirs,
                                    parameter=("end of the averaging window (s)", ends[:len(dirs)]))
    return read_convergence(folder), paths


def _add_options(parser) -> None:
    case_options(parser)
    timing_options(parser, "the first averaging window ends at this time")


def _run(args, folder: Path) -> int:
    return print_convergence(*time_study(args.preset, folder, n_procs=args.n_procs, end_time=args.end_time,
                                         window=args.window, dem_loop=args.dem_loop, **case_of(args)))


STUDY = Study(
    "time-study", "time", "one case averaged over windows ending at 1, 1.25 and 1.5 x the end time "
    "(paper: 4, 5, 6 s)",
    """  run-case time-study --preset paper --case 1           one run to 6 s, averaged 2-4, 3-5, 4-6 s
  run-case report runs/time-study-paper-row1
""", _add_options, _run, several_runs=False, table="convergence.csv")
