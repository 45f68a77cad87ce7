"""The solver log, read in one place: the patterns of the lines this project
reads (time, Courant number, continuity, residuals, the cloud's report,
the clock), PyFoam's log analyser for the time and the parcel count, the
progress of a run from its log's tail, and the particle bookkeeping of a
finished run.  The runner's divergence watch, its progress bar and status
lines, and the post-processing all read the log through this module."""
from __future__ import annotations

import re
from pathlib import Path

from PyFoam.LogAnalysis.FoamLogAnalyzer import FoamLogAnalyzer
from PyFoam.LogAnalysis.RegExpLineAnalyzer import RegExpLineAnalyzer

_NUMBER = r"([-+0-9.eE]+|nan|-?inf)"
COURANT = re.compile(rf"^Courant Number mean: {_NUMBER} max: {_NUMBER}")
CONTINUITY = re.compile(rf"^time step continuity errors : sum local = {_NUMBER}")
RESIDUAL = re.compile(rf"Solving for (\S+), Initial residual = {_NUMBER}, Final residual = {_NUMBER}")
MASS = re.compile(rf"^ *Current mass in system *= *{_NUMBER}")
KINETIC = re.compile(rf"^ *Linear kinetic energy *= *{_NUMBER}")
TIME = re.compile(rf"^Time = {_NUMBER}$")
CLOCK = re.compile(rf"^ExecutionTime = {_NUMBER} s +ClockTime = {_NUMBER} s")
PARCELS = re.compile(r"^ *Current number of parcels *= *(\d+)")

# The end of the solver log read for a run's rate: about 800 steps on the
# paper mesh (50 lines a step), the last few minutes of wall time
STATUS_TAIL_BYTES = 2_000_000


def solver_analyzer() -> FoamLogAnalyzer:
    analyzer = FoamLogAnalyzer(progress=False)
    analyzer.addAnalyzer("parcels", RegExpLineAnalyzer("parcels", PARCELS.pattern, doTimelines=True, doFiles=False))
    return analyzer


def latest_parcels(analyzer: FoamLogAnalyzer) -> int | None:
    """The cloud's last parcel count in the log; None before its first report
    (a resumed run's first step prints its time before its cloud's count)."""
    data = analyzer.getAnalyzer("parcels").lines.getLatestData()
    return int(data["value 0"]) if data and "value 0" in data else None


def log_progress(log: Path) -> dict:
    """From the end of a solver log: the last time and parcel count, and the
    rate in simulated seconds per wall-clock second (OpenFOAM's ClockTime)
    over the steps of the tail since the solver's last start (None with fewer
    than two steps)."""
    size = log.stat().st_size
    with open(log, "rb") as f:
        f.seek(max(0, size - STATUS_TAIL_BYTES))
        lines = f.read().decode(errors="replace").splitlines()
    lines = lines[1:] if size > STATUS_TAIL_BYTES else lines  # the tail's first line may be cut
    t = parcels = None
    steps = []  # (ClockTime, time) at the end of each step
    for line in (raw.rstrip() for raw in lines):
        if line == "Create time":  # a (re)start: its ClockTime counts from 0 again
            steps = []
        elif m := TIME.match(line):
            t = float(m[1])
        elif (m := CLOCK.match(line)) and t is not None:
            steps.append((float(m[2]), t))
        elif m := PARCELS.match(line):
            parcels = int(m[1])
    (c0, t0), (c1, t1) = (steps[0], steps[-1]) if len(steps) >= 2 else ((0.0, 0.0), (0.0, 0.0))
    return {"time": t, "parcels": parcels, "rate": (t1 - t0) / (c1 - c0) if c1 > c0 and t1 > t0 else None}


def solver_log(run_dir: Path, solver: str) -> dict:
    """Particle bookkeeping from the solver log: the last cloud report; and
    the solver's execution (CPU) time and clock (wall) time, each summed over
    the log's runs (a resumed run appends to the log, and each start counts
    its ExecutionTime and ClockTime from 0).  The summed clock time is a
    run's wall time even when it ran in several sittings, without the
    pauses between them."""
    log = run_dir / f"log.{solver}"
    analyzer = solver_analyzer()
    injected = in_pipe = None
    escaped: dict[str, int] = {}
    patch = None
    earlier_runs = cpu = 0.0  # ExecutionTime: earlier starts', this start's
    earlier_clocks = clock = 0.0  # ClockTime
    with open(log, errors="replace") as f:
        for line in f:
            analyzer.analyzeLine(line.rstrip("\n"))
            s = line.strip()
            if s.startswith("Current number of parcels"):
                in_pipe = int(s.split("=")[1])
                escaped = {}
            elif s.startswith("- parcels added"):
                injected = int(s.split("=")[1])
            elif s.startswith("Parcel fate: patch"):
                patch = s.split()[3]
            elif s.startswith("- escape") and patch is not None:
                escaped[patch] = int(s.split("=")[1].split(",")[0])
                patch = None
            elif m := CLOCK.match(s):
                cpu, clock = float(m[1]), float(m[2])
            elif s == "Create time":  # a (re)start of the solver
                earlier_runs, cpu = earlier_runs + cpu, 0.0
                earlier_clocks, clock = earlier_clocks + clock, 0.0
    return {"time": float(analyzer.getTime() or 0.0), "particles_in_pipe": in_pipe or 0,
            "particles_injected": injected or 0, "particles_escaped": escaped,
            "execution_time_s": earlier_runs + cpu, "clock_time_s": earlier_clocks + clock}
