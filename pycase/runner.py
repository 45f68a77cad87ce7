"""Run a generated case: mesh, check, (decompose), solve, (reconstruct).

Every tool writes its own log.<tool> in the run directory.  The solver's
output is followed line by line with PyFoam's log analyser, which feeds a
progress bar: simulated time, particles in the pipe, ETA.  A run that is
started again continues from its latest written time (controlDict:
startFrom latestTime); the mesh is only made once.
"""
from __future__ import annotations

import re
import subprocess
import time
from pathlib import Path

from PyFoam.LogAnalysis.FoamLogAnalyzer import FoamLogAnalyzer
from PyFoam.LogAnalysis.RegExpLineAnalyzer import RegExpLineAnalyzer
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from . import foamenv
from .casegen import read_config

PARCELS = r"^ *Current number of parcels *= *(\d+)"


class RunError(RuntimeError):
    pass


def run_tool(run_dir: Path, args: list[str], log_name: str | None = None) -> None:
    """Run one OpenFOAM tool in run_dir with its log; raise with the log's tail on failure."""
    log = run_dir / f"log.{log_name or args[0]}"
    with open(log, "w") as out:
        proc = subprocess.run(args, cwd=run_dir, env=foamenv.environment(), stdout=out,
                              stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        tail = "".join(log.read_text(errors="replace").splitlines(keepends=True)[-25:])
        raise RunError(f"{' '.join(args)} failed (exit {proc.returncode}); see {log}:\n{tail}")


def solver_analyzer() -> FoamLogAnalyzer:
    analyzer = FoamLogAnalyzer(progress=False)
    analyzer.addAnalyzer("parcels", RegExpLineAnalyzer("parcels", PARCELS, doTimelines=True, doFiles=False))
    return analyzer


def latest_parcels(analyzer: FoamLogAnalyzer) -> int:
    data = analyzer.getAnalyzer("parcels").lines.getLatestData()
    return int(data.get("value 0", 0)) if data else 0


def _time_dirs(case: Path) -> list[float]:
    out = []
    for p in case.iterdir():
        if p.is_dir() and re.fullmatch(r"[0-9.eE+-]+", p.name):
            try:
                out.append(float(p.name))
            except ValueError:
                pass
    return sorted(out)


def latest_time(run_dir: Path) -> float:
    case = run_dir / "processor0" if (run_dir / "processor0").exists() else run_dir
    times = _time_dirs(case)
    return times[-1] if times else 0.0


def run_solver(run_dir: Path, n_procs: int, end_time: float, quiet: bool = False) -> float:
    """Run the solver with a live progress bar; return the wall time in s."""
    args = [foamenv.SOLVER]
    if n_procs > 1:
        args = ["mpirun", "--oversubscribe", "-np", str(n_procs), foamenv.SOLVER, "-parallel"]
    log = run_dir / f"log.{foamenv.SOLVER}"
    start_time = latest_time(run_dir)
    mode = "a" if log.exists() else "w"
    analyzer = solver_analyzer()
    t0 = time.monotonic()
    columns = [TextColumn("[bold]{task.description}"), BarColumn(),
               TextColumn("t = {task.completed:.4f} / {task.total:.4f} s"),
               TextColumn("{task.fields[parcels]} particles"), TimeElapsedColumn(), TimeRemainingColumn()]
    with open(log, mode) as out, Progress(*columns, disable=quiet, transient=False) as progress:
        task = progress.add_task(foamenv.SOLVER, total=end_time, completed=start_time, parcels=0)
        proc = subprocess.Popen(args, cwd=run_dir, env=foamenv.environment(), stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, bufsize=1)
        try:
            for line in proc.stdout:
                out.write(line)
                analyzer.analyzeLine(line.rstrip("\n"))
                progress.update(task, completed=min(float(analyzer.getTime() or start_time), end_time),
                                parcels=latest_parcels(analyzer))
        except BaseException:
            proc.terminate()
            proc.wait()
            raise
        code = proc.wait()
    if code != 0:
        tail = "".join(log.read_text(errors="replace").splitlines(keepends=True)[-30:])
        raise RunError(f"{foamenv.SOLVER} failed (exit {code}); see {log}:\n{tail}")
    return time.monotonic() - t0


def run_case(run_dir: Path, quiet: bool = False) -> dict:
    """Mesh (once), solve to the configured end time, reconstruct.  Returns timings."""
    foamenv.check_built()
    run_dir = Path(run_dir)
    cfg = read_config(run_dir)
    timings = {}
    t0 = time.monotonic()
    if not (run_dir / "constant" / "polyMesh" / "owner").exists():
        run_tool(run_dir, ["blockMesh"])
        run_tool(run_dir, ["checkMesh"])
    timings["mesh_s"] = time.monotonic() - t0
    if cfg.n_procs > 1 and not (run_dir / "processor0").exists():
        run_tool(run_dir, ["decomposePar", "-force"])
    timings["solver_s"] = run_solver(run_dir, cfg.n_procs, cfg.timing.end_time, quiet=quiet)
    if cfg.n_procs > 1:
        run_tool(run_dir, ["reconstructPar", "-newTimes"])
    return timings
