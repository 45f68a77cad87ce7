"""Sets of runs: one run (generate or resume), the paper's Table 2 matrix and
the lift-model study, with their summaries and cross-run figures.

Every run lives in its own directory under the study's folder; a study is
resumable: a finished run (its results written, its latest time at the end
time) is skipped, an interrupted one resumes from its last written time, and
a run that fails is marked failed with its reason without stopping the
others.
"""
from __future__ import annotations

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

import numpy as np

from . import plots, runner, slurm, validation
from .atomic import atomic_write
from .config import TABLE2, CaseConfig, ConfigError, make_config, retimed
from .casegen import read_config
from .mesh import ogrid
from .post import results as post_results  # the module: tests replace its window_results
from .post.readers import read_columns, read_results
from .post.results import area_mean
from .run import Run

# The pressure-gradient study's forms (config.PRESSURE_GRADIENT_FORCES), the
# reference last: OpenFOAM's form, the one every earlier result used.
PRESSURE_GRADIENT_STUDY_FORMS = ("full", "carrier-acceleration")
PRESSURE_GRADIENT_LABELS = {"full": "F_p = -V_p grad p (paper Eq. 20)",
                            "carrier-acceleration": "rho_f V_p DU_f/Dt (OpenFOAM's)"}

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
# The modulation study's sets (docs/models.md, Turbulence modulation): name,
# Crowe's sources on, the slip of their Re_p and |u - v|^2, label; water
# alone at the same U_f is planned beside them
MODULATION_STUDY_SETS = (
    ("modulation-off", False, "instantaneous", "modulation off"),
    ("modulation-on", True, "instantaneous", "modulation on, instantaneous slip"),
    ("modulation-on-mean-slip", True, "mean", "modulation on, mean slip"),
)
WATER_RUN = "water"

# Single-phase check (issue 7): the paper's three conveying velocities, water alone
SINGLE_PHASE_SPEEDS = (1.5, 3.0, 4.5)
SINGLE_PHASE_END_TIME = 3.0  # s: 1.8 flow-throughs at 1.5 m/s; steady at the planes well before
# Water alone has no DEM step to follow: a CFD step of 1 ms keeps the Courant
# number below 0.4 on the paper mesh at 4.5 m/s (12.5 mm cells) and reaches the
# steady state five times sooner than the particle runs' 0.2 ms
SINGLE_PHASE_DT_CFD = 1e-3
# Averaged over the last 0.5 s at most (the paper preset's 2 s window would
# reach back into the start-up at 1.5 m/s: the water needs 1.5 s to reach z = 2.2 m)
SINGLE_PHASE_WINDOW = 0.5

# The Table 2 groups: which rows vary which parameter (paper Figs. 4-14)
TABLE2_GROUPS = {
    "cv": ((1, 2, 3), "inlet solids fraction C_v (%)", lambda cfg: cfg.cv * 100),
    "uf": ((4, 5, 6), "inlet water velocity U_f (m/s)", lambda cfg: cfg.uf),
    "dp": ((7, 8, 9), "particle diameter d (mm)", lambda cfg: cfg.dp * 1e3),
}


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


def lift_plan(preset: str, n_procs: int | None = None, end_time: float | None = None,
              window: float | None = None, **case) -> list[PlannedRun]:
    """One case with each lift set of LIFT_STUDY_SETS: ceramic spheres of
    d = 2.32 mm at the preset's C_v and U_f unless the case (a Table 2 row or
    C_v/U_f/d) says otherwise."""
    if case.get("table2_row") is None and case.get("dp") is None:
        case = dict(case, dp=LIFT_STUDY_DP)
    return [PlannedRun(name, make_config(preset, n_procs=n_procs, end_time=end_time, window=window,
                                         lift=lift, lift_slip=slip, **case), (), label)
            for name, lift, slip, label in LIFT_STUDY_SETS]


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
        slurm.submit_plan(plan, folder, how, prepare=lambda run, out: Run(out, run.cfg).prepare(),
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
            log(f"run-case: {run.name}: {run.label} ({'resuming' if out.exists() else 'starting'})")
            summary = Run(out, run.cfg).run(quiet=quiet, log=log, status_log=log)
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
]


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
        }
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


def _as_found(run: PlannedRun, folder: Path) -> RunResult:
    """A planned run that was not asked for this time: its results if it finished before."""
    out = Path(folder) / run.name
    if Run(out, run.cfg).finished:
        return RunResult(run, out, "skipped", summary=json.loads((out / "results" / "summary.json").read_text()))
    return RunResult(run, out, "not run", "not among the rows asked for")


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
    everything = results + [_as_found(run, folder) for run in plan if run.name not in asked]
    paths = [write_summary(folder, everything, by_row=True), write_study_record(folder, "table2", preset, plan)]
    return results, paths + _table2_figures(folder, preset, everything)


def _table2_figures(folder: Path, preset: str, results: list[RunResult]) -> list[Path]:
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


def write_study_record(folder: Path, study: str, preset: str, plan: list[PlannedRun], **extra) -> Path:
    """study.json: which study the folder holds (the report reads it), its
    preset and its runs with their labels (the command and options run_plan
    recorded are kept)."""
    return _update_study_json(folder, study=study, preset=preset, **extra,
                              runs=[{"name": r.name, "label": r.label, "rows": list(r.rows)} for r in plan])


def lift_study(preset: str, folder: Path, jobs: int = 1, n_procs: int | None = None, quiet: bool = False,
               log=print, end_time: float | None = None, window: float | None = None,
               **case) -> tuple[list[RunResult], list[Path]]:
    """One case (2.32 mm ceramic spheres unless given) with each lift set of
    LIFT_STUDY_SETS: summary.csv, study.json and figures."""
    plan = lift_plan(preset, n_procs, end_time, window, **case)
    results = run_plan(plan, folder, jobs, quiet, log)
    paths = [write_summary(folder, results, by_row=False), write_study_record(folder, "lift", preset, plan)]
    return results, paths + _lift_figures(folder, preset, results)


def _lift_figures(folder: Path, preset: str, results: list[RunResult]) -> list[Path]:
    runs = [r for r in results if r.ok]
    if not runs:
        return []
    cfg = runs[0].run.cfg
    title = f"Lift models, d {cfg.dp * 1e3:g} mm, C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s (preset {preset})"
    return plots.compare_runs(Path(folder) / "figures", "lift-study", title, [(r.run.label, r.directory) for r in runs])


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
    return results, paths + _modulation_figures(folder, preset, results, rows)


def _modulation_figures(folder: Path, preset: str, results: list[RunResult], rows: list[int] | None) -> list[Path]:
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


def single_phase_plan(preset: str, wall_function: str = "standard", end_time: float | None = None,
                      n_procs: int | None = None) -> list[PlannedRun]:
    """Water alone at each of SINGLE_PHASE_SPEEDS."""
    end = SINGLE_PHASE_END_TIME if end_time is None else end_time
    plan = []
    for uf in SINGLE_PHASE_SPEEDS:
        cfg = make_config(preset, cv=0.0, uf=uf, end_time=end, n_procs=n_procs, dt_cfd=SINGLE_PHASE_DT_CFD,
                          wall_function=wall_function)
        t = cfg.timing
        t.average_start = max(t.average_start, t.average_end - SINGLE_PHASE_WINDOW)
        plan.append(PlannedRun(f"uf{uf:g}", cfg.validate(), (), f"water, U_f {uf:g} m/s"))
    return plan


SINGLE_PHASE_COLUMNS = ["run", "status", "reason", "wall_function", "uf_m_s", "Re", "frictional_gradient_Pa_m",
                        "frictional_gradient_Pa_m_stderr", "colebrook_gradient_Pa_m", "f", "f_colebrook",
                        "error_vs_colebrook", "u_tau_m_s", "Re_tau", "y_plus_first_cell", "log_law_rms_u_plus",
                        "bulk_over_centre", "bulk_over_centre_nikuradse", "n_cells", "simulated_time_s"]


def single_phase(preset: str, folder: Path, wall_function: str = "standard", end_time: float | None = None,
                 jobs: int = 1, n_procs: int | None = None, quiet: bool = False,
                 log=print) -> tuple[list[dict], list[Path]]:
    """Run (or resume) water alone at the three speeds; compare with Colebrook,
    the log law and Nikuradse's profiles (pycase.validation); write
    single_phase.csv and the figure."""
    results = run_plan(single_phase_plan(preset, wall_function, end_time, n_procs), folder, jobs, quiet, log)
    lines, profiles = [], []
    for res in results:
        cfg = res.run.cfg
        line = {"run": res.run.name, "status": res.status, "reason": res.reason, "wall_function": wall_function,
                "uf_m_s": cfg.uf, "n_cells": ogrid(cfg.mesh).n_cells}
        if res.ok:
            fr = validation.friction(res.summary, cfg)
            prof = validation.wall_profile(res.directory, cfg, fr["u_tau_m_s"])
            n, ratio = validation.nikuradse(fr["Re"])
            line.update({k: v for k, v in fr.items() if k in SINGLE_PHASE_COLUMNS})
            line.update(y_plus_first_cell=prof["y_plus_first_cell"],
                        log_law_rms_u_plus=validation.log_law_deviation(prof, fr["Re_tau"]),
                        bulk_over_centre=res.summary["pressure"]["Uz_fluid_mean_plane_m_s"] / prof["u_centre_m_s"],
                        bulk_over_centre_nikuradse=ratio, simulated_time_s=res.summary.get("simulated_time_s"))
            profiles.append((res.run.label, prof, fr))
        lines.append(line)
    paths = [write_csv(Path(folder) / "single_phase.csv", SINGLE_PHASE_COLUMNS, lines)]
    if profiles:
        paths.append(plots.single_phase_figure(Path(folder) / "figures", f"Water alone, wall functions "
                                               f"'{wall_function}' (preset {preset})", profiles))
    return lines, paths


# ---- convergence: mesh and simulated time (issue 7) -------------------------
# The paper's three meshes (about 6e4, 9e4 and 1.1e5 cells): the preset's
# radial and axial cell counts scaled, the core square kept.  On the paper
# mesh (8 core, 12 radial, 200 axial): 65,280, 89,600 and 112,640 cells.
MESH_STUDY = (("coarse", 10 / 12, 170 / 200), ("medium", 1.0, 1.0), ("fine", 14 / 12, 220 / 200))
# Simulated times of the time study, as multiples of the preset's end time
# (paper: 4, 5 and 6 s, each averaged over the 2 s before it)
TIME_STUDY_FACTORS = (1.0, 1.25, 1.5)
# CFD steps of the coupling-interval study, the paper's last (the reference);
# the DEM step stays the case's (2e-5 s: 50, 25 and 10 DEM steps a CFD step,
# within the 10-100 that the paper's section 2.1 allows)
COUPLING_STUDY_STEPS = (1e-3, 5e-4, 2e-4)
PAPER_DIFFERENCE = 0.03  # the paper: profiles and I differ by less than 3 % between meshes
SIGMAS = 2.0  # a difference counts when it exceeds this many combined standard errors
# A profile's differences count when noise alone would give ones as large
# less often than this: the chance of a normal error beyond SIGMAS (4.55 %).
# The largest of n rings' differences is not tested against SIGMAS: noise
# alone puts one of 10 rings beyond 2 sigma in 37 % of cases (1 - 0.9545^10)
P_SIGMAS = math.erfc(SIGMAS / math.sqrt(2))
PROFILES = ("alpha_p", "Uz_fluid_m_s", "Uz_particle_m_s", "u_rms_m_s")
# How often particles collide, in the pressure window (summary.json collisions)
COLLISION_RATES = ("pp_window_per_s", "pw_window_per_s")


def _case_config(preset, table2_row=None, cv=None, uf=None, dp=None, n_procs=None, end_time=None, window=None,
                 dem_loop=None):
    return make_config(preset, table2_row=table2_row, cv=cv, uf=uf, dp=dp, n_procs=n_procs, end_time=end_time,
                       window=window, dem_loop=dem_loop)


def mesh_plan(preset: str, **case) -> list[PlannedRun]:
    """One case on the three meshes of MESH_STUDY."""
    base = _case_config(preset, **case)
    plan = []
    for name, radial, axial in MESH_STUDY:
        cfg = CaseConfig.from_dict(base.to_dict())
        cfg.mesh.n_radial = max(2, round(base.mesh.n_radial * radial))
        cfg.mesh.n_axial = max(2, round(base.mesh.n_axial * axial))
        plan.append(PlannedRun(f"mesh-{name}", cfg.validate(), (), f"{name} mesh, {ogrid(cfg.mesh).n_cells} cells"))
    return plan


def coupling_plan(preset: str, **case) -> list[PlannedRun]:
    """One case at the CFD steps of COUPLING_STUDY_STEPS, the DEM step kept."""
    base = _case_config(preset, **case)
    plan = []
    for dt in COUPLING_STUDY_STEPS:
        cfg = CaseConfig.from_dict(base.to_dict())
        cfg.timing.dt_cfd = dt
        sub_steps = round(dt / cfg.timing.dt_dem)
        plan.append(PlannedRun(f"dt-{dt:g}", cfg.validate(), (), f"CFD step {dt:g} s ({sub_steps} DEM steps)"))
    return plan


def loop_plan(preset: str, **case) -> list[PlannedRun]:
    """One case with the flat DEM loop (one process) and OpenFOAM's loop (the
    reference, last; the case's processes)."""
    base = _case_config(preset, **case)
    plan = []
    for loop, label in (("flat", "flat DEM loop, round wall, 1 process"), ("openfoam", "OpenFOAM's DEM loop")):
        cfg = CaseConfig.from_dict(base.to_dict())
        cfg.dem_loop = loop
        if loop == "flat":
            cfg.n_procs = 1  # the flat loop runs serial (docs/models.md, The DEM loop)
        plan.append(PlannedRun(f"dem-{loop}", cfg.validate(), (), label))
    return plan


def pressure_gradient_plan(preset: str, **case) -> list[PlannedRun]:
    """One case with the paper's pressure-gradient force F_p = -V_p grad p
    (Eq. 20) and with OpenFOAM's rho_f V_p DU_f/Dt (the reference, last:
    the form every earlier result used)."""
    base = _case_config(preset, **case)
    plan = []
    for form in PRESSURE_GRADIENT_STUDY_FORMS:
        cfg = CaseConfig.from_dict(base.to_dict())
        cfg.pressure_gradient = form
        plan.append(PlannedRun(f"pg-{form}", cfg.validate(), (), PRESSURE_GRADIENT_LABELS[form]))
    return plan


def relative_differences(run: tuple[dict, dict], reference: tuple[dict, dict]) -> dict:
    """How far a run's results lie from the reference run's: the largest
    difference over the rings of each profile relative to the reference
    profile's largest magnitude (with the combined standard error at that
    ring on the same scale: a difference below it is noise, not the mesh),
    of the area-mean alpha_p relative to the reference's, and of I_total and
    I_excess, and of the collision rates, relative to the reference's, with
    theirs.  For each profile
    also p_<name>: the chance that noise alone gives differences over its
    rings as large (chi-square of the rings' differences in their combined
    standard errors, the rings independent; NaN without errors)."""
    from scipy.stats import chi2

    (summary, prof), (ref, ref_prof) = run, reference
    out = {}
    for name in PROFILES:
        a, b = np.asarray(prof[name], float), np.asarray(ref_prof[name], float)
        both = np.isfinite(a) & np.isfinite(b)
        scale = np.nanmax(np.abs(b)) if both.any() else math.nan
        # each ring's combined standard error (a missing error counts as 0)
        errors = np.hypot(*(np.nan_to_num(np.asarray(p.get(f"{name}_stderr", np.zeros_like(a)), float))
                            for p in (prof, ref_prof)))
        out[f"d_{name}"] = out[f"d_{name}_stderr"] = math.nan
        if both.any() and scale > 0:
            i = np.flatnonzero(both)[np.argmax(np.abs(a[both] - b[both]))]  # the ring of the largest difference
            out[f"d_{name}"], out[f"d_{name}_stderr"] = float(abs(a[i] - b[i]) / scale), float(errors[i] / scale)
        judged = both & (errors > 0)
        out[f"p_{name}"] = (float(chi2.sf(np.sum(((a - b)[judged] / errors[judged]) ** 2), judged.sum()))
                            if judged.any() else math.nan)
    # The area-mean solids fraction at the plane
    (m, m_err), (m_ref, m_ref_err) = (area_mean(p["alpha_p"], p.get("alpha_p_stderr")) for p in (prof, ref_prof))
    out["d_alpha_p_mean"] = abs(m - m_ref) / m_ref if m_ref > 0 else math.nan
    out["d_alpha_p_mean_stderr"] = math.hypot(m_err, m_ref_err) / m_ref if m_ref > 0 else math.nan
    # The scalars: I (summary pressure) and the collision rates (summary
    # collisions), each relative to the reference's, errors combined
    for group, keys in (("pressure", ("I_total", "I_excess")), ("collisions", COLLISION_RATES)):
        p, q = summary.get(group, {}), ref.get(group, {})
        for key in keys:
            known = p.get(key) is not None and bool(q.get(key))
            out[f"d_{key}"] = abs(p[key] - q[key]) / abs(q[key]) if known else math.nan
            out[f"d_{key}_stderr"] = (math.hypot(p.get(f"{key}_stderr") or 0.0, q.get(f"{key}_stderr") or 0.0)
                                      / abs(q[key]) if known else math.nan)
    return out


# Each run's momentum balance beside its differences (_momentum_columns)
MOMENTUM_COLUMNS = ("frictional_gradient_Pa_m", "frictional_gradient_Pa_m_stderr", "tau_w_Pa", "tau_w_Pa_stderr",
                    "momentum_residual_fraction", "in_situ_solids_fraction", "mean_slip_velocity_m_s")
CONVERGENCE_COLUMNS = ["run", "status", "reason", "n_cells", "dt_cfd_s", "end_time_s", "averaging_window_s", "I_total",
                       "I_total_stderr", "I_excess", "d_I_total", "d_I_total_stderr", "d_I_excess",
                       "d_I_excess_stderr", "d_alpha_p", "d_alpha_p_stderr", "d_alpha_p_mean",
                       "d_alpha_p_mean_stderr", "d_Uz_fluid_m_s",
                       "d_Uz_fluid_m_s_stderr", "d_Uz_particle_m_s", "d_Uz_particle_m_s_stderr", "d_u_rms_m_s",
                       "d_u_rms_m_s_stderr", "d_pp_window_per_s", "d_pp_window_per_s_stderr",
                       "d_pw_window_per_s", "d_pw_window_per_s_stderr", "p_alpha_p", "p_Uz_fluid_m_s",
                       "p_Uz_particle_m_s", "p_u_rms_m_s", *MOMENTUM_COLUMNS,
                       "within_paper_3_percent", "verdict"]


def _write_convergence(folder: Path, lines: list[dict]) -> Path:
    return write_csv(Path(folder) / "convergence.csv", CONVERGENCE_COLUMNS, lines)


# What the paper's 3 % is about (within_paper_3_percent), and what the
# verdict judges against 3 %: those and how often particles collide
PAPER_JUDGED = ("alpha_p", "alpha_p_mean", "Uz_fluid_m_s", "Uz_particle_m_s", "I_total")
CONVERGENCE_JUDGED = PAPER_JUDGED + COLLISION_RATES


def convergence_verdict(diff: dict) -> str:
    """A run's differences from the reference (relative_differences) in words:
    'below 3 %'; else which quantities differ by 3 % or more, split into those
    beyond SIGMAS combined standard errors (the mesh or the time resolved)
    and those within them (noise as large as the difference: inconclusive,
    a longer window would tell).  A profile is beyond its noise when its
    p_<name> is below P_SIGMAS (the chance of its differences over all rings,
    not of the largest one alone); a quantity without p against SIGMAS."""
    above = [(k, diff[f"d_{k}"], diff[f"d_{k}_stderr"]) for k in CONVERGENCE_JUDGED
             if math.isfinite(diff.get(f"d_{k}", math.nan)) and diff[f"d_{k}"] >= PAPER_DIFFERENCE]
    if not above:
        return "below 3 %"

    def beyond_noise(k, d, e):
        p = diff.get(f"p_{k}", math.nan)
        return p < P_SIGMAS if math.isfinite(p) else d > SIGMAS * e

    def text(k, d, e):
        p = diff.get(f"p_{k}", math.nan)
        return f"{k} {d:.1%} ± {e:.1%}" + (f" (p {p:.2g})" if math.isfinite(p) else "")

    parts = []
    for label, beyond in (("differs", True), ("within noise", False)):
        names = [text(k, d, e) for k, d, e in above if beyond_noise(k, d, e) == beyond]
        if names:
            parts.append(f"{label}: {', '.join(names)}")
    return "; ".join(parts)


def _convergence_lines(entries: list[tuple[str, str, str, dict]], reference: tuple[dict, dict] | None,
                       extra: list[dict]) -> list[dict]:
    """entries: (name, status, reason, results) with results {'summary', 'profiles'} or {}."""
    lines = []
    for (name, status, reason, results), more in zip(entries, extra):
        line = {"run": name, "status": status, "reason": reason, **more}
        if results:
            s = results["summary"]
            line.update(I_total=s["pressure"]["I_total"], I_total_stderr=s["pressure"]["I_total_stderr"],
                        I_excess=s["pressure"]["I_excess"],
                        averaging_window_s="-".join(f"{v:g}" for v in s["averaging_window_s"]))
            line.update(_momentum_columns(s))
            if reference is None:
                line["verdict"] = f"no reference yet: {entries[-1][0]} has not finished"
        if results and reference is not None and s is reference[0]:
            # no differences: the reference against itself is 0 exactly, not
            # 0 with the combined error of two independent runs
            line["verdict"] = "reference"
        elif results and reference is not None:
            diff = relative_differences((s, results["profiles"]), reference)
            line.update(diff)
            worst = [diff[f"d_{k}"] for k in PAPER_JUDGED if math.isfinite(diff[f"d_{k}"])]
            line["within_paper_3_percent"] = "yes" if worst and max(worst) < PAPER_DIFFERENCE else "no"
            line["verdict"] = convergence_verdict(diff)
        lines.append(line)
    return lines


def _momentum_columns(summary: dict) -> dict:
    """A run's momentum balance as convergence.csv carries it: the frictional
    gradient and the wall shear with their errors, the balance's residual,
    the in-situ solids and the mean slip (None where a summary has none,
    which write_csv leaves empty)."""
    balance = summary.get("momentum_balance") or {}
    return {"frictional_gradient_Pa_m": balance.get("frictional_gradient_Pa_m"),
            "frictional_gradient_Pa_m_stderr": balance.get("frictional_gradient_Pa_m_stderr"),
            "tau_w_Pa": summary.get("tau_w_Pa"), "tau_w_Pa_stderr": summary.get("tau_w_Pa_stderr"),
            "momentum_residual_fraction": summary.get("momentum_residual_fraction"),
            "in_situ_solids_fraction": summary.get("in_situ_solids_fraction_profile_plane"),
            "mean_slip_velocity_m_s": summary.get("mean_slip_velocity_m_s")}


def _results_of(run_dir: Path) -> dict:
    summary, profiles = read_results(run_dir)
    return {"summary": summary, "profiles": profiles}


def _each_against_the_last(plan: list[PlannedRun], folder: Path, jobs: int, quiet: bool, log,
                           study: "AgainstTheLast", title: str) -> tuple[list[dict], list[Path]]:
    """Run a plan whose last run is the reference, compare each run with it
    (convergence.csv) and draw them side by side against the study's
    parameter (its axis label and a function of a run's config; None: a
    choice, not a number, so no figure of I against it)."""
    results = run_plan(plan, folder, jobs, quiet, log)
    done = {r.run.name: _results_of(r.directory) for r in results if r.ok}
    last = done.get(plan[-1].name)
    reference = (last["summary"], last["profiles"]) if last else None
    entries = [(r.run.name, r.status, r.reason, done.get(r.run.name, {})) for r in results]
    extra = [{"n_cells": ogrid(r.run.cfg.mesh).n_cells, "dt_cfd_s": r.run.cfg.timing.dt_cfd,
              "end_time_s": r.run.cfg.timing.end_time} for r in results]
    paths = [_write_convergence(folder, _convergence_lines(entries, reference, extra)),
             write_study_record(folder, study.kind, plan[-1].cfg.preset, plan)]
    return _read_convergence(folder), paths + _against_figures(folder, study, title, results)


def _against_figures(folder: Path, study: "AgainstTheLast", title: str, results: list[RunResult]) -> list[Path]:
    runs = [r for r in results if r.ok]
    if not runs:
        return []
    axis = None
    if study.parameter is not None:
        label, value_of = study.parameter
        axis = (label, [value_of(r.run.cfg) for r in runs])
    return plots.compare_runs(Path(folder) / "figures", study.command, title,
                              [(r.run.label, r.directory) for r in runs], parameter=axis)


def _case_title(cfg: CaseConfig) -> str:
    return f"C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s, d {cfg.dp * 1e3:g} mm"


@dataclass(frozen=True)
class AgainstTheLast:
    """A study of one case run several ways, each run set against the plan's
    last (the reference), as the mesh study sets each mesh against the
    finest: convergence.csv, study.json and figures.  A new study of this
    kind is a plan function and one entry of AGAINST_THE_LAST; the CLI's
    subcommand and the report's heading come from the entry."""
    command: str  # run-case <command>
    kind: str  # study.json's "study"
    help: str
    heading: str  # the report's "# <heading> study"; the figures' title
    reference: str  # what the last run is, in the report's words
    plan: object  # (preset, **case) -> list[PlannedRun], the reference last
    parameter: tuple[str, object] | None = None  # the figures' axis: label, value of a run's config (None: a choice)
    dem_loop_option: bool = True  # takes --dem-loop for all its runs (not the loop study, which runs both)


AGAINST_THE_LAST = {study.command: study for study in (
    AgainstTheLast("mesh-study", "mesh", "one case on the paper's three meshes (about 6e4, 9e4, 1.1e5 cells on paper)",
                   "Mesh", "the finest mesh", mesh_plan, ("cells (–)", lambda cfg: ogrid(cfg.mesh).n_cells)),
    AgainstTheLast("coupling-study", "coupling", "one case at CFD steps of 1e-3, 5e-4 and 2e-4 s (the paper's), the "
                   "DEM step kept: each against the paper's step", "Coupling-interval", "the paper's CFD step",
                   coupling_plan, ("CFD step (s)", lambda cfg: cfg.timing.dt_cfd)),
    AgainstTheLast("loop-study", "loop", "one case with the flat DEM loop (one process, round wall) and OpenFOAM's "
                   "loop: the flat against OpenFOAM's", "DEM-loop", "OpenFOAM's DEM loop", loop_plan,
                   dem_loop_option=False),
    AgainstTheLast("pressure-gradient-study", "pressure-gradient", "one case with the paper's F_p = -V_p grad p and "
                   "with OpenFOAM's rho_f V_p DU_f/Dt: the paper's against OpenFOAM's, with each run's momentum "
                   "balance", "Pressure-gradient", "OpenFOAM's pressure-gradient force, the form of every earlier run",
                   pressure_gradient_plan),
)}


def against_the_last(command: str, preset: str, folder: Path, jobs: int = 1, n_procs: int | None = None,
                     quiet: bool = False, log=print, **case) -> tuple[list[dict], list[Path]]:
    """Run the study AGAINST_THE_LAST[command] on one case and set each run
    against the last (convergence.csv with each run's momentum balance,
    study.json, figures); returns convergence.csv's lines and the paths written."""
    study = AGAINST_THE_LAST[command]
    plan = study.plan(preset, n_procs=n_procs, **case)
    return _each_against_the_last(plan, folder, jobs, quiet, log, study, _against_title(study, plan[-1].cfg))


def _against_title(study: AgainstTheLast, cfg: CaseConfig) -> str:
    return f"{study.heading} study: {_case_title(cfg)} (preset {cfg.preset}, DEM step {cfg.timing.dt_dem:g} s)"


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
    kind, preset = record["study"], record["preset"]
    if kind == "table2":
        return _table2_figures(folder, preset, results)
    if kind == "lift":
        return _lift_figures(folder, preset, results)
    if kind == "modulation":
        return _modulation_figures(folder, preset, results, record.get("rows") or None)
    study = next((s for s in AGAINST_THE_LAST.values() if s.kind == kind), None)
    if study is None:
        raise ConfigError("folder", str(folder), f"the {kind} study's figures are drawn by the study itself",
                          "a Table 2, lift, modulation, mesh, coupling, DEM-loop or pressure-gradient study")
    return _against_figures(folder, study, _against_title(study, results[-1].run.cfg), results) if results else []


def time_study(preset: str, folder: Path, n_procs: int | None = None, quiet: bool = False, log=print,
               **case) -> tuple[list[dict], list[Path]]:
    """The case run once to 1.5 x the end time (the preset's, or case's
    end_time) and averaged over the window length (the preset's, or case's
    window) ending at 1, 1.25 and 1.5 x (paper: 2-4, 3-5 and
    4-6 s; a run continued to 6 s passes through the 4 and 5 s runs' states);
    each window compared with the longest (convergence.csv, figures)."""
    base = _case_config(preset, n_procs=n_procs, **case)
    length = base.timing.average_end - base.timing.average_start
    ends = [base.timing.end_time * f for f in TIME_STUDY_FACTORS]
    cfg = _case_config(preset, n_procs=n_procs, **dict(case, end_time=ends[-1], window=length))
    [res] = run_plan([PlannedRun("run", cfg, (), f"to {ends[-1]:g} s")], folder, 1, quiet, log)
    entries, extra, dirs = [], [], []
    for end in ends:
        name = f"window-{end:g}s"
        if res.ok:
            window = retimed(cfg, end_time=end, window=length)
            dirs.append((f"averaged {end - length:g}-{end:g} s", post_results.window_results(res.directory, window,
                                                                                 Path(folder) / name)))
            entries.append((name, "done", "", _results_of(dirs[-1][1])))
        else:
            entries.append((name, res.status, res.reason, {}))
        extra.append({"n_cells": ogrid(cfg.mesh).n_cells, "end_time_s": end})
    last = entries[-1][3]
    reference = (last["summary"], last["profiles"]) if last else None
    paths = [_write_convergence(folder, _convergence_lines(entries, reference, extra)),
             write_study_record(folder, "time", preset, [PlannedRun(f"window-{end:g}s", cfg, (),
                                                                    f"averaged {end - length:g}-{end:g} s")
                                                         for end in ends])]
    if dirs:
        title = (f"Time study: C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s, d {cfg.dp * 1e3:g} mm (preset {preset})")
        paths += plots.compare_runs(Path(folder) / "figures", "time-study", title, dirs,
                                    parameter=("end of the averaging window (s)", ends[:len(dirs)]))
    return _read_convergence(folder), paths


def _read_convergence(folder: Path) -> list[dict]:
    with open(Path(folder) / "convergence.csv") as f:
        return list(csv.DictReader(f))
