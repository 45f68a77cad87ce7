"""The turbulence-modulation study: Crowe's sources off, on with each Re_p
reading (docs/models.md, Turbulence modulation), and water alone at the
same U_f, for one case or for each of several Table 2 rows."""
from __future__ import annotations

from pathlib import Path

from .. import plots
from ..config import TABLE2, ConfigError, make_config
from ..verdicts import (U_RMS_RINGS, WATER_RUN, area_mean_q, change, collision_q, finished_runs, greater, is_water_run,
                        window_problems, pm_of, pressure_q, profile_q, profiles_of, study_record, summary_of, trend,
                        water_of, without_results)
from .base import PlannedRun, RunResult, Study, Verdicts, case_of, case_options, finished, rows_of, \
    run_plan, timing_options, water_run, write_study_record, write_summary


# The modulation study's sets (docs/models.md, Turbulence modulation): name,
# Crowe's sources on, the slip of their Re_p and |u - v|^2, label; water
# alone at the same U_f is planned beside them
MODULATION_STUDY_SETS = (
    ("modulation-off", False, "instantaneous", "modulation off"),
    ("modulation-on", True, "instantaneous", "modulation on, instantaneous slip"),
    ("modulation-on-mean-slip", True, "mean", "modulation on, mean slip"),
)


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
        plan.append(water_run(preset, uf, dp, name, n_procs, end_time, window, dem_loop))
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
    water = [r for r in results if is_water_run(r.run.name) and r.ok]
    for row in rows or [None]:
        runs = [r for r in results if r.ok and not is_water_run(r.run.name)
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


MODULATION_SETS = ("modulation-on", "modulation-on-mean-slip")


def _modulation_cases(folder: Path) -> list[tuple[str, str]]:
    """(prefix of the case's run names, its title): "" for a one-case study,
    rowN- for each row of a study over Table 2 rows (study.json)."""
    record = study_record(folder)
    rows = record.get("rows") or []
    return [(f"row{row}-", f"row {row}: ") for row in rows] or [("", "")]


def modulation_checks(folder: Path) -> list[tuple[str, str, str]]:
    """What Crowe's modulation (docs/models.md, Turbulence modulation) changes,
    for each case and each Re_p reading: each quantity on against off, and
    u_RMS against water alone, with whether the difference exceeds SIGMAS
    combined standard errors.  Over Table 2 rows 1-3, whether u_RMS falls
    with C_v for each reading: the paper's conclusion 2 (docs/models.md, What
    the paper concludes) needs it to."""
    lines = finished_runs(folder)
    checks = []
    data = {name: (summary_of(folder / name), profiles_of(folder / name)) for name in lines}
    problems = window_problems({f"run {name}": s for name, (s, _) in data.items() if not is_water_run(name)})
    if problems:
        return [("modulation comparison", problems, "inconclusive")]

    def compare(what, a_name, b_name, get, unit="", words=("higher", "lower")):
        a, b = get(*data[a_name]), get(*data[b_name])
        verdict = {"shown": words[0], "contradicted": words[1]}.get(greater(a, b), "same within the noise")
        return (what, f"{pm_of(a, unit)} against {pm_of(b, unit)} "
                      f"({change(a, b)})", verdict)

    for prefix, title in _modulation_cases(folder):
        off = prefix + "modulation-off"
        ons = [prefix + name for name in MODULATION_SETS if prefix + name in lines]
        if off not in lines or not ons:
            checks.append((f"{title}modulation on against off",
                           without_results(folder, [off] + [prefix + name for name in MODULATION_SETS]), "inconclusive"))
            continue
        water = water_of(lines, float(lines[off]["uf_m_s"]))
        for name in [off] + ons:
            label = name[len(prefix):]
            for ring, get in U_RMS_RINGS:
                if water:
                    checks.append(compare(f"{title}u_RMS ({ring}), {label} against water alone", name, water,
                                          lambda s, p, get=get: get(p), " m/s"))
        for on in ons:
            label = on[len(prefix):]
            for what, get, unit in (
                    ("u_RMS (area mean)", lambda s, p: area_mean_q(p, "u_rms_m_s"), " m/s"),
                    ("solids fraction at the centre ring", lambda s, p: profile_q(p, "alpha_p", 0), ""),
                    ("water axial velocity at the centre ring", lambda s, p: profile_q(p, "Uz_fluid_m_s", 0), " m/s"),
                    ("particle axial velocity (area mean)", lambda s, p: area_mean_q(p, "Uz_particle_m_s"), " m/s"),
                    ("I_total", lambda s, p: pressure_q(s, "I_total"), ""),
                    ("particle-particle collisions", lambda s, p: collision_q(s, "pp_window"), " /s"),
                    ("particle-wall collisions", lambda s, p: collision_q(s, "pw_window"), " /s")):
                checks.append(compare(f"{title}{what}, {label} against off", on, off, get, unit,
                                      ("higher with modulation", "lower with modulation")))
    cases = _modulation_cases(folder)
    if len(cases) > 1:
        for name in ("modulation-off",) + MODULATION_SETS:
            runs = [prefix + name for prefix, _ in cases]
            what = f"u_RMS (area mean) falls with C_v, {name} (" + " → ".join(
                f"C_v {float(lines[r]['cv']) * 100:g} %" if r in lines else r for r in runs) + ")"
            if not all(r in lines for r in runs):
                checks.append((what, without_results(folder, runs), "inconclusive"))
                continue
            values = [area_mean_q(data[r][1], "u_rms_m_s") for r in runs]
            checks.append((what, " → ".join(pm_of(q) for q in values) + " m/s",
                           trend(values, rising=False)))
    return checks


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
    lambda folder, record, results: modulation_figures(folder, record["preset"], results, record.get("rows") or None),
    named_by_rows=True,
    verdicts=Verdicts("Turbulence modulation study",
                      "What the modulation changes (each reading against off, and against water)",
                      ("quantity", "these results", "difference"), modulation_checks, shapes=True))
