"""`run-case report DIR`: a Markdown report (report.md beside its PNG figures)
of one run, or of a study folder: for a study with a summary.csv (Table 2,
lift, modulation) the checks its module registers (Study.verdicts: the
paper's conclusions, docs/models.md, What the paper concludes, against the
numbers); for one that sets each run against the last, its convergence
table.  A trend counts as shown when each step of it exceeds twice the
combined standard error, as contradicted when a step goes the other way by
that much, and as inconclusive otherwise (pycase.verdicts).  Nothing in the
verdicts is written by hand.
"""
from __future__ import annotations

import csv
import math
from pathlib import Path

from .atomic import atomic_write
from .casegen import read_config
from .post.results import IMPACT_BANDS_M_S, MID_RADIUS
from .studies import AGAINST_THE_LAST, STUDIES
from .verdicts import (P_SIGMAS, SIGMAS, bead_centre_table, figure_links, impact_table, markdown_table, pm, pm_of, quantity, shape_table,
                       status_words, study_record, summary_of)

# A convergence study's heading and the reference its runs are set against
# (the plan's last run), by its study.json's kind: the studies of
# studies.AGAINST_THE_LAST and the time study; folders written before
# study.json existed are told by their first run's name
CONVERGENCE_KINDS = {"time": ("Simulated-time", "the longest time"),
                     **{s.kind: (s.heading, s.reference) for s in AGAINST_THE_LAST.values()}}
CONVERGENCE_RUN_PREFIXES = (("mesh", "mesh"), ("dt-", "coupling"), ("dem-", "loop"))


# A study's summary.csv as the report shows it: column head (with its unit),
# the column, and how the value is written (the error's column beside it)
SUMMARY_TABLE = (
    ("row", "row", None), ("run", "run", None), ("status", "status", status_words),
    ("C_v (%)", "cv", lambda v: f"{float(v) * 100:g}"), ("U_f (m/s)", "uf_m_s", lambda v: f"{float(v):g}"),
    ("d (mm)", "dp_mm", lambda v: f"{float(v):g}"), ("lift", "lift", None), ("lift slip", "lift_slip", None),
    ("modulation", "turbulence_modulation", None), ("modulation slip", "modulation_slip", None),
    ("I_total (–)", "I_total", "stderr"), ("I_excess (–)", "I_excess", "stderr"),
    ("pp (1/s)", "pp_window_per_s", "stderr"), ("pw (1/s)", "pw_window_per_s", "stderr"),
    ("pp impacts (1/s)", "pp_window_impacts_per_s", "stderr"), ("pw impacts (1/s)", "pw_window_impacts_per_s", "stderr"),
)


# What the table's collision columns count, and which of them the paper's
# figures do (docs/models.md, What a collision is)
COLLISION_COLUMNS = (
    "pp, pw: the contacts that begin in the collision window (z = 1.7–2.2 m) per second, between two beads "
    "and between a bead and the wall, whatever their speed: what the paper's collision figures count (EDEM's "
    "collisions, one for each complete impact however long it lasts). pp impacts, pw impacts: those of them "
    "faster than a bead rebounding in water (normal speed at an impact Stokes number of 10).")


def _summary_table(table: list[dict]) -> tuple[list[str], list[list[str]]]:
    def cell(line, key, how):
        v = line.get(key, "")
        if v in (None, "") or how is None:
            return v or ""
        if how == "stderr":
            return pm_of(quantity(v, line.get(f"{key}_stderr")))
        return how(v)

    return ([head for head, _, _ in SUMMARY_TABLE],
            [[cell(line, key, how) for _, key, how in SUMMARY_TABLE] for line in table])


def _cost_rows(table: list[dict]) -> list[list[str]]:
    """convergence.csv's solver times as the report's cost table (the
    reference is the last line)."""
    def seconds(line):
        return float(line["solver_cpu_s"]) if line.get("solver_cpu_s") not in (None, "") else math.nan

    reference = seconds(table[-1])
    rows = []
    for line in table:
        cpu = seconds(line)
        iterations = f"{float(line['p_iterations_per_step']):.1f}" if line.get("p_iterations_per_step") else ""
        if not math.isfinite(cpu):
            rows.append([line["run"], "", "", "", iterations])
            continue
        ratio = f"{cpu / reference:.3f}" if math.isfinite(reference) and reference > 0 else ""
        rows.append([line["run"], f"{cpu:.0f}", f"{cpu / float(line['end_time_s']):.0f}", ratio, iterations])
    return rows


def _windows_line(folder: Path, table: list[dict]) -> list[str]:
    """Which window each finished run of a study is averaged over: one
    sentence when all share it, each window with its runs when a run was
    continued to a later end time (Run.finished takes such a run as the
    study's own)."""
    windows: dict[tuple, list[str]] = {}
    for name in dict.fromkeys(line["run"] for line in table if line["status"] in ("done", "skipped")):
        summary = summary_of(folder / name)
        key = (*summary["averaging_window_s"], summary["simulated_time_s"])
        windows.setdefault(key, []).append(name)
    if not windows:
        return []
    if len(windows) == 1:
        (lo, hi, end), = windows
        return [f"Every run is averaged over {lo:g}–{hi:g} s of its {end:g} s.", ""]
    parts = [f"{', '.join(names)} over {lo:g}–{hi:g} s of {end:g} s" for (lo, hi, end), names in windows.items()]
    return ["The runs' averaging windows differ: " + "; ".join(parts) + ". A run continued to a later end time "
            "(`run-case run --resume RUN_DIR --end-time S`, e.g. one still filling at the profile plane over its "
            "planned window) is averaged over its own window.", ""]


def _wall_rows(table: list[dict]) -> list[list[str]]:
    """summary.csv's solver times as the report's cost table: one line per
    run (a run shared by Table 2 rows once)."""
    rows, seen = [], set()
    for line in table:
        if line["run"] in seen or line.get("solver_wall_s") in (None, ""):
            continue
        seen.add(line["run"])
        wall, simulated = float(line["solver_wall_s"]), float(line["simulated_time_s"])
        cpu = float(line["solver_cpu_s"]) if line.get("solver_cpu_s") else math.nan
        rows.append([line["run"], line["n_procs"], f"{wall:.0f}", f"{wall / 3600:.2f}",
                     f"{wall / simulated:.0f}", f"{cpu:.0f}" if math.isfinite(cpu) else ""])
    return rows


def _convergence_row(line: dict) -> list[str]:
    """A convergence.csv line as the report shows it: differences in % with
    their errors, profiles with their p over the rings; blank where the line
    has none (a run not finished, or no reference yet)."""
    def number(key, fmt):
        return format(float(line[key]), fmt) if line.get(key) not in (None, "") else ""

    def percent(key):  # two decimals below 1 %: the velocities differ by hundredths of a percent
        v = float(line[key]) if line.get(key) not in (None, "") else math.nan
        return "" if not math.isfinite(v) else f"{100 * v:.1f} %" if abs(v) >= 0.01 else f"{100 * v:.2f} %"

    def difference(name, with_p=False):
        d = percent(f"d_{name}")
        if not d:
            return ""
        p = number(f"p_{name}", ".2g") if with_p else ""
        return f"{d} ± {percent(f'd_{name}_stderr')}" + (f" (p {p})" if p else "")

    i_total = number("I_total", ".4f")
    return [line["run"], status_words(line["status"]), line.get("n_cells", ""), line.get("dt_cfd_s", ""), line.get("end_time_s", ""),
            line.get("averaging_window_s", ""), f"{i_total} ± {number('I_total_stderr', '.4f')}" if i_total else "",
            difference("I_total"), difference("alpha_p", True), difference("alpha_p_mean"),
            difference("Uz_fluid_m_s", True), difference("Uz_particle_m_s", True), difference("u_rms_m_s", True),
            difference("pp_window_per_s"), difference("pw_window_per_s"),
            line.get("within_paper_3_percent", ""), line.get("verdict", "")]


def _momentum_row(line: dict) -> list[str]:
    """A convergence.csv line's momentum columns (studies.MOMENTUM_COLUMNS) as the report shows them."""
    def number(key):
        return float(line[key]) if line.get(key) not in (None, "") else None

    return [line["run"], pm(number("frictional_gradient_Pa_m"), number("frictional_gradient_Pa_m_stderr")),
            pm(number("tau_w_Pa"), number("tau_w_Pa_stderr")), pm(number("momentum_residual_fraction"), None),
            pm(number("in_situ_solids_fraction"), None), pm(number("mean_slip_velocity_m_s"), None)]


def _table_section(heading: str, text: str, header: list[str], rows: list[list[str]]) -> list[str]:
    """A report section: its heading, the paragraph that says what the table
    holds, and the table."""
    return [f"## {heading}", "", text, ""] + markdown_table(header, rows) + [""]


def models_line(cfg) -> str:
    """The run's model choices and readings (docs/models.md), so that runs
    differing in them are told apart from their reports."""
    smoothing = f"{cfg.smoothing_width:g} d_p" if cfg.smoothing_width else "none"
    loop = f"{cfg.dem_loop} (wall {cfg.flat_wall})" if cfg.dem_loop == "flat" else cfg.dem_loop
    modulation = f"on (slip {cfg.modulation_slip})" if cfg.turbulence_modulation else "off"
    return (f"Models: lift {cfg.lift} (slip {cfg.lift_slip}, Loth spin {cfg.loth_spin}); modulation {modulation}; "
            f"pressure-gradient force {cfg.pressure_gradient}; volume spread {cfg.volume_spread}, smoothing "
            f"{smoothing}; DEM loop {loop}; wall function {cfg.wall_function}")


def report(path: Path) -> Path:
    """Write report.md for a run directory or a study folder; return its path."""
    path = Path(path)
    lines: list[str] = []
    if (path / "case.json").exists():
        s = summary_of(path)
        inputs, p = s["inputs"], s["pressure"]
        lines += [f"# Run {path.name}", "",
                  f"C_v {inputs['cv'] * 100:g} %, U_f {inputs['uf_m_s']:g} m/s, d {inputs['dp_m'] * 1e3:g} mm, "
                  f"preset {inputs['preset']}; simulated {s['simulated_time_s']:g} s, averaged over "
                  f"{s['averaging_window_s'][0]:g}–{s['averaging_window_s'][1]:g} s; commit {s.get('git_commit')}", "",
                  models_line(read_config(path)), ""]
        c = s.get("collisions") or {}
        m = s.get("momentum_balance") or {}

        def value(group, key, unit=""):
            return pm(group.get(key), group.get(f"{key}_stderr"), unit)

        rows = [["static pressure drop Δp", value(p, "dp_Pa", " Pa")],
                ["I_total = Δp/(ρ g ΔL) (–)", value(p, "I_total")],
                ["I_excess, the water column removed (–)", value(p, "I_excess")],
                ["particles injected / in the pipe", f"{s['particles']['injected']} / {s['particles']['in_pipe']}"]]
        if m:
            rows += [["frictional pressure gradient", value(m, "frictional_gradient_Pa_m", " Pa/m")],
                     ["wall shear stress τ_w", value(s, "tau_w_Pa", " Pa")],
                     ["momentum balance residual / pressure force (–)",
                      pm(s.get("momentum_residual_fraction"), None)]]
        if inputs["cv"] > 0:  # water alone has no solids and no slip
            rows += [["in-situ solids fraction at the profile plane (–)",
                      pm(s.get("in_situ_solids_fraction_profile_plane"), None)],
                     ["mean slip velocity over the beads", pm(s.get("mean_slip_velocity_m_s"), None, " m/s")]]
        if c:
            rows += [["particle-particle collisions in the window", value(c, "pp_window_per_s", " 1/s")],
                     ["particle-wall collisions in the window", value(c, "pw_window_per_s", " 1/s")]]
            if "pp_window_impacts_per_s" in c:  # docs/models.md, Contacts: What a collision is
                speed = f"{c['impact_speed_m_s'] * 1e3:.3g} mm/s"
                rows += [[f"particle-particle impacts above {speed}", value(c, "pp_window_impacts_per_s", " 1/s")],
                         [f"particle-wall impacts above {speed}", value(c, "pw_window_impacts_per_s", " 1/s")]]
        wall = s.get("wall_time_s") or {}
        if wall.get("solver_clock_time_s") is not None:  # runs post-processed before it have none
            rows += [[f"solver wall time, {inputs['n_procs']} process(es), all sittings",
                      f"{wall['solver_clock_time_s']:.0f} s ({wall['solver_clock_time_s'] / 3600:.2f} h)"]]
        lines += markdown_table(["quantity", "value ± standard error"], rows) + [""]
        # report.md lies in results/, beside figures/: the links start there
        lines += figure_links(path / "results" / "figures", path / "results")
        out = path / "results" / "report.md"
    elif (path / "summary.csv").exists():
        with open(path / "summary.csv") as f:
            table = list(csv.DictReader(f))
        # study.json names the study; folders written before it existed are told by their runs' names
        study = study_record(path).get("study") or (
            "table2" if any(line["row"] for line in table) else
            "modulation" if all(line["run"].startswith("modulation-") for line in table) else "lift")
        verdicts = next(s.verdicts for s in STUDIES.values() if s.kind == study and s.verdicts is not None)
        title, heading, columns, checks = verdicts.title, verdicts.heading, list(verdicts.columns), verdicts.checks(path)
        lines += [f"# {title}: {path.name}", "",
                  f"SIGMAS = {SIGMAS:g}: a step of a trend counts when it exceeds {SIGMAS:g} combined standard "
                  "errors (batch means).", ""]
        lines += _windows_line(path, table)
        lines += markdown_table(*_summary_table(table)) + [""]
        lines += [COLLISION_COLUMNS, ""]
        if verdicts.shapes:
            lines += ["## Where the solids sit, how they collide, how turbulent the water is", "",
                      "α_p centre / wall: the centre ring's solids fraction over the wall ring's (> 1: a centre "
                      "peak). The peak ring's r/R has the spread of the peak over profiles drawn within the rings' "
                      "errors. u_RMS = √(2k/3) on the rings; in brackets its change against water alone at the same "
                      f"U_f. The mid-radius ring is the one nearest r/R = {MID_RADIUS:g}.", ""]
            lines += shape_table(path) + [""]
            beads = bead_centre_table(path)
            if beads:
                lines += ["### Where the bead centres are", "",
                          "The bead centres in the slab round the profile plane at each sample of the averaging "
                          "window, counted in the same equal-area rings, each ring's count over the mean ring's: 1 "
                          "everywhere for beads spread evenly over the section (docs/run-directory.md, "
                          "bead_centres). Unlike α_p it does not depend on how a bead's volume reaches the cells. "
                          "No centre lies in the wall ring when it is thinner than a bead radius.", ""] + beads + [""]
            impacts = impact_table(path)
            if impacts:
                lines += ["### Contacts by normal impact speed", "",
                          "The contact starts in the collision window over the averaging window, split by the "
                          "normal speed at which the two surfaces met (docs/models.md, Contacts: What a collision "
                          "is): below a few cm/s beads resting, rolling or chattering on the wall or on each other, "
                          f"above {IMPACT_BANDS_M_S[-1]:g} m/s hard impacts. Standard errors from batch means of the "
                          "0.05 s intervals.",
                          ""] + impacts + [""]
        lines += [f"## {heading}", ""]
        lines += markdown_table(columns, [list(c) for c in checks]) + [""]
        if verdicts.beside is not None:
            lines += verdicts.beside(path)
        if any(line.get("solver_wall_s") for line in table):  # studies written before the column have none
            lines += _table_section(
                "Cost", "Each run's solver wall time: OpenFOAM's ClockTime summed over the run's sittings (the time "
                "between them left out, but not a pause within one, e.g. by SIGSTOP, nor the time the "
                "cores were shared with other work), per simulated second, and the first process's CPU "
                "time (ExecutionTime, summed the same way; a pause adds nothing to it). A wall time holds "
                "for the machine it ran on; a run resumed on another machine mixes two machines' speeds.",
                ["run", "processes", "solver wall time (s)", "(h)", "per simulated second (s/s)", "solver CPU time (s)"],
                _wall_rows(table))
        lines += figure_links(path / "figures", path)
        out = path / "report.md"
    elif (path / "convergence.csv").exists():
        with open(path / "convergence.csv") as f:
            table = list(csv.DictReader(f))
        first = table[0]["run"] if table else ""
        kind = study_record(path).get("study") or next(
            (k for prefix, k in CONVERGENCE_RUN_PREFIXES if first.startswith(prefix)), "time")
        heading, reference = CONVERGENCE_KINDS[kind]
        lines += [f"# {heading} study: {path.name}", "",
                  f"Each run against the last ({reference}), signed, the run's less the reference's: the "
                  "difference largest in size over the rings of each profile relative to the reference "
                  "profile's largest value, of the "
                  "area-mean alpha_p (d_alpha_p_mean), of I and of the collision rates in the pressure window "
                  "(pp, pw) relative to the reference's, with the combined standard error on the same scale. "
                  "The paper reports differences below 3 % for the profiles and I (the paper's < 3 %). "
                  "The verdict splits the differences of 3 % or more "
                  f"into those beyond {SIGMAS:g} combined standard errors (the mesh or the time resolved) and "
                  "those within them (the noise is as large: inconclusive, a longer window would tell). A "
                  "profile is judged over all its rings, not by its largest ring difference: p_<profile> is the "
                  "chance that noise alone gives differences as large (chi-square of the rings' differences "
                  f"in their errors), and it differs when p is below {P_SIGMAS:.2%}, the chance of a normal "
                  f"error beyond {SIGMAS:g} sigma.", ""]
        header = ["run", "status", "cells", "CFD step (s)", "end (s)", "window (s)", "I_total", "d I_total", "d α_p (ring)",
                  "d α_p (area mean)", "d water U_z", "d particle U_z", "d u_RMS", "d pp /s", "d pw /s",
                  "the paper's < 3 %", "verdict"]
        lines += markdown_table(header, [_convergence_row(line) for line in table]) + [""]
        if any(line.get("tau_w_Pa") for line in table):  # studies written before the momentum columns have none
            lines += _table_section(
                "Momentum", "Each run's momentum balance over its window (docs/models.md, Momentum coupling and the "
                "pressure drop): the frictional gradient, (pressure force − water column − the solids' "
                "buoyant weight)/(A L), the wall shear τ_w, the balance's residual as a fraction of the "
                "pressure force, the in-situ solids fraction at the profile plane and the mean slip "
                "over the beads (water less particle U_z in each ring, weighted by the ring's solids fraction).",
                ["run", "frictional gradient (Pa/m)", "τ_w (Pa)", "residual / pressure force", "in-situ α_p",
                 "mean slip (m/s)"], [_momentum_row(line) for line in table])
        if any(line.get("solver_cpu_s") for line in table):  # studies written before the column have none
            lines += _table_section(
                "Cost", "Each run's solver time: OpenFOAM's ExecutionTime (CPU seconds of the solver process, summed "
                "over the run's starts), per simulated second, and against the reference run's. It compares "
                "runs that ran alike (one process each, on the same machine); a run resumed on another "
                "machine mixes two machines' speeds. The pressure solves' iterations a step over the "
                "averaging window (V-cycles for GAMG) are the solver's work whatever the machine's speed.",
                ["run", "solver CPU time (s)", "per simulated second (s/s)", "against the reference",
                 "pressure iterations a step"], _cost_rows(table))
        lines += ["The full numbers are in convergence.csv.", ""]
        lines += figure_links(path / "figures", path)
        out = path / "report.md"
    elif (own := next((s for s in STUDIES.values() if s.report is not None and (path / s.table).exists()),
                      None)) is not None:
        lines += own.report(path)
        out = path / "report.md"
    else:
        tables = ", ".join(dict.fromkeys(["summary.csv", "convergence.csv"]
                                         + [s.table for s in STUDIES.values() if s.report is not None]))
        raise FileNotFoundError(f"{path} is neither a run directory (case.json) nor a study folder ({tables})")
    atomic_write(out, "\n".join(lines) + "\n")
    return out
