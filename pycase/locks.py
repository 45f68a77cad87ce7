"""One run directory, one run at a time: the lock a run holds in its
directory, which names its processes, its machine and its Slurm job."""
from __future__ import annotations

import contextlib
import os
import socket
import time
from pathlib import Path

from .errors import RunError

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
