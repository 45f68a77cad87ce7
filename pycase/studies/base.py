"""What every study shares: planned runs and their results, running a plan
(resumable: a finished run is skipped, an interrupted one resumes from its
last written time, a run that fails is marked failed with its reason
without stopping the others), the summary table, study.json, and `Study`,
the registration a study module makes (pycase/studies/__init__.py lists
them; the CLI builds its subcommands from them).
"""
from __future__ import annotations

import argparse
import contextlib
import contextvars
import csv
import io
import json
import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from .. import runner, slurm
from ..atomic import atomic_write
from ..config import TABLE2, CaseConfig, ConfigError, case_in_si, make_config
from ..post import results as post_results  # the module: tests replace its window_results
from ..post.readers import read_columns, read_results
from ..run import Run
from ..verdicts import WATER_RUN


@dataclass
class PlannedRun:
    name: str  # its directory under the study folder
    cfg: CaseConfig
    rows: tuple[int, ...] = ()  # the Table 2 rows it stands for
    label: str = ""


@dataclass
class RunResult:
    run: PlannedRun
    directory: Path
    status: str  # "done", "skipped" (finished before), "failed", "interrupted" (resumable)
    reason: str = ""
    summary: dict = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """Finished, now or before: its results exist."""
        return self.status in ("done", "skipped")


# The command and options a study was made with, recorded in its study.json
# when its runs start (the CLI sets them: `run-case <study> --resume DIR` takes
# them from there)
_options: contextvars.ContextVar = contextvars.ContextVar("study_options", default=None)


@contextlib.contextmanager
def recording_options(command: str, options: dict):
    """Within: run_plan records `command` and `options` in the study folder's
    study.json before it starts a run."""
    token = _options.set({"command": command, "options": options})
    try:
        yield
    finally:
        _options.reset(token)


def recorded_options(folder: Path) -> tuple[str | None, dict]:
    """The command and options study.json recorded ((None, {}) for a folder
    without them, e.g. one written before studies recorded them)."""
    path = Path(folder) / "study.json"
    record = json.loads(path.read_text()) if path.exists() else {}
    return record.get("command"), record.get("options", {})


def _update_study_json(folder: Path, **fields) -> Path:
    """study.json with `fields` set, its other keys kept."""
    path = Path(folder) / "study.json"
    record = json.loads(path.read_text()) if path.exists() else {}
    record.update(fields)
    atomic_write(path, json.dumps(record, indent=2) + "\n")
    return path


def run_plan(plan: list[PlannedRun], folder: Path, jobs: int = 1, quiet: bool = False,
             log=print) -> list[RunResult]:
    """Run every planned run under `folder`, `jobs` at a time, each
    solver's progress as status lines through `log` (none when quiet)."""
    if not (isinstance(jobs, int) and jobs >= 1):
        raise ConfigError("jobs", jobs, "number of simultaneous runs", "integer >= 1")
    cores = os.cpu_count() or 1
    n_procs = max(run.cfg.n_procs for run in plan)
    if jobs * n_procs > cores:
        log(f"run-case: warning: {jobs} runs x {n_procs} processes on {cores} cores: they will share cores")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    if _options.get() is not None:
        _update_study_json(folder, **_options.get())
    how = slurm.dispatch()
    if isinstance(how, slurm.Submission):  # run-case <study> --slurm: batch jobs run them (raises Submitted)
        # a run continued to a later end time is prepared as it is (Run.continued)
        slurm.submit_plan(plan, folder, how,
                          prepare=lambda run, out: Run(out, Run(out, run.cfg).continued or run.cfg).prepare(),
                          finished=lambda run, out: Run(out, run.cfg).finished, log=log)

    def one(run: PlannedRun) -> RunResult:
        out = folder / run.name
        if runner.STOP.is_set():  # a stop was requested: start nothing new
            return RunResult(run, out, "interrupted", "not started (a stop was requested)")
        if Run(out, run.cfg).finished:
            log(f"run-case: {run.name}: finished before, skipped")
            return RunResult(run, out, "skipped", summary=json.loads((out / "results" / "summary.json").read_text()))
        if how == slurm.COLLECT:  # the report job: summarise, run nothing
            state = Run(out).status() if (out / "case.json").exists() else "not started"
            log(f"run-case: {run.name}: not finished ({state})")
            return RunResult(run, out, "failed", f"not finished: {state}")
        try:
            continued = Run(out, run.cfg).continued  # the run continued to a later end time: resumed to that
            log(f"run-case: {run.name}: {run.label} ({'resuming' if out.exists() else 'starting'}"
                + (f" to its continued end time {continued.timing.end_time:g} s)" if continued else ")"))
            summary = Run(out, continued or run.cfg).run(quiet=quiet, log=log, status_log=log)
        except runner.Interrupted as e:
            log(f"run-case: {run.name}: interrupted: {e}")
            return RunResult(run, out, "interrupted", str(e).splitlines()[0])
        except (runner.RunError, ConfigError, OSError, ValueError) as e:
            reason = str(e).splitlines()[0]
            log(f"run-case: {run.name}: FAILED: {reason}")
            return RunResult(run, out, "failed", reason)
        log(f"run-case: {run.name}: done, I_total = {summary['pressure']['I_total']:.3f}")
        return RunResult(run, out, "done", summary=summary)

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(one, plan))


SUMMARY_COLUMNS = [
    "row", "run", "status", "reason", "cv", "uf_m_s", "dp_mm", "lift", "lift_slip", "loth_spin",
    "turbulence_modulation", "modulation_slip", "dp_Pa", "dp_Pa_stderr", "I_total", "I_total_stderr", "I_excess", "I_excess_stderr",
    "in_situ_solids_fraction", "mean_slip_velocity_m_s",
    "pp_window_per_s", "pp_window_per_s_stderr", "pw_window_per_s", "pw_window_per_s_stderr",
    "pp_window_impacts_per_s", "pp_window_impacts_per_s_stderr", "pw_window_impacts_per_s",
    "pw_window_impacts_per_s_stderr", "particles_in_pipe", "simulated_time_s",
    "alpha_p_centre_to_wall", "alpha_p_centre_to_wall_stderr", "alpha_p_peak_r_over_R",
    "alpha_p_peak_r_over_R_stderr", "pw_over_pp", "pw_over_pp_stderr",
    "n_procs", "solver_wall_s", "solver_cpu_s",
]


# summary.csv's columns that name the particles' models (empty for water alone)
PARTICLE_MODEL_COLUMNS = ("lift", "lift_slip", "loth_spin", "turbulence_modulation", "modulation_slip")


def shape_of(directory: Path, summary: dict) -> dict:
    """A finished run's alpha_p shape (post.results.alpha_p_shape) and its
    wall-to-pair collision ratio, from its profiles.csv and summary; empty
    for a run without results."""
    path = Path(directory) / "results" / "profiles.csv"
    if not summary or not path.exists():
        return {}
    prof = read_columns(path)
    shape = {f"alpha_p_{k}": v for k, v in
             post_results.alpha_p_shape(prof["r_over_R"], prof["alpha_p"], prof["alpha_p_stderr"]).items()}
    c = summary.get("collisions") or {}
    pw_pp = post_results.ratio(*(math.nan if c.get(k) is None else float(c[k]) for k in
                                 ("pw_window_per_s", "pw_window_per_s_stderr", "pp_window_per_s",
                                  "pp_window_per_s_stderr")))
    return dict(shape, pw_over_pp=pw_pp[0], pw_over_pp_stderr=pw_pp[1])


def summary_rows(results: list[RunResult], by_row: bool) -> list[dict]:
    """One line per Table 2 row (a shared run repeated) or per run."""
    lines = []
    for res in results:
        cfg, s = res.run.cfg, res.summary
        p, c = s.get("pressure", {}), s.get("collisions") or {}
        wall = s.get("wall_time_s") or {}
        base = {
            "run": res.run.name, "status": res.status, "reason": res.reason,
            "cv": cfg.cv, "uf_m_s": cfg.uf, "dp_mm": cfg.dp * 1e3, "lift": cfg.lift, "lift_slip": cfg.lift_slip,
            "loth_spin": cfg.loth_spin, "turbulence_modulation": "on" if cfg.turbulence_modulation else "off",
            "modulation_slip": cfg.modulation_slip,
            "dp_Pa": p.get("dp_Pa"), "dp_Pa_stderr": p.get("dp_Pa_stderr"),
            "I_total": p.get("I_total"), "I_total_stderr": p.get("I_total_stderr"),
            "I_excess": p.get("I_excess"), "I_excess_stderr": p.get("I_excess_stderr"),
            "in_situ_solids_fraction": s.get("in_situ_solids_fraction_profile_plane"),
            "mean_slip_velocity_m_s": s.get("mean_slip_velocity_m_s"),
            "pp_window_per_s": c.get("pp_window_per_s"), "pp_window_per_s_stderr": c.get("pp_window_per_s_stderr"),
            "pw_window_per_s": c.get("pw_window_per_s"), "pw_window_per_s_stderr": c.get("pw_window_per_s_stderr"),
            **{k: c.get(k) for k in ("pp_window_impacts_per_s", "pp_window_impacts_per_s_stderr",
                                     "pw_window_impacts_per_s", "pw_window_impacts_per_s_stderr")},
            "particles_in_pipe": (s.get("particles") or {}).get("in_pipe"),
            "simulated_time_s": s.get("simulated_time_s"),
            **shape_of(res.directory, s),
            # the solver's ClockTime and ExecutionTime, each summed over the run's sittings (logs.solver_log)
            "n_procs": cfg.n_procs, "solver_wall_s": wall.get("solver_clock_time_s"),
            "solver_cpu_s": wall.get("solver_execution_time_s"),
        }
        if cfg.cv == 0:  # water alone: no particle for the lift and modulation models to act on
            base.update({name: "" for name in PARTICLE_MODEL_COLUMNS})
        for row in (res.run.rows if by_row else ("",)):
            lines.append(dict(base, row=row))
    return sorted(lines, key=lambda line: (line["row"] == "", line["row"] or 0, line["run"]))


def write_csv(path: Path, columns: list[str], lines: list[dict]) -> Path:
    """A study table, atomically: floats to 6 figures, missing or non-finite values empty."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=columns)
    writer.writeheader()
    for line in lines:
        writer.writerow({k: ("" if v is None or (isinstance(v, float) and not math.isfinite(v)) else
                             (f"{v:.6g}" if isinstance(v, float) else v)) for k, v in line.items()})
    atomic_write(Path(path), buf.getvalue())
    return Path(path)


def write_summary(folder: Path, results: list[RunResult], by_row: bool) -> Path:
    return write_csv(Path(folder) / "summary.csv", SUMMARY_COLUMNS, summary_rows(results, by_row))


def as_found(run: PlannedRun, folder: Path) -> RunResult:
    """A planned run that was not asked for this time: its results if it finished before."""
    out = Path(folder) / run.name
    if Run(out, run.cfg).finished:
        return RunResult(run, out, "skipped", summary=json.loads((out / "results" / "summary.json").read_text()))
    return RunResult(run, out, "not run", "not among the rows asked for")


def write_study_record(folder: Path, study: str, preset: str, plan: list[PlannedRun], **extra) -> Path:
    """study.json: which study the folder holds (the report reads it), its
    preset and its runs with their labels (the command and options run_plan
    recorded are kept)."""
    return _update_study_json(folder, study=study, preset=preset, **extra,
                              runs=[{"name": r.name, "label": r.label, "rows": list(r.rows)} for r in plan])


def case_config(preset, table2_row=None, cv=None, uf=None, dp=None, n_procs=None, end_time=None, window=None,
                 dem_loop=None):
    return make_config(preset, table2_row=table2_row, cv=cv, uf=uf, dp=dp, n_procs=n_procs, end_time=end_time,
                       window=window, dem_loop=dem_loop)


def water_run(preset: str, uf: float, dp: float, name: str = WATER_RUN, n_procs=None, end_time=None, window=None,
              dem_loop=None) -> PlannedRun:
    """Water alone at U_f on the preset's mesh and timing (d only names the
    case: no particles are injected), beside a study's particle runs."""
    return PlannedRun(name, make_config(preset, n_procs=n_procs, end_time=end_time, window=window, dem_loop=dem_loop,
                                        cv=0.0, uf=uf, dp=dp), (), f"water alone, U_f {uf:g} m/s")


def case_title(cfg: CaseConfig) -> str:
    return f"C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s, d {cfg.dp * 1e3:g} mm"


def results_of(run_dir: Path) -> dict:
    summary, profiles = read_results(run_dir)
    return {"summary": summary, "profiles": profiles}


# ---- a study command (the CLI builds it from the registration) ------------
EXIT_CODES = """exit codes: 0 every run finished; 1 a run failed (the others still ran; see
{table}); 2 bad input (nothing was written or run); 130 stopped on
request (the same command continues where it stopped)."""


@dataclass(frozen=True)
class Verdicts:
    """How the report judges a study with a summary.csv: its title, the
    heading and columns of its checks, the checks (the study folder -> rows
    of (what, these results, verdict)), and whether the per-run table of
    where the solids sit (verdicts.shape_table) is shown."""

    title: str
    heading: str
    columns: tuple[str, str, str]
    checks: Callable[[Path], list[tuple[str, str, str]]]
    shapes: bool = False
    # More of the report after the checks (the study folder -> Markdown lines; None: nothing)
    beside: Callable[[Path], list[str]] | None = None


# The heading of the studies' checks of the paper's conclusions
PAPER_CONCLUSIONS = "The paper's conclusions (docs/models.md, What the paper concludes)"


@dataclass(frozen=True)
class Study:
    """One study command, as its module registers it: the CLI's subcommand
    (its name, help, examples, the shared options it takes and its own) and
    what it runs; `figures` draws its figures again from a folder's
    study.json and finished runs (`run-case figures`; None: the study draws
    them itself and cannot redraw them)."""

    command: str  # run-case <command>
    kind: str  # study.json's "study"
    help: str
    examples: str  # the --help examples, one per line
    add_options: Callable[[argparse.ArgumentParser], None]  # its own options
    run: Callable[[argparse.Namespace, Path], int]  # (parsed arguments, study folder) -> exit code
    figures: Callable[[Path, dict, list], list] | None = None  # (folder, study.json, finished runs) -> paths
    several_runs: bool = True  # takes --jobs
    dem_loop_option: bool = True  # takes --dem-loop for all its runs
    table: str = "summary.csv"  # its table, named in the exit codes
    verdicts: Verdicts | None = None  # how the report judges its summary.csv (studies that have one)
    # Its own report (folder -> report.md's lines), for a table the shared
    # report does not read (None: the summary's verdicts or the convergence table)
    report: Callable[[Path], list[str]] | None = None
    # Values of its options when neither given nor resumed (the shared
    # defaults are the presets')
    option_defaults: dict = field(default_factory=dict)
    # Its default folder's name under runs/ (None: the shared naming: the
    # command, preset, case and timing)
    folder_name: Callable[[argparse.Namespace], str] | None = None
    named_by_rows: bool = False  # the shared naming takes its --rows (a set of rows is its case)

    @property
    def epilog(self) -> str:
        return "examples:\n" + self.examples + "\n" + EXIT_CODES.format(table=self.table)


def timing_options(parser: argparse.ArgumentParser, end_note: str = "") -> None:
    parser.add_argument("--end-time", type=float, metavar="S",
                        help=f"simulated time in s (default: the preset's; {end_note or 'the averaging window ends here'})")
    parser.add_argument("--window", type=float, metavar="S",
                        help="length of the averaging window in s (default: the preset's)")


def case_options(parser) -> None:
    """The one case of a run or a study (a parser or an argument group): a
    Table 2 row or C_v/U_f/d in the CLI's units (config.case_in_si)."""
    parser.add_argument("--case", type=int, metavar="N",
                        help=f"paper Table 2 row ({min(TABLE2)}-{max(TABLE2)}; default: the preset's case)")
    parser.add_argument("--cv", type=float, metavar="PERCENT", help="inlet solids volume fraction in %% (0 = water alone)")
    parser.add_argument("--uf", type=float, metavar="M_S", help="inlet water velocity in m/s")
    parser.add_argument("--dp", type=float, metavar="MM", help="particle diameter in mm")


def case_of(args) -> dict:
    """The case of --case or --cv/--uf/--dp, in SI (make_config's keywords)."""
    return case_in_si(args.case, args.cv, args.uf, args.dp)


def rows_of(text: str | None) -> list[int] | None:
    """--rows 4,5,6 as a list of row numbers (None without it)."""
    if text is None:
        return None
    try:
        return [int(word) for word in text.split(",")]
    except ValueError:
        raise ConfigError("rows", text, "not a comma-separated list of row numbers", "e.g. 4,5,6") from None


def rows_union(*rows: str | None) -> str | None:
    """The Table 2 rows a matrix folder has been asked for, over several
    calls with --rows: "1,2" and "4" give "1,2,4"; None (every row) in any
    call gives None."""
    if any(text is None for text in rows):
        return None
    return ",".join(str(row) for row in sorted({row for text in rows for row in rows_of(text)}))


def finished(results: list[RunResult], paths: list[Path]) -> int:
    """Say how many runs finished and what was written; the exit code."""
    unfinished = [r for r in results if not r.ok]
    print(f"run-case: {len(results) - len(unfinished)} of {len(results)} runs finished; wrote "
          + ", ".join(str(p) for p in paths))
    if any(r.status == "interrupted" for r in results):
        print("run-case: interrupted; the same command continues where it stopped")
        return 130
    return 1 if unfinished else 0
