"""Run a generated case: mesh, check, (decompose), solve, (reconstruct).

Every tool writes its own log.<tool> in the run directory.  The solver's
output is followed line by line with PyFoam's log analyser, which feeds a
progress bar (or, when the output is not a terminal or the run is one of a
study's, a status line a minute): simulated time, particles in the pipe,
ETA.  A run that is
started again continues from its latest written time (controlDict:
startFrom latestTime); the mesh is only made once.
"""
from __future__ import annotations

import collections
import contextlib
import math
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from . import foamenv
from .timedirs import is_finished, latest_time, set_aside_incomplete_times, time_dirs  # noqa: F401 (runner.is_finished, runner.latest_time for callers)
from .logs import CONTINUITY, COURANT, KINETIC, MASS, RESIDUAL, TIME, latest_parcels, log_progress, solver_analyzer
from .casegen import read_config

class RunError(RuntimeError):
    pass


class Interrupted(RunError):
    """The run was stopped on request after writing a restartable time."""


class Diverged(RunError):
    """The solver was stopped because its numbers blew up."""


# ---- stopping on request (Ctrl-C, SIGTERM) --------------------------------
# The case's controlDict sets OptimisationSwitches/stopAtWriteNowSignal to
# SIGUSR1: on it the solver writes the current time and stops (all ranks
# agree on the step: Time::run reduces the request).  mpirun forwards SIGUSR1
# to its ranks.  The solver runs in its own session, so a Ctrl-C in the
# terminal reaches only run-case, which asks every running solver to stop; a
# second Ctrl-C kills them without writing.
STOP_SIGNAL = signal.SIGUSR1
STOP = threading.Event()
_running: set = set()
_running_lock = threading.Lock()


def request_stop(signum=None, frame=None) -> None:
    with _running_lock:
        procs = list(_running)
    if STOP.is_set():
        for proc in procs:
            _kill(proc)
        return
    STOP.set()
    for proc in procs:
        with contextlib.suppress(ProcessLookupError):
            proc.send_signal(STOP_SIGNAL)


def _kill(proc) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGKILL)


@contextlib.contextmanager
def stop_on_signals():
    """Within: SIGINT and SIGTERM ask the running solvers to write and stop
    (main thread only; studies run their solvers in worker threads)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    STOP.clear()
    old = {sig: signal.signal(sig, request_stop) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, handler in old.items():
            signal.signal(sig, handler)


# ---- one run directory, one run at a time -----------------------------------
LOCK_NAME = ".run-case.lock"


@contextlib.contextmanager
def run_lock(run_dir: Path):
    """Hold run_dir/.run-case.lock while running: its first line names the
    owner's process id and machine, later lines the solver's (note_solver).
    A second run on the same directory is refused while any of them lives; a
    lock whose processes are all gone (kill -9) is taken over.  A lock taken
    on another machine (a shared file system) cannot be checked from here:
    it is refused, saying which machine, until it is removed, unless it was
    taken by this same Slurm job (its id in the lock): a job requeued onto
    another node runs only after Slurm has ended its previous instance."""
    path = Path(run_dir) / LOCK_NAME
    job = os.environ.get("SLURM_JOB_ID")
    for _ in range(2):
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            break
        except FileExistsError:
            alive, host = lock_holders(run_dir), lock_host(run_dir)
            elsewhere = host not in (None, socket.gethostname())
            if elsewhere and job is not None and lock_slurm_job(run_dir) == job:
                path.unlink(missing_ok=True)  # this job's own lock from its previous instance
                continue
            if alive:
                raise RunError(f"{run_dir} is in use by process {alive[0]} (lock {path}): another run-case "
                               f"is running this directory; wait for it or stop it first") from None
            if elsewhere:
                raise RunError(f"{run_dir} was locked on {host} (lock {path}), which this machine cannot "
                               f"check: if no run-case runs it there any more, remove the lock") from None
            path.unlink(missing_ok=True)  # stale: its processes are gone
    else:
        raise RunError(f"could not take the lock {path}")
    with os.fdopen(fd, "w") as f:
        f.write(f"run-case {os.getpid()} {time.strftime('%Y-%m-%dT%H:%M:%S')} {socket.gethostname()}"
                + (f" slurm-job={job}" if job else "") + "\n")
    try:
        yield
    finally:
        path.unlink(missing_ok=True)


def note_solver(run_dir: Path, pid: int) -> None:
    """Record the solver's process id in the run's lock (an orphaned solver
    keeps the directory locked until it is gone)."""
    path = Path(run_dir) / LOCK_NAME
    if path.exists():
        with open(path, "a") as f:
            f.write(f"solver {pid}\n")


def _lock_pids(path: Path) -> list[int]:
    pids = []
    with contextlib.suppress(OSError):
        for line in path.read_text().splitlines():
            parts = line.split()
            if len(parts) >= 2 and parts[1].isdigit():
                pids.append(int(parts[1]))
    return pids


def _alive(pid: int) -> bool:
    """Does the process exist (a zombie, exited but not yet reaped, does not)?"""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    with contextlib.suppress(OSError, IndexError):
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    return True


def lock_host(run_dir: Path) -> str | None:
    """The machine named in run_dir's lock (None: no lock, or one without)."""
    with contextlib.suppress(OSError, IndexError):
        parts = (Path(run_dir) / LOCK_NAME).read_text().splitlines()[0].split()
        return parts[3] if len(parts) >= 4 else None
    return None


def lock_slurm_job(run_dir: Path) -> str | None:
    """The Slurm job named in run_dir's lock (None: no lock, or not taken in a job)."""
    with contextlib.suppress(OSError, IndexError):
        for part in (Path(run_dir) / LOCK_NAME).read_text().splitlines()[0].split()[4:]:
            if part.startswith("slurm-job="):
                return part.removeprefix("slurm-job=")
    return None


def lock_holders(run_dir: Path) -> list[int]:
    """The living processes named in run_dir's lock (empty: free)."""
    path = Path(run_dir) / LOCK_NAME
    return [pid for pid in _lock_pids(path) if _alive(pid)] if path.exists() else []


# ---- watching the solver for divergence -----------------------------------


class SolverWatch:
    """Reads the solver log line by line and says when a run has blown up:
    NaN or inf anywhere in the numbers, a Courant number beyond COURANT_MAX,
    a continuity error beyond CONTINUITY_MAX, or particles whose mean speed
    exceeds SPEED_FACTOR x U_f.  Limits: a sound run of this case has Courant
    numbers below 0.5 and local continuity errors below 1e-4 (measured over
    the presets); particles move at about U_f."""

    COURANT_MAX = 20.0
    CONTINUITY_MAX = 1e-2
    SPEED_FACTOR = 20.0

    def __init__(self, uf: float, dt_cfd: float):
        self.uf, self.dt_cfd = uf, dt_cfd
        self.time = math.nan
        self.mass = 0.0

    def line(self, text: str) -> str | None:
        """A diagnosis if this line shows divergence, else None."""
        text = text.strip()
        if m := TIME.match(text):
            self.time = float(m.group(1))
            return None
        when = f"at t = {self.time:g} s"
        if m := COURANT.match(text):
            mean, peak = float(m.group(1)), float(m.group(2))
            if not (math.isfinite(mean) and math.isfinite(peak)):
                return f"the Courant number is {peak} {when}: the velocity field holds NaN/inf ({self._cause()})"
            if peak > self.COURANT_MAX:
                return (f"the Courant number reached {peak:.3g} (mean {mean:.3g}) {when}, beyond "
                        f"{self.COURANT_MAX:g}: the CFD step {self.dt_cfd:g} s is too large for this mesh and "
                        f"speed, or the velocity is blowing up ({self._cause()})")
        elif m := CONTINUITY.match(text):
            err = float(m.group(1))
            if not math.isfinite(err) or err > self.CONTINUITY_MAX:
                return (f"the continuity error reached {err:.3g} {when} (sound runs: < 1e-4): the pressure "
                        f"solution failed ({self._cause()})")
        elif m := RESIDUAL.search(text):
            field, initial, final = m.group(1), float(m.group(2)), float(m.group(3))
            if not (math.isfinite(initial) and math.isfinite(final)):
                return f"the {field} solver returned a residual of {final} {when}: {field} holds NaN/inf ({self._cause()})"
        elif m := MASS.match(text):
            self.mass = float(m.group(1))
        elif m := KINETIC.match(text):
            energy = float(m.group(1))
            if not math.isfinite(energy):
                return f"the particles' kinetic energy is {energy} {when} (a particle's velocity is NaN/inf; {self._cause()})"
            if self.mass > 0:
                speed = math.sqrt(2 * energy / self.mass)
                if speed > self.SPEED_FACTOR * self.uf:
                    return (f"the particles' mean speed reached {speed:.3g} m/s {when}, over {self.SPEED_FACTOR:g} "
                            f"x U_f: contact forces are not resolved (DEM step or overlaps at injection; "
                            f"{self._cause()})")
        return None

    def _cause(self) -> str:
        return f"likely causes: the CFD step {self.dt_cfd:g} s, the mesh, or the loading"


def run_tool(run_dir: Path, args: list[str], log_name: str | None = None) -> None:
    """Run one OpenFOAM tool in run_dir with its log; raise with the log's tail on failure."""
    log = run_dir / f"log.{log_name or args[0]}"
    with open(log, "w") as out:
        proc = subprocess.run(args, cwd=run_dir, env=foamenv.environment(), stdout=out,
                              stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        tail = "".join(log.read_text(errors="replace").splitlines(keepends=True)[-25:])
        raise RunError(f"{' '.join(args)} failed (exit {proc.returncode}); see {log}:\n{tail}")


# A run whose output goes to a file (nohup, a batch job) or that is one of a
# study's gets a status line this often instead of the live bar, which a file
# cannot show
STATUS_EVERY_S = 60.0


def _minutes(seconds: float) -> str:
    return f"{seconds / 60:.0f} min" if seconds >= 60 else f"{seconds:.0f} s"


class StatusLines:
    """Progress as plain lines: the first once the solver reports a time, then
    one every `every` seconds of wall time.  The ETA is the remaining
    simulated time at the rate over the last RATE_LINES lines (about 10 min):
    a step costs more as the pipe fills, and a pause (a suspended job) leaves
    the rate once it is that far back.  None before a minute of it."""

    RATE_LINES = 10

    def __init__(self, name: str, start_time: float, end_time: float, log, every: float = STATUS_EVERY_S,
                 clock=time.monotonic):
        self.name, self.start_time, self.end_time, self.log = name, start_time, end_time, log
        self.every, self.clock, self.t0, self.last = every, clock, clock(), None
        self.history = collections.deque([(self.t0, start_time)], maxlen=self.RATE_LINES)

    def line(self, t: float, parcels: int | None) -> str:
        now = self.clock()
        (then, t_then), elapsed = self.history[0], now - self.t0
        eta = (f"ETA {_minutes((self.end_time - t) * (now - then) / (t - t_then))}"
               if t > t_then and now - then >= self.every else "ETA not yet known")
        count = "particles not yet counted" if parcels is None else f"{parcels} particles in the pipe"
        return f"run-case: {self.name}: t = {t:.4f} / {self.end_time:g} s, {count}, {_minutes(elapsed)} elapsed, {eta}"

    def update(self, t: float | None, parcels: int | None) -> bool:
        """Log a line if one is due; returns whether it did."""
        if t is None:
            return False
        now = self.clock()
        if self.last is not None and now - self.last < self.every:
            return False
        self.last = now
        self.log(self.line(t, parcels))
        self.history.append((now, t))
        return True


# ---- the state of a run directory (run-case status) -------------------------
# A running solver writes to its log every step; a log this long unchanged
# means a suspended job (or a stuck one)
QUIET_LOG_S = 300.0


def run_status(run_dir: Path, now: float | None = None) -> str:
    """One line on a run directory: running (with its time, particles, rate
    and ETA), stopped (where, and how to continue), finished or not started."""
    run_dir = Path(run_dir)
    cfg = read_config(run_dir)
    end, written = cfg.timing.end_time, latest_time(run_dir)
    log = run_dir / f"log.{foamenv.SOLVER}"
    if is_finished(run_dir, cfg):
        return f"finished: t = {end:g} s, results in {run_dir / 'results'}"
    if not log.exists():
        return f"not started (no solver log); end time {end:g} s"
    progress = log_progress(log)
    t = progress["time"] if progress["time"] is not None else written
    parts = [f"t = {t:.4f} / {end:g} s", f"written {written:g} s",
             "particles not yet counted" if progress["parcels"] is None else
             f"{progress['parcels']} particles in the pipe"]
    if progress["rate"]:
        parts.append(f"{60 * progress['rate']:.3g} s of simulated time a minute")
    holders, host = lock_holders(run_dir), lock_host(run_dir)
    elsewhere = host not in (None, socket.gethostname())
    if not holders and not elsewhere:
        more = f", about {_minutes((end - written) / progress['rate'])} more" if progress["rate"] else ""
        return (f"stopped: {', '.join(parts)}; continue with run-case run --resume {run_dir}{more}")
    quiet = (time.time() if now is None else now) - log.stat().st_mtime
    if quiet > QUIET_LOG_S:
        parts.append(f"the log has not changed for {_minutes(quiet)} (suspended?)")
    elif progress["rate"]:
        parts.append(f"ETA {_minutes((end - t) / progress['rate'])}")
    who = f"on {host}, by its lock" if elsewhere else f"process {holders[0]}"
    return f"running ({who}): {', '.join(parts)}"


def _stderr_line(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def run_solver(run_dir: Path, cfg, quiet: bool = False, log=None) -> float:
    """Run the solver with a live progress bar, or with StatusLines through
    `log` when one is given or the output is not a terminal (to standard
    error then); quiet: neither.  Returns the wall time in s.  Raises
    Interrupted when stopped on request (a restartable time written),
    Diverged when the watch stopped it (nothing written after the last good
    time), RunError when it failed."""
    n_procs, end_time = cfg.n_procs, cfg.timing.end_time
    args = [foamenv.SOLVER]
    if n_procs > 1:
        args = ["mpirun", "--oversubscribe", "-np", str(n_procs), foamenv.SOLVER, "-parallel"]
    solver_log = run_dir / f"log.{foamenv.SOLVER}"
    start_time = latest_time(run_dir)
    if STOP.is_set():
        raise Interrupted(f"{run_dir}: not started (a stop was requested)")
    mode = "a" if solver_log.exists() else "w"
    analyzer = solver_analyzer()
    watch = SolverWatch(cfg.uf, cfg.timing.dt_cfd)
    diagnosis = None
    t0 = time.monotonic()
    columns = [TextColumn("[bold]{task.description}"), BarColumn(),
               TextColumn("t = {task.completed:.4f} / {task.total:.4f} s"),
               TextColumn("{task.fields[parcels]} particles"), TimeElapsedColumn(), TimeRemainingColumn()]
    console = Console(stderr=True)
    bar = not quiet and log is None and console.is_terminal
    status = None if quiet or bar else StatusLines(str(run_dir), start_time, end_time, log or _stderr_line)
    with open(solver_log, mode) as out, Progress(*columns, disable=not bar, transient=False,
                                                 console=console) as progress:
        task = progress.add_task(foamenv.SOLVER, total=end_time, completed=start_time, parcels="?")
        proc = subprocess.Popen(args, cwd=run_dir, env=foamenv.environment(), stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, bufsize=1, start_new_session=True)
        with _running_lock:
            _running.add(proc)
        note_solver(run_dir, proc.pid)
        try:
            for line in proc.stdout:
                out.write(line)
                analyzer.analyzeLine(line.rstrip("\n"))
                if diagnosis is None and (diagnosis := watch.line(line)) is not None:
                    _kill(proc)  # no write of the blown-up state
                t = float(analyzer.getTime()) if analyzer.getTime() else None  # "" before the first time
                parcels = latest_parcels(analyzer)
                progress.update(task, completed=min(start_time if t is None else t, end_time),
                                parcels="?" if parcels is None else parcels)
                if status is not None:
                    status.update(t, parcels)
        except BaseException:
            _kill(proc)
            proc.wait()
            raise
        finally:
            code = proc.wait()
            with _running_lock:
                _running.discard(proc)
    if diagnosis is not None:
        out_note = f"\nrun-case: stopped by the divergence watch: {diagnosis}\n"
        with open(solver_log, "a") as f:
            f.write(out_note)
        raise Diverged(f"{run_dir}: {diagnosis}; the last good time {latest_time(run_dir):g} s is kept "
                       f"(log: {solver_log})")
    reached = latest_time(run_dir)
    if STOP.is_set() and reached < end_time - 1e-9:
        raise Interrupted(f"{run_dir}: stopped on request at t = {reached:g} s (written); "
                          f"continue with: run-case run --resume {run_dir}")
    if code != 0:
        tail = "".join(solver_log.read_text(errors="replace").splitlines(keepends=True)[-30:])
        raise RunError(f"{foamenv.SOLVER} failed (exit {code}); see {solver_log}:\n{tail}")
    return time.monotonic() - t0


def run_case(run_dir: Path, quiet: bool = False, log=None) -> dict:
    """Mesh (once), solve to the configured end time, reconstruct (also after
    an interruption, so the written times are all in the run directory).
    Holds the run directory's lock throughout.  Returns timings.  quiet, log:
    the solver's progress (run_solver)."""
    foamenv.check_built()
    run_dir = Path(run_dir)
    with run_lock(run_dir):
        return _run_case(run_dir, quiet, log)


def _run_case(run_dir: Path, quiet: bool, log) -> dict:
    cfg = read_config(run_dir)
    timings = {}
    t0 = time.monotonic()
    if not (run_dir / "constant" / "polyMesh" / "owner").exists():
        run_tool(run_dir, ["blockMesh"])
        run_tool(run_dir, ["checkMesh"])
    timings["mesh_s"] = time.monotonic() - t0
    if cfg.n_procs > 1 and not (run_dir / "processor0").exists():
        run_tool(run_dir, ["decomposePar", "-force"])
    set_aside_incomplete_times(run_dir)
    try:
        timings["solver_s"] = run_solver(run_dir, cfg, quiet=quiet, log=log)
    finally:
        if cfg.n_procs > 1 and (run_dir / "processor0").exists():
            set_aside_incomplete_times(run_dir)
            # reconstructPar fails when there is nothing new (a run stopped
            # before its first write)
            if set(time_dirs(run_dir / "processor0")) - set(time_dirs(run_dir)):
                run_tool(run_dir, ["reconstructPar", "-newTimes"])
    return timings
