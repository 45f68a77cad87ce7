"""Studies that set each run of one case against a reference run, as the
mesh study sets each mesh against the finest: the differences of the
profiles, of I and of the collision rates with their errors, the verdict
against the paper's 3 % (convergence.csv), and `AgainstTheLast`, from which
such a study's module makes its registration (`against_study`).
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import plots
from ..config import CaseConfig
from ..mesh import ogrid
from ..post.results import area_mean
from ..verdicts import P_SIGMAS, SIGMAS
from .base import PlannedRun, RunResult, Study, case_of, case_options, case_title, results_of, run_plan, \
    timing_options, write_csv, write_study_record


PAPER_DIFFERENCE = 0.03  # the paper: profiles and I differ by less than 3 % between meshes
PROFILES = ("alpha_p", "Uz_fluid_m_s", "Uz_particle_m_s", "u_rms_m_s")
# How often particles collide, in the pressure window (summary.json collisions)
COLLISION_RATES = ("pp_window_per_s", "pw_window_per_s")


def relative_differences(run: tuple[dict, dict], reference: tuple[dict, dict]) -> dict:
    """How far a run's results lie from the reference run's, signed (the
    run's less the reference's, so a fall is negative): the difference at the
    ring where it is largest in size, of each profile, relative to the
    reference profile's largest magnitude (with the combined standard error
    at that ring on the same scale: a difference below it is noise, not the
    mesh), of the area-mean alpha_p relative to the reference's, and of
    I_total and I_excess, and of the collision rates, relative to the
    reference's, with theirs.  For each profile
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
            out[f"d_{name}"], out[f"d_{name}_stderr"] = float((a[i] - b[i]) / scale), float(errors[i] / scale)
        judged = both & (errors > 0)
        out[f"p_{name}"] = (float(chi2.sf(np.sum(((a - b)[judged] / errors[judged]) ** 2), judged.sum()))
                            if judged.any() else math.nan)
    # The area-mean solids fraction at the plane
    (m, m_err), (m_ref, m_ref_err) = (area_mean(p["alpha_p"], p.get("alpha_p_stderr")) for p in (prof, ref_prof))
    out["d_alpha_p_mean"] = (m - m_ref) / m_ref if m_ref > 0 else math.nan
    out["d_alpha_p_mean_stderr"] = math.hypot(m_err, m_ref_err) / m_ref if m_ref > 0 else math.nan
    # The scalars: I (summary pressure) and the collision rates (summary
    # collisions), each relative to the reference's, errors combined
    for group, keys in (("pressure", ("I_total", "I_excess")), ("collisions", COLLISION_RATES)):
        p, q = summary.get(group, {}), ref.get(group, {})
        for key in keys:
            known = p.get(key) is not None and bool(q.get(key))
            out[f"d_{key}"] = (p[key] - q[key]) / abs(q[key]) if known else math.nan
            out[f"d_{key}_stderr"] = (math.hypot(p.get(f"{key}_stderr") or 0.0, q.get(f"{key}_stderr") or 0.0)
                                      / abs(q[key]) if known else math.nan)
    return out


# Each run's momentum balance beside its differences (momentum_columns)
MOMENTUM_COLUMNS = ("frictional_gradient_Pa_m", "frictional_gradient_Pa_m_stderr", "tau_w_Pa", "tau_w_Pa_stderr",
                    "momentum_residual_fraction", "in_situ_solids_fraction", "mean_slip_velocity_m_s")
CONVERGENCE_COLUMNS = ["run", "status", "reason", "n_cells", "dt_cfd_s", "end_time_s", "averaging_window_s", "I_total",
                       "I_total_stderr", "I_excess", "d_I_total", "d_I_total_stderr", "d_I_excess",
                       "d_I_excess_stderr", "d_alpha_p", "d_alpha_p_stderr", "d_alpha_p_mean",
                       "d_alpha_p_mean_stderr", "d_Uz_fluid_m_s",
                       "d_Uz_fluid_m_s_stderr", "d_Uz_particle_m_s", "d_Uz_particle_m_s_stderr", "d_u_rms_m_s",
                       "d_u_rms_m_s_stderr", "d_pp_window_per_s", "d_pp_window_per_s_stderr",
                       "d_pw_window_per_s", "d_pw_window_per_s_stderr", "p_alpha_p", "p_Uz_fluid_m_s",
                       "p_Uz_particle_m_s", "p_u_rms_m_s", *MOMENTUM_COLUMNS, "solver_cpu_s", "p_iterations_per_step",
                       "within_paper_3_percent", "verdict"]


def write_convergence(folder: Path, lines: list[dict]) -> Path:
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
             if math.isfinite(diff.get(f"d_{k}", math.nan)) and abs(diff[f"d_{k}"]) >= PAPER_DIFFERENCE]
    if not above:
        return "below 3 %"

    def beyond_noise(k, d, e):
        p = diff.get(f"p_{k}", math.nan)
        return p < P_SIGMAS if math.isfinite(p) else abs(d) > SIGMAS * e

    def text(k, d, e):
        p = diff.get(f"p_{k}", math.nan)
        return f"{k} {d:.1%} ± {e:.1%}" + (f" (p {p:.2g})" if math.isfinite(p) else "")

    parts = []
    for label, beyond in (("differs", True), ("within noise", False)):
        names = [text(k, d, e) for k, d, e in above if beyond_noise(k, d, e) == beyond]
        if names:
            parts.append(f"{label}: {', '.join(names)}")
    return "; ".join(parts)


def convergence_lines(entries: list[tuple[str, str, str, dict]], reference: tuple[dict, dict] | None,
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
            line.update(momentum_columns(s))
            # the solver's own ExecutionTime (CPU seconds) summed over the run's starts
            line["solver_cpu_s"] = (s.get("wall_time_s") or {}).get("solver_execution_time_s")
            # the pressure solves' iterations a step over the window: the solver's work, whatever
            # the machine's speed when the run ran (runs post-processed before it have none)
            line["p_iterations_per_step"] = (s.get("fluid_cost") or {}).get("p_iterations_per_step")
            if reference is None:
                line["verdict"] = f"no reference yet: {entries[-1][0]} has not finished"
        if results and reference is not None and s is reference[0]:
            # no differences: the reference against itself is 0 exactly, not
            # 0 with the combined error of two independent runs
            line["verdict"] = "reference"
        elif results and reference is not None:
            diff = relative_differences((s, results["profiles"]), reference)
            line.update(diff)
            worst = [abs(diff[f"d_{k}"]) for k in PAPER_JUDGED if math.isfinite(diff[f"d_{k}"])]
            line["within_paper_3_percent"] = "yes" if worst and max(worst) < PAPER_DIFFERENCE else "no"
            line["verdict"] = convergence_verdict(diff)
        lines.append(line)
    return lines


def momentum_columns(summary: dict) -> dict:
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


def read_convergence(folder: Path) -> list[dict]:
    with open(Path(folder) / "convergence.csv") as f:
        return list(csv.DictReader(f))


@dataclass(frozen=True)
class AgainstTheLast:
    """A study of one case run several ways, each run set against the plan's
    last (the reference), as the mesh study sets each mesh against the
    finest: convergence.csv, study.json and figures.  A new study of this
    kind is a module of this package with its plan function, AGAINST = this
    and STUDY = against_study(AGAINST), listed in studies.__init__; the CLI's
    subcommand and the report's heading come from it."""
    command: str  # run-case <command>
    kind: str  # study.json's "study"
    help: str
    heading: str  # the report's "# <heading> study"; the figures' title
    reference: str  # what the last run is, in the report's words
    plan: object  # (preset, **case) -> list[PlannedRun], the reference last
    parameter: tuple[str, object] | None = None  # the figures' axis: label, value of a run's config (None: a choice)
    dem_loop_option: bool = True  # takes --dem-loop for all its runs (not the loop study, which runs both)

    examples: str = ""  # the --help examples, one per line


def against_the_last(study: AgainstTheLast, preset: str, folder: Path, jobs: int = 1, n_procs: int | None = None,
                     quiet: bool = False, log=print, **case) -> tuple[list[dict], list[Path]]:
    """Run `study` on one case and set each run against the last
    (convergence.csv with each run's momentum balance, study.json, figures);
    returns convergence.csv's lines and the paths written."""
    plan = study.plan(preset, n_procs=n_procs, **case)
    return each_against_the_last(plan, folder, jobs, quiet, log, study, against_title(study, plan[-1].cfg))


def each_against_the_last(plan: list[PlannedRun], folder: Path, jobs: int, quiet: bool, log,
                           study: "AgainstTheLast", title: str) -> tuple[list[dict], list[Path]]:
    """Run a plan whose last run is the reference, compare each run with it
    (convergence.csv) and draw them side by side against the study's
    parameter (its axis label and a function of a run's config; None: a
    choice, not a number, so no figure of I against it)."""
    results = run_plan(plan, folder, jobs, quiet, log)
    done = {r.run.name: results_of(r.directory) for r in results if r.ok}
    last = done.get(plan[-1].name)
    reference = (last["summary"], last["profiles"]) if last else None
    entries = [(r.run.name, r.status, r.reason, done.get(r.run.name, {})) for r in results]
    extra = [{"n_cells": ogrid(r.run.cfg.mesh).n_cells, "dt_cfd_s": r.run.cfg.timing.dt_cfd,
              "end_time_s": r.run.cfg.timing.end_time} for r in results]
    paths = [write_convergence(folder, convergence_lines(entries, reference, extra)),
             write_study_record(folder, study.kind, plan[-1].cfg.preset, plan)]
    return read_convergence(folder), paths + against_figures(folder, study, title, results)


def against_figures(folder: Path, study: "AgainstTheLast", title: str, results: list[RunResult]) -> list[Path]:
    runs = [r for r in results if r.ok]
    if not runs:
        return []
    axis = None
    if study.parameter is not None:
        label, value_of = study.parameter
        axis = (label, [value_of(r.run.cfg) for r in runs])
    return plots.compare_runs(Path(folder) / "figures", study.command, title,
                              [(r.run.label, r.directory) for r in runs], parameter=axis)


def against_title(study: AgainstTheLast, cfg: CaseConfig) -> str:
    return f"{study.heading} study: {case_title(cfg)} (preset {cfg.preset}, DEM step {cfg.timing.dt_dem:g} s)"


def print_convergence(lines: list[dict], paths: list[Path]) -> int:
    """Each run's I and differences from the reference, and what was
    written; the exit code (1 when a run did not finish)."""
    for line in lines:
        if line["status"] in ("done", "skipped"):
            text = (f"run-case: {line['run']} ({line['n_cells']} cells, to {line['end_time_s']} s, averaged over "
                    f"{line['averaging_window_s']} s): I_total {float(line['I_total']):.4f} "
                    f"+- {float(line['I_total_stderr']):.4f}")
            if line["d_I_total"]:
                # blank where a difference could not be formed (e.g. no error over a window too short)
                pct = {k: (f"{float(line[f'd_{k}']):.1%} +- {float(line[f'd_{k}_stderr'] or 'nan'):.1%}"
                           if line[f"d_{k}"] else "n/a")
                       for k in ("alpha_p", "alpha_p_mean", "Uz_fluid_m_s", "I_total")}
                text += (f"; from the reference: alpha_p {pct['alpha_p']} (largest ring), {pct['alpha_p_mean']} "
                         f"(area mean), water U_z {pct['Uz_fluid_m_s']}, I_total {pct['I_total']}")
            print(f"{text}; {line['verdict']}")
        else:
            print(f"run-case: {line['run']}: {line['status']}: {line['reason']}")
    print("run-case: wrote " + ", ".join(str(p) for p in paths))
    return 0 if all(line["status"] in ("done", "skipped") for line in lines) else 1


def against_study(study: AgainstTheLast) -> Study:
    """The command of an AgainstTheLast study: one case (--case or
    C_v/U_f/d), timing, and its plan run against the last."""
    def add_options(parser) -> None:
        case_options(parser)
        timing_options(parser)

    def run(args, folder: Path) -> int:
        case = dict(case_of(args), end_time=args.end_time, window=args.window)
        if study.dem_loop_option:
            case["dem_loop"] = args.dem_loop
        return print_convergence(*against_the_last(study, args.preset, folder, jobs=args.jobs,
                                                   n_procs=args.n_procs, **case))

    def figures(folder: Path, record: dict, results: list[RunResult]) -> list[Path]:
        return against_figures(folder, study, against_title(study, results[-1].run.cfg), results) if results else []

    return Study(study.command, study.kind, study.help, study.examples, add_options, run, figures,
                 dem_loop_option=study.dem_loop_option, table="convergence.csv")
