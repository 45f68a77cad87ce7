"""The single-phase check: water alone at the paper's three conveying
velocities against Colebrook's friction, the log law and Nikuradse's
profiles (pycase.validation): single_phase.csv and its figure."""
from __future__ import annotations

import csv
from pathlib import Path

from .. import plots, validation
from ..config import WALL_FUNCTIONS, make_config
from ..mesh import ogrid
from ..verdicts import figure_links, markdown_table, pm_of, quantity, status_words
from .base import PlannedRun, Study, run_plan, write_csv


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


def single_phase_report(folder: Path) -> list[str]:
    """report.md's lines for a single-phase folder: single_phase.csv's
    comparisons as a table, and the figure."""
    with open(Path(folder) / "single_phase.csv") as f:
        table = list(csv.DictReader(f))

    def cell(line, key, fmt):
        return format(float(line[key]), fmt) if line.get(key) not in (None, "") else ""

    rows = [[line["run"], status_words(line["status"]), cell(line, "uf_m_s", "g"), cell(line, "Re", ".0f"),
             pm_of(quantity(line.get("frictional_gradient_Pa_m"), line.get("frictional_gradient_Pa_m_stderr"))),
             cell(line, "colebrook_gradient_Pa_m", ".0f"),
             f"{float(line['error_vs_colebrook']) * 100:+.1f} %" if line.get("error_vs_colebrook") else "",
             cell(line, "y_plus_first_cell", ".1f"), cell(line, "log_law_rms_u_plus", ".2f"),
             cell(line, "bulk_over_centre", ".3f"), cell(line, "bulk_over_centre_nikuradse", ".3f")]
            for line in table]
    return ([f"# Single-phase check: {Path(folder).name}", "",
             "Water alone against Colebrook's friction factor (the frictional gradient with its batch-means "
             "error), the log law (the first cell's y+, the rms deviation of u+ from it) and Nikuradse's "
             "bulk-to-centre velocity ratio.", ""]
            + markdown_table(["run", "status", "U_f (m/s)", "Re (–)", "frictional gradient (Pa/m)",
                              "Colebrook (Pa/m)", "against Colebrook", "first cell y+", "rms of u+ − log law",
                              "bulk / centre", "Nikuradse's"], rows)
            + ["", "The full numbers are in single_phase.csv.", ""]
            + figure_links(Path(folder) / "figures", Path(folder)))


def _add_options(parser) -> None:
    parser.add_argument("--wall-function", choices=list(WALL_FUNCTIONS),
                        help="k-epsilon wall treatment (default standard)")
    parser.add_argument("--end-time", type=float, metavar="S",
                        help=f"simulated time in s (default {SINGLE_PHASE_END_TIME:g})")


def _run(args, folder: Path) -> int:
    lines, paths = single_phase(args.preset, folder, args.wall_function, args.end_time, jobs=args.jobs,
                                n_procs=args.n_procs)
    for line in lines:
        if line["status"] not in ("done", "skipped"):
            print(f"run-case: {line['run']}: {line['status']}: {line['reason']}")
        else:
            print(f"run-case: U_f {line['uf_m_s']:g} m/s, Re {line['Re']:.0f}: frictional gradient "
                  f"{line['frictional_gradient_Pa_m']:.0f} Pa/m, Colebrook {line['colebrook_gradient_Pa_m']:.0f} "
                  f"({line['error_vs_colebrook'] * 100:+.1f} %), first cell y+ {line['y_plus_first_cell']:.1f}")
    print("run-case: wrote " + ", ".join(str(p) for p in paths))
    return 1 if any(line["status"] not in ("done", "skipped") for line in lines) else 0


STUDY = Study(
    "single-phase", "single-phase", "water alone at 1.5, 3 and 4.5 m/s against Colebrook and the log law",
    """  run-case single-phase --preset paper --jobs 2 --np 1
  run-case single-phase --preset quick --wall-function spalding
""", _add_options, _run, dem_loop_option=False, table="single_phase.csv", report=single_phase_report,
    option_defaults={"wall_function": "standard"},
    folder_name=lambda args: f"single-phase-{args.preset}-{args.wall_function}")
