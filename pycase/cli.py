"""`run-case`: build, run and post-process denseParticleFoamLoth pipe cases.

Units on the command line are the paper's Table 2 units (C_v in %, U_f in
m/s, d in mm); case.json and every result file are SI.
"""
from __future__ import annotations

import argparse
import json
import sys
from importlib import metadata
from pathlib import Path

from . import bench, foamenv, liftmap, models, publish, report, runner, slurm, studies
from .casegen import disk_estimate, git_commit, read_config
from .config import LIFT_MODELS, LOTH_SPIN_READINGS, PRESETS, SLIP_READINGS, DEM_LOOPS, FLAT_WALLS, PRESSURE_GRADIENT_FORCES, VOLUME_SPREADS, WALL_FUNCTIONS, ConfigError, load_config_file, make_config, retimed
from .models import MODELS
from .run import Run
from .timedirs import is_finished, published_only
from .verdicts import study_record
from .studies.base import case_of, case_options, timing_options


def _slurm_options(parser) -> None:
    """A study's runs as Slurm jobs instead of here (pycase/slurm.py, docs/clusters.md)."""
    group = parser.add_argument_group("Slurm (docs/clusters.md)")
    group.add_argument("--slurm", action="store_true",
                       help="write the study's runs and submit each as a Slurm batch job (requeued at its time "
                            "limit until its run finishes), then a job after them for the summary and report")
    group.add_argument("--time-limit", default=slurm.SlurmOptions.time_limit, metavar="TIME",
                       help="each job's time limit, in sbatch's formats (default %(default)s)")
    group.add_argument("--stop-before", type=int, default=slurm.SlurmOptions.stop_before, metavar="S",
                       help="seconds before the time limit at which a run writes and stops (default %(default)s)")
    group.add_argument("--partition", help="the jobs' partition (default: the cluster's)")
    group.add_argument("--account", help="the jobs' account (default: the cluster's)")
    group.add_argument("--sbatch-file", type=Path, metavar="FILE",
                       help="extra '#SBATCH ...' lines, copied into every job script")
    group.add_argument("--collect", action="store_true",
                       help="run nothing: the summary, figures and report of the runs finished (what the "
                            "report job of --slurm does)")


EPILOG = """examples:
  run-case run --case 3 --preset quick          Table 2 row 3 on the quick mesh (runs/quick-row3)
  run-case run --resume runs/quick-row3 --end-time 3 --window 1
  run-case table2 --preset paper --jobs 1 --np 2
  run-case status runs/quick-row3

exit codes: 0 done; 1 a run failed (solver error, divergence, a refused lock);
2 bad input (nothing was written or run); 130 stopped on request (Ctrl-C or
SIGTERM: the solver wrote the time it reached; the same command resumes it)."""


def _version() -> str:
    """The package's version and the git commit of the checkout (pycase runs
    from its checkout: the compiled solver lives there)."""
    try:
        number = metadata.version("pycase")
    except metadata.PackageNotFoundError:
        number = "unknown"
    commit = git_commit()
    return number + (f" (commit {commit[:12]})" if commit and commit != "unknown" else "")


class _VersionAction(argparse.Action):
    """--version, worked out only when asked for (it runs git)."""

    def __init__(self, option_strings, dest, **kwargs):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS,
                         help="show the version and the checkout's commit, and exit")

    def __call__(self, parser, namespace, values, option_string=None):
        print(f"run-case {_version()}")
        parser.exit()


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="run-case", description=__doc__, epilog=EPILOG,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action=_VersionAction)
    sub = p.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="generate, run and post-process one case")
    which = run.add_argument_group("the case (a Table 2 row, or C_v/U_f/d; unset values come from the preset)")
    case_options(which)
    run.add_argument("--config", type=Path, metavar="FILE.toml",
                     help="the case from a TOML file with case.json's fields (SI units; unset ones from its preset)")
    run.add_argument("--resume", type=Path, metavar="DIR", help="continue an interrupted run directory to its end time, or a run to a "
                     "later one with --end-time (and --window); the old end time's results are kept")
    run.add_argument("--preset", choices=list(PRESETS), help="the mesh and timing preset (default quick)")
    run.add_argument("--lift", choices=LIFT_MODELS,
                     help="lift set: Loth shear+spin (default), Saffman-Mei + Magnus, or none")
    run.add_argument("--lift-slip", choices=SLIP_READINGS,
                     help="the slip the lift sees: instantaneous, with the random walk's u' (default, the paper's "
                          "text), or mean")
    run.add_argument("--loth-spin", choices=LOTH_SPIN_READINGS,
                     help="the spin of Loth's spin lift: absolute, the bead's own (default, paper Eq. 12); relative, "
                          "its spin less half the fluid vorticity; equilibrium, half the fluid vorticity")
    run.add_argument("--pressure-gradient", choices=PRESSURE_GRADIENT_FORCES,
                     help="pressure-gradient force on the particles: full, the paper's -V_p grad p with the "
                          "frictional gradient (default); carrier-acceleration, OpenFOAM's rho_f V DU_f/Dt "
                          "(DPMFoam's form)")
    run.add_argument("--volume-spread", choices=list(VOLUME_SPREADS),
                     help="how a particle's volume reaches the cells: axial-spline, its 64 parts each shared with "
                          "the axial neighbours by a quadratic B-spline (default); divided, each part in the cell "
                          "holding it (the paper's)")
    run.add_argument("--smoothing-width", type=float, metavar="D_P",
                     help="smooth the solids fraction and the exchange fields after the spread by one implicit "
                          "diffusion step of this kernel width (standard deviation) in particle diameters "
                          "(default 0: none)")
    run.add_argument("--np", type=int, dest="n_procs", help="MPI processes, axial decomposition (default: the preset's)")
    timing_options(run)
    run.add_argument("--dt-dem", type=float, metavar="S",
                     help="DEM step in s (default 2e-5; the preset's CFD step, 2e-4 s or quick's 5e-4 s, must be a "
                          "whole multiple)")
    run.add_argument("--seed", type=int, help="seed of the random draws (injection positions, random walk; default 1)")
    run.add_argument("--turbulence-modulation", choices=("on", "off"),
                     help="Crowe's turbulence modulation by the particles in the water's k-epsilon (default on)")
    run.add_argument("--modulation-slip", choices=SLIP_READINGS,
                     help="the slip of Crowe's Re_p and |u - v|^2: instantaneous, with the random walk's u' "
                          "(default, the paper's text), or mean (its Eq. 9)")
    run.add_argument("--dem-loop", choices=DEM_LOOPS,
                     help="how the DEM sub-steps run: flat, the leapfrog over flat arrays with the mesh tracked "
                          "once per CFD step and the round pipe (or the facets, --flat-wall) as the wall (default); "
                          "openfoam, OpenFOAM's leapfrog through the mesh with the faceted wall")
    run.add_argument("--flat-wall", choices=FLAT_WALLS,
                     help="the flat DEM loop's wall: cylinder, the exact round pipe (default), or mesh, the "
                          "mesh's facets as OpenFOAM's loop sees them")
    run.add_argument("--wall-function", choices=list(WALL_FUNCTIONS),
                     help="k-epsilon wall treatment: standard log law (default) or Spalding's law (any y+)")
    run.add_argument("--out", type=Path, help="run directory (default runs/<preset>-<case>)")
    run.add_argument("--quiet", action="store_true", help="no progress bar or status lines")

    # Every study command's shared options (argparse's parent parser); a
    # study's own follow in its loop below
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--preset", choices=list(PRESETS), help="the mesh and timing preset (default quick)")
    common.add_argument("--np", type=int, dest="n_procs", help="MPI processes per run (default: the preset's)")
    common.add_argument("--resume", type=Path, metavar="DIR",
                        help="continue the study folder DIR (it must exist) with the options it was made with "
                             "(study.json); options given must be the same. The same command without it "
                             "resumes its folder too")
    _slurm_options(common)
    several = argparse.ArgumentParser(add_help=False)  # the studies of several runs
    several.add_argument("--jobs", type=int, default=1, metavar="J", help="runs at a time (default 1)")
    dem_loop = argparse.ArgumentParser(add_help=False)
    dem_loop.add_argument("--dem-loop", choices=DEM_LOOPS,
                          help="the DEM loop of every run (default flat; openfoam, OpenFOAM's own)")

    for study in studies.STUDIES.values():
        parents = [common] + ([several] if study.several_runs else []) + ([dem_loop] if study.dem_loop_option else [])
        parser = sub.add_parser(study.command, help=study.help, description=study.help, epilog=study.epilog,
                                formatter_class=argparse.RawDescriptionHelpFormatter, parents=parents)
        default = ("runs/single-phase-<preset>-<wall function>" if study.command == "single-phase"
                   else f"runs/{study.command}-<preset>[-<case>][-<end>s][-w<window>s]")
        parser.add_argument("--out", type=Path, help=f"study folder (default {default})")
        study.add_options(parser)

    bench = sub.add_parser("bench", help="stock DPMFoam against denseParticleFoamLoth on the same pre-filled pipe "
                                         "(make bench): bench/latest.json")
    bench.add_argument("--out", type=Path, help="folder of the record (default bench/ in the checkout)")
    bench.add_argument("--small", action="store_true", help="the smoke pipe, a few hundred parcels (a quick check)")
    bench.add_argument("--record-run", type=Path, metavar="RUN_DIR",
                       help="instead of benchmarking, add a finished run's measured wall time (summed over its "
                            "sittings) to the record's real runs (e.g. the paper preset's row 2 at np 2)")

    post = sub.add_parser("post", help="post-process a run directory again")
    post.add_argument("run_dir", type=Path)

    status = sub.add_parser("status", help="where a run (or each run of a study folder) stands: running, "
                                           "stopped, finished; time, particles, ETA")
    status.add_argument("paths", type=Path, nargs="+", metavar="DIR", help="a run directory or a study folder")

    rep = sub.add_parser("report", help="a Markdown report of a run or of a study folder")
    rep.add_argument("path", type=Path, help="a run directory or a study folder")

    figs = sub.add_parser("figures", help="draw a study folder's figures again from its runs' result files "
                                          "(a published folder in docs/results/ too)")
    figs.add_argument("folder", type=Path, help="a study folder (with study.json)")

    pub = sub.add_parser("publish", help="a run or a study folder as small files (tables, records, figures) "
                                         "and its report written from them, e.g. into docs/results/")
    pub.add_argument("source", type=Path, help="a run directory or a study folder")
    pub.add_argument("dest", type=Path, help="the folder to write (e.g. docs/results/<name>)")

    gate = sub.add_parser("slurm-report-gate", help="(the report job of --slurm runs it first) while a run task of "
                                                    "the study is still queued, submit the report job again after "
                                                    f"it and exit {slurm.REPORT_RESUBMITTED}; exit 0 when none is")
    gate.add_argument("folder", type=Path, help="a study folder submitted with --slurm")

    models = sub.add_parser("models", help="the compiled force/torque/turbulence correlations")
    msub = models.add_subparsers(dest="models_command", required=True)
    ev = msub.add_parser("eval", help="print one model's coefficients as JSON")
    ev.add_argument("model", choices=list(MODELS))
    for name, text in (("re", "particle Reynolds number Re_p (Di Felice: eps d |u_r|/nu)"),
                       ("omega-star", "dimensionless shear omega* = |omega_f| d/|u_r|"),
                       ("spin-star", "dimensionless spin Omega* = |Omega_p| d/|u_r|"),
                       ("beta", "Saffman-Mei beta = d |omega_f|/(2 |u_r|)"),
                       ("re-r", "rotational Reynolds number Re_r = |Omega_rel| d^2/nu")):
        ev.add_argument(f"--{name}", type=float, metavar="X", help=text)
    pl = msub.add_parser("plot", help="draw the lift coefficient curves to a PNG")
    pl.add_argument("--out", type=Path, default=Path("lift_coefficients.png"))
    lm = msub.add_parser("lift-map", help="the net radial lift of each lift model and reading across the pipe, "
                                          "in a water run's developed profile (CSV, JSON, PNG)")
    lm.add_argument("water_run", type=Path, help="a finished single-phase run (run-case run --cv 0)")
    lm.add_argument("--dp", type=float, metavar="MM", help="bead diameter in mm (default: the run's)")
    lm.add_argument("--rho-p", type=float, metavar="KG_M3", help="bead density in kg/m^3 (default: the run's)")
    lm.add_argument("--out", type=Path, help="output folder (default WATER_RUN/lift-map)")
    lm.add_argument("--laden", action="store_true",
                    help="WATER_RUN may have particles: the map is then in the water profile its beads moved "
                         "in, with its frictional gradient")
    lm.add_argument("--measured-slip", action="store_true",
                    help="with --laden: the bead lags by the slip the run's beads had at each radius "
                         "(results/profiles.csv) instead of the equilibrium slip")
    return p


def help_pages(width: int = 100) -> list[tuple[str, str]]:
    """Every command's --help text, as (command, text), the top level first:
    the docs' CLI page is made from it, so that it cannot drift from the
    parser.  `width` fixes argparse's line length (it follows the terminal
    otherwise)."""
    pages = []

    def walk(parser: argparse.ArgumentParser, name: str) -> None:
        kind = parser.formatter_class
        if kind in (argparse.HelpFormatter, argparse.RawDescriptionHelpFormatter):
            parser.formatter_class = lambda prog, kind=kind: kind(prog, width=width)
        pages.append((name, parser.format_help()))
        for action in parser._actions:  # argparse keeps its subcommands there
            if isinstance(action, argparse._SubParsersAction):
                for sub_name, sub in action.choices.items():
                    walk(sub, f"{name} {sub_name}")

    top = _parser()
    top.formatter_class = lambda prog: argparse.RawDescriptionHelpFormatter(prog, width=width)
    walk(top, "run-case")
    return pages


# Options that describe the case (not allowed with --config or --resume)
CASE_OPTIONS = ("case", "cv", "uf", "dp", "preset", "lift", "pressure_gradient", "volume_spread",
                "smoothing_width", "n_procs", "end_time", "window", "dt_dem", "seed",
                "turbulence_modulation", "wall_function", "lift_slip", "loth_spin", "modulation_slip", "dem_loop",
                "flat_wall")


# Case options a resumed run takes: it continues to another end time (or window)
RETIMING_OPTIONS = ("end_time", "window")


def _config_from_args(args):
    given = [name for name in CASE_OPTIONS if getattr(args, name) is not None]
    if args.resume is not None:
        given = [name for name in given if name not in RETIMING_OPTIONS]
    for source in ("resume", "config"):
        if getattr(args, source) is not None and given:
            raise ConfigError(given[0], getattr(args, given[0]), f"--{source} takes the case from "
                              f"{'the run directory' if source == 'resume' else 'the file'}",
                              f"--{source} alone (with --out/--quiet{', --end-time, --window' if source == 'resume' else ''}), "
                              "or the case options without it")
    if args.resume is not None and args.config is not None:
        raise ConfigError("config", str(args.config), "--resume continues the run directory's own case",
                          "either --resume DIR or --config FILE")
    if args.resume is not None:
        if not (args.resume / "case.json").exists():
            raise ConfigError("resume", str(args.resume), "not a run directory (no case.json)",
                              "a directory made by run-case run")
        cfg = read_config(args.resume)
        if args.end_time is None and args.window is None:
            return cfg
        return retimed(cfg, end_time=args.end_time, window=args.window)
    if args.config is not None:
        return load_config_file(args.config)
    return make_config(
        args.preset or "quick", **case_of(args),
        end_time=args.end_time, window=args.window, n_procs=args.n_procs, lift=args.lift, dt_dem=args.dt_dem, seed=args.seed,
        turbulence_modulation=None if args.turbulence_modulation is None else args.turbulence_modulation == "on",
        wall_function=args.wall_function, pressure_gradient=args.pressure_gradient,
        volume_spread=args.volume_spread, smoothing_width=args.smoothing_width, lift_slip=args.lift_slip, loth_spin=args.loth_spin,
        modulation_slip=args.modulation_slip, dem_loop=args.dem_loop, flat_wall=args.flat_wall)


def _default_out(cfg) -> Path:
    name = f"row{cfg.table2_row}" if cfg.table2_row else f"cv{cfg.cv * 100:g}_uf{cfg.uf:g}_dp{cfg.dp * 1000:g}"
    lift = "" if cfg.lift == "loth" else f"_lift-{cfg.lift}"
    modulation = "" if cfg.turbulence_modulation else "_no-modulation"
    wall = "" if cfg.wall_function == "standard" else f"_wall-{cfg.wall_function}"
    pressure = "" if cfg.pressure_gradient == "full" else f"_pg-{cfg.pressure_gradient}"
    spread = "" if cfg.volume_spread == "axial-spline" else f"_spread-{cfg.volume_spread}"
    spread += f"_smooth-{cfg.smoothing_width:g}dp" if cfg.smoothing_width else ""
    loop = f"_dem-{cfg.dem_loop}" if cfg.dem_loop != "flat" else (
        "" if cfg.flat_wall == "cylinder" else f"_{cfg.flat_wall}-wall")
    return Path("runs") / f"{cfg.preset}-{name}{lift}{pressure}{spread}{modulation}{wall}{loop}"


def cmd_run(args) -> int:
    cfg = _config_from_args(args)
    for warning in cfg.warnings():
        print(f"run-case: warning: {warning}", file=sys.stderr)
    if args.resume is not None and args.out is not None and args.out.resolve() != args.resume.resolve():
        raise ConfigError("out", str(args.out), "--resume continues in its own directory", f"{args.resume} or no --out")
    run = Run(args.resume or args.out or _default_out(cfg), cfg)
    retiming = run.check(retime=args.resume is not None)
    if run.path.exists():
        print(f"run-case: resuming {run.path} from t = {run.latest_time:g} s"
              + (f" to the new end time {cfg.timing.end_time:g} s" if retiming else ""))
    else:
        print(f"run-case: {run.path}: C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s, d {cfg.dp * 1000:g} mm, "
              f"preset {cfg.preset}, {cfg.injection_rate:.1f} particles/s")
        disk = disk_estimate(cfg)
        kept = "every field time" if cfg.timing.keep_times == 0 else f"the last {disk['times_kept']} field times"
        print(f"run-case: expected disk use {disk['total'] / 1e6:.0f} MB ({kept}, "
              f"{disk['per_time_last'] / 1e6:.1f} MB each once the pipe is full; timing.keep_times sets how many)")
    summary = run.run(quiet=args.quiet, retime=retiming, log=lambda line: print(line, file=sys.stderr))
    out = run.path
    p = summary["pressure"]
    print(f"run-case: done in {summary['wall_time_s']['solver_s']:.0f} s: dp = {p['dp_Pa']:.0f} +- "
          f"{p['dp_Pa_stderr']:.0f} Pa, I_total = {p['I_total']:.3f}, particles in pipe "
          f"{summary['particles']['in_pipe']}; results in {out / 'results'}")
    return 0


# What a study was made with (recorded in its study.json; --resume DIR takes them)
STUDY_OPTIONS = ("preset", "case", "cv", "uf", "dp", "rows", "end_time", "window", "dem_loop", "n_procs",
                 "wall_function")
OPTION_FLAGS = {"n_procs": "--np"}  # an option's flag where it is not its name's


def _study_folder(args) -> Path:
    """The study's folder: --resume DIR (it must hold a study of this
    command; its recorded options fill those not given, and those given must
    agree), --out, or the default: the study's own name (Study.folder_name)
    or its command and preset, then its case and timing when they are not
    the preset's (runs/mesh-study-paper-row1-2s-w1s)."""
    if args.resume is not None:
        _resume_study(args)
    args.preset = args.preset or "quick"
    study = studies.STUDIES[args.command]
    for name, value in study.option_defaults.items():
        if getattr(args, name, None) is None:
            setattr(args, name, value)
    if args.resume or args.out:
        return args.resume or args.out
    if study.folder_name is not None:
        return Path("runs") / study.folder_name(args)
    case = ""
    if study.named_by_rows and getattr(args, "rows", None):
        case = "-rows" + args.rows.replace(",", "_")
    elif getattr(args, "case", None) is not None:
        case = f"-row{args.case}"
    elif any(getattr(args, name, None) is not None for name in ("cv", "uf", "dp")):
        case = "-" + "_".join(f"{name}{getattr(args, name):g}" for name in ("cv", "uf", "dp")
                              if getattr(args, name, None) is not None)
    timing = "".join(f"-{prefix}{value:g}s" for prefix, value in (("", args.end_time), ("w", args.window))
                     if value is not None)
    return Path("runs") / f"{args.command}-{args.preset}{case}{timing}"


def _resume_study(args) -> None:
    folder = args.resume
    if args.out is not None and args.out.resolve() != folder.resolve():
        raise ConfigError("out", str(args.out), "--resume continues in its own folder", f"{folder} or no --out")
    started = folder.is_dir() and any((folder / name).exists() for name in ("study.json", "summary.csv",
                                                                            "convergence.csv", "single_phase.csv"))
    started = started or (folder.is_dir() and any((run / "case.json").exists() for run in folder.iterdir()))
    if not started:
        raise ConfigError("resume", str(folder), "no study to continue there (no study.json, summary or run folders)",
                          f"a folder written by run-case {args.command}")
    command, options = studies.recorded_options(folder)
    if command is not None and command != args.command:
        raise ConfigError("resume", str(folder), f"it holds a {command} study", f"run-case {command} --resume {folder}")
    # --rows of a study not named by its rows (table2) chooses which of the
    # folder's runs to run now: another choice on resuming is no conflict
    choices = () if studies.STUDIES[args.command].named_by_rows else ("rows",)
    for name, recorded in options.items():
        given = getattr(args, name, None)
        if given is None:
            setattr(args, name, recorded)
        elif given != recorded and name not in choices:
            flag = OPTION_FLAGS.get(name, "--" + name.replace("_", "-"))
            made = f"without {flag}" if recorded is None else f"with {flag} {recorded}"
            raise ConfigError(name, given, f"the study in {folder} was made {made}",
                              f"{recorded} or no {flag}" if recorded is not None else f"no {flag}")


def _study_options(args) -> dict:
    """The options of STUDY_OPTIONS this command has, as given (or resumed)."""
    return {name: getattr(args, name) for name in STUDY_OPTIONS if hasattr(args, name)}


def _study_command(command):
    """A study command: its folder (resumed or new) found first, then the
    command run with the options it was made with recorded (study.json)."""
    def run(args) -> int:
        folder = _study_folder(args)
        options = _study_options(args)
        if "rows" in options and not studies.STUDIES[args.command].named_by_rows:
            # --rows chooses runs of the folder (table2): it records every row asked for so far
            _, recorded = studies.recorded_options(folder)
            if "rows" in recorded:
                options["rows"] = studies.rows_union(recorded["rows"], options["rows"])
        with studies.recording_options(args.command, options):
            return command(args, folder)
    return run


def cmd_post(args) -> int:
    summary = Run(args.run_dir).post()
    print(json.dumps({k: summary[k] for k in ("dp_Pa", "I_total", "I_excess")}, indent=2))
    return 0


def cmd_bench(args) -> int:
    argv = (["--out", str(args.out)] if args.out else []) + (["--small"] if args.small else []) + \
        (["--record-run", str(args.record_run)] if args.record_run else [])
    return bench.main(argv)


def _planned_runs(folder: Path) -> list[dict]:
    """The runs a study folder's study.json plans (name and label), none for a
    run directory or a folder without one."""
    return [] if (folder / "case.json").exists() else study_record(folder).get("runs", [])


def cmd_status(args) -> int:
    folders = []  # (path, its run directories, its planned runs)
    for path in args.paths:
        found = [path] if (path / "case.json").exists() else sorted(p.parent for p in path.glob("*/case.json"))
        planned = _planned_runs(path)
        if not found and not planned:
            raise ConfigError("DIR", str(path), "no run directory there (no case.json in it or its subfolders)",
                              "a directory made by run-case run, or a study folder")
        folders.append((path, found, planned))
    for path, found, planned in folders:
        for run_dir in found:
            job = slurm.job_state(run_dir)  # a run submitted with --slurm: its job's state too
            print(f"run-case: {run_dir}: {Run(run_dir).status()}" + (f"; {job}" if job else ""))
        if planned:  # a study folder: its planned runs not begun yet, and how far the plan is
            names = {run_dir.name for run_dir in found}
            for run in planned:
                if run["name"] not in names:
                    print(f"run-case: {path / run['name']}: not started ({run.get('label', run['name'])})")
            done = sum(1 for run_dir in found if run_dir.name in {r["name"] for r in planned}
                       and (is_finished(run_dir, read_config(run_dir)) or published_only(run_dir)))
            print(f"run-case: {path}: {done} of {len(planned)} planned runs finished")
        report_job = slurm.report_job_state(path)
        if report_job:
            print(f"run-case: {path}: summary and report: {report_job}")
    return 0


def cmd_slurm_report_gate(args) -> int:
    job = slurm.report_gate(args.folder)
    if job is None:
        return 0
    print(f"run-case: run tasks of {args.folder} are still queued: the report is Slurm job {job}, after them")
    return slurm.REPORT_RESUBMITTED


def cmd_report(args) -> int:
    try:
        out = report.report(args.path)
    except FileNotFoundError as e:
        raise ConfigError("path", str(args.path), str(e), "a run directory or a table2 / lift-study folder") from e
    print(f"run-case: wrote {out}")
    return 0


def cmd_figures(args) -> int:
    paths = studies.study_figures(args.folder)
    print("run-case: wrote " + (", ".join(str(p) for p in paths) or "no figures: no run of the study has results"))
    return 0


def cmd_publish(args) -> int:
    try:
        out = publish.publish(args.source, args.dest)
    except ValueError as e:
        raise ConfigError("source", str(args.source), str(e), "a finished run directory or a study folder") from e
    print(f"run-case: published {args.source} into {args.dest}; wrote {out}")
    return 0


def cmd_models(args) -> int:
    if args.models_command == "lift-map":
        if args.measured_slip and not args.laden:
            raise ConfigError("--measured-slip", "without --laden", "a water run has no beads to measure",
                              "--laden --measured-slip on a run with particles")
        profile = liftmap.water_profile(args.water_run, laden=args.laden)
        cfg = read_config(args.water_run)
        d = cfg.dp if args.dp is None else args.dp / 1000.0
        rho_p = cfg.material.rho_p if args.rho_p is None else args.rho_p
        if not (d > 0 and rho_p > profile.rho_f):
            raise ConfigError("dp/rho-p", f"{d * 1000:g} mm, {rho_p:g} kg/m^3", "not a bead that settles",
                              f"d > 0 and rho_p > {profile.rho_f:g} kg/m^3")
        slips = liftmap.measured_slip(args.water_run, profile.r_over_R) if args.measured_slip else None
        out = args.out or args.water_run / "lift-map"
        result = liftmap.lift_map(profile, out / "cases", d, rho_p, slip_profile=slips)
        paths = liftmap.write(result, out)
        print("run-case: wrote " + ", ".join(str(p) for p in paths))
        return 0
    if args.models_command == "plot":
        models.plot(args.out)
        print(f"run-case: wrote {args.out}")
        return 0
    inputs = {name: getattr(args, name) for name in ("re", "omega_star", "spin_star", "beta", "re_r")
              if getattr(args, name) is not None}
    print(json.dumps(models.evaluate(args.model, **inputs)))
    return 0


def _dispatch(args, argv: list[str]):
    """How a study's runs are dispatched (slurm.dispatch): here, as Slurm
    jobs (--slurm; its options checked before anything is written), or
    none of them (--collect)."""
    if getattr(args, "collect", False):
        return slurm.COLLECT
    if not getattr(args, "slurm", False):
        return None
    options = slurm.SlurmOptions(time_limit=args.time_limit, stop_before=args.stop_before, partition=args.partition,
                                 account=args.account, sbatch_file=args.sbatch_file).validate()
    return slurm.Submission(options, [str(a) for a in argv], args.command)


def main(argv: list[str] | None = None) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:  # argparse: a usage error (2, its message printed) or --help/--version (0)
        return int(e.code or 0)
    try:
        with runner.stop_on_signals(), slurm.dispatching(_dispatch(args, sys.argv[1:] if argv is None else argv)):
            return {"run": cmd_run, "post": cmd_post, "models": cmd_models, "report": cmd_report,
                    "figures": cmd_figures, "publish": cmd_publish, "status": cmd_status, "bench": cmd_bench,
                    "slurm-report-gate": cmd_slurm_report_gate,
                    **{name: _study_command(study.run) for name, study in studies.STUDIES.items()}}[args.command](args)
    except runner.Interrupted as e:
        print(f"run-case: {e}", file=sys.stderr)
        return 130
    except slurm.Submitted as e:
        print(f"run-case: submitted {len(e.jobs)} Slurm jobs ({e}); `run-case status {e.folder}` follows them")
        return 0
    except (ConfigError, models.ModelInputError) as e:
        print(f"run-case: error: {e}", file=sys.stderr)
        return 2
    except (foamenv.FoamNotBuilt, runner.RunError) as e:
        print(f"run-case: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
