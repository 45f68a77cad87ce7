"""The smoke case run otherwise than in one go: on 2 processes, and
interrupted twice (SIGTERM, then SIGKILL) and resumed.  Each must give the
statistics of the stored serial reference run (tests/reference/smoke*),
within its random draws (reference_runs.assert_same_statistics).  Apart
from test_smoke_run.py so that the two modules' runs share the CI's two
cores (make test runs pytest on 2 workers, one module per worker)."""
import math
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from pycase import cli, locks, timedirs
from pycase.casegen import read_config
from pycase.post.results import pressure_drop
from reference_runs import assert_same_statistics, read_reference, read_run

pytestmark = pytest.mark.solver
RUN_CASE = Path(sys.executable).parent / "run-case"
WRITE_INTERVAL = 0.05  # s, the smoke preset's field writes
CFD_STEP = 2e-4        # s
# A hang guard only: the serial smoke run takes 5-6 min for its 0.2 s on one
# free core, and shares the cores with the other pytest worker here
DEADLINE_S = 1800


@pytest.mark.parametrize("loop", ["openfoam", "flat"])
def test_parallel_run_matches_serial(tmp_path, built, loop):
    """The smoke case on 2 processes (cut at z = 0.3 m, between the pressure
    planes) has the serial run's statistics, with either DEM loop (the flat
    loop's halos and migration: docs/models.md, The DEM loop)."""
    out = tmp_path / "run"
    assert cli.main(["run", "--preset", "smoke", "--quiet", "--out", str(out), "--np", "2", "--dem-loop", loop]) == 0
    assert (out / "processor1").exists() and (out / "log.reconstructPar").exists()
    assert_same_statistics(read_run(out), read_reference("smoke"))


def _solver_time(log: Path) -> float:
    times = re.findall(r"^Time = ([0-9.e+-]+)$", log.read_text(errors="replace"), re.M) if log.exists() else []
    return float(times[-1]) if times else 0.0


def _start(argv: list[str], log: Path, t_stop: float) -> subprocess.Popen:
    """run-case started as a user starts it, returned once its solver has reached t_stop."""
    proc = subprocess.Popen([str(RUN_CASE), *argv], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + DEADLINE_S
    while _solver_time(log) < t_stop and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
    assert proc.poll() is None, proc.communicate()[0]
    assert _solver_time(log) >= t_stop, f"the solver did not reach {t_stop} s in {DEADLINE_S} s"
    return proc


def test_interrupted_run_resumes_to_the_same_result(tmp_path, built):
    """run-case stopped twice at random times and resumed each time with
    --resume: first by SIGTERM (the solver writes the time it reached and
    stops), then by SIGKILL (nothing is written, the solver dies with its
    pipe).  The result matches the uninterrupted run's statistics.  It runs
    the flat DEM loop (docs/models.md, The DEM loop), so this also checks
    that loop, restarts included (its contact histories live in the written
    collision records), against the reference run of OpenFOAM's loop."""
    out = tmp_path / "run"
    log = out / "log.denseParticleFoamLoth"
    rng = np.random.default_rng()
    # The kill comes after the next regular write following the SIGTERM's, so
    # that the SIGKILL leaves a regular write as the latest time
    t_term = rng.uniform(0.03, 0.07)
    t_kill = rng.uniform(0.11, 0.15)
    print(f"stop times: SIGTERM at {t_term!r} s, SIGKILL at {t_kill!r} s")  # shown with a failure, to repeat it

    proc = _start(["run", "--preset", "smoke", "--dem-loop", "flat", "--quiet", "--out", str(out)], log, t_term)
    # A second run on the directory is refused while the first holds it
    assert cli.main(["run", "--resume", str(out), "--quiet"]) == 1
    proc.send_signal(signal.SIGTERM)
    text = proc.communicate(timeout=300)[0]
    assert proc.returncode == 130, text
    assert "stopped on request" in text and "--resume" in text
    written = timedirs.latest_time(out)
    assert t_term - 1e-9 <= written < 2 * WRITE_INTERVAL  # where it stopped, not at the last regular write

    proc = _start(["run", "--resume", str(out), "--quiet"], log, t_kill)
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=300)
    assert proc.returncode == -signal.SIGKILL
    # The orphaned solver dies at its next write to the closed pipe; until
    # then it holds the directory's lock (a resume is refused meanwhile)
    deadline = time.monotonic() + 60
    while locks.lock_holders(out) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not locks.lock_holders(out)
    # Only the regular writes: the last multiple of the write interval the
    # solver reached (the step of the log's last "Time =" may have been cut
    # before its write)
    killed_at = timedirs.latest_time(out)
    reached = _solver_time(log)
    regular = {round(math.floor(t / WRITE_INTERVAL + 1e-6) * WRITE_INTERVAL, 9) for t in (reached, reached - CFD_STEP)}
    assert round(killed_at, 9) in regular, (killed_at, reached)
    assert written < killed_at < 0.2

    assert cli.main(["run", "--resume", str(out), "--quiet"]) == 0
    # Written at the end time and on the write grid (the fields and the
    # profile plane), also after a stop between writes
    assert timedirs.latest_time(out) == pytest.approx(0.2)
    sampled = [float(p.name) for p in (out / "postProcessing" / "profilePlane").iterdir()]
    assert all(abs(t / WRITE_INTERVAL - round(t / WRITE_INTERVAL)) < 1e-6 for t in sampled), sorted(sampled)
    assert max(sampled) == pytest.approx(0.2)
    summary, prof = read_run(out)
    assert summary["simulated_time_s"] == pytest.approx(0.2)
    assert_same_statistics((summary, prof), read_reference("smoke"))
    # A resume continues the run, without a surge: the first two steps after
    # the resume from killed_at (inside the 0.1-0.2 s window) keep the
    # pressure drop within 10 % of the window's mean, as every other step
    # does (its step-to-step standard deviation is 1.3 % of the mean).  Before
    # the fluid fraction kept its old time from the start, the first step of
    # a resume dropped its change of solids volume from the continuity
    # equation and the column surged and came back: here -9.8 and +15.9 kPa
    # round the 3.1 kPa mean (measured with that line taken out; on the
    # paper mesh the planes' pressure force was 35.4 and -24.3 N in those two
    # steps against 5.6 N in the others).
    series = pressure_drop(out, read_config(out))["series"]
    after = (series["t"] > killed_at + 1e-9) & (series["t"] < killed_at + 2.5 * CFD_STEP)
    assert after.sum() == 2
    dp_mean = summary["pressure"]["dp_Pa"]
    assert np.all(np.abs(series["dp_series_Pa"][after] - dp_mean) < 0.10 * dp_mean), series["dp_series_Pa"][after]
    assert not (out / locks.LOCK_NAME).exists()
    assert "DEM loop: flat arrays" in log.read_text()
