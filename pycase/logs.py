"""The solver log, read in one place: the patterns of the lines this project
reads (time, Courant number, continuity, residuals, the cloud's report,
the clock), PyFoam's log analyser for the time and the parcel count, the
progress of a run from its log's tail, and the particle bookkeeping of a
finished run.  The runner's divergence watch, its progress bar and status
lines, and the post-processing all read the log through this module."""
from __future__ import annotations

import math
import re
import statistics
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
# a pressure solve: "GAMG:  Solving for p, ... No Iterations 9" (V-cycles for GAMG)
P_SOLVE = re.compile(rf"^\w+:\s+Solving for p, Initial residual = {_NUMBER},.*No Iterations (\d+)")
# the fluid's parts of a step (denseParticleFoamLoth.C): momentum matrix and
# predictor, the pressure correctors, k-epsilon
FLUID_SPLIT = re.compile(r"^Fluid CPU split \(s\): momentum (\S+) pressure (\S+) turbulence (\S+)")
FLUID_PARTS = ("momentum", "pressure", "turbulence")

# The end of the solver log read for a run's rate: about 800 steps on the
# paper mesh (50 lines a step), the last few minutes of wall time
STATUS_TAIL_BYTES = 2_000_000
# A step of this project's cases takes seconds (a 1 mm paper step about 1 s,
# writing a time a few): longer between two steps, or between two lines of
# the solver's output, the job was suspended (SIGSTOP, a scheduler), and a
# rate leaves that gap out
SUSPENDED_GAP_S = 120.0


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
    over the steps of the tail since the solver's last start, a suspended
    job's gaps (SUSPENDED_GAP_S) left out (None with fewer than two steps)."""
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
    wall = sum(c1 - c0 for (c0, _), (c1, _) in zip(steps, steps[1:]) if c1 - c0 <= SUSPENDED_GAP_S)
    simulated = steps[-1][1] - steps[0][1] if len(steps) >= 2 else 0.0
    return {"time": t, "parcels": parcels, "rate": simulated / wall if wall > 0 and simulated > 0 else None}


def solver_log(run_dir: Path, solver: str) -> dict:
    """Particle bookkeeping from the solver log: the last cloud report; and
    the solver's execution (CPU) time and clock (wall) time, each summed over
    the log's runs (a resumed run appends to the log, and each start counts
    its ExecutionTime and ClockTime from 0).  The summed clock time is a
    run's wall time even when it ran in several sittings, without the
    pauses between them; `starts` counts the sittings."""
    log = run_dir / f"log.{solver}"
    analyzer = solver_analyzer()
    injected = in_pipe = None
    escaped: dict[str, int] = {}
    patch = None
    earlier_runs = cpu = 0.0  # ExecutionTime: earlier starts', this start's
    earlier_clocks = clock = 0.0  # ClockTime
    starts = 0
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
                starts += 1
                earlier_runs, cpu = earlier_runs + cpu, 0.0
                earlier_clocks, clock = earlier_clocks + clock, 0.0
    return {"time": float(analyzer.getTime() or 0.0), "particles_in_pipe": in_pipe or 0,
            "particles_injected": injected or 0, "particles_escaped": escaped,
            "execution_time_s": earlier_runs + cpu, "clock_time_s": earlier_clocks + clock, "starts": starts}


def fluid_cost(log: Path, last_s: float = 0.5) -> dict:
    """What the fluid's step costs over the last `last_s` simulated seconds
    of a solver log (developed flow, where a run spends most of its time):
    the steps counted, the pressure solves' iterations per step (V-cycles
    for GAMG), the mean initial residual of a step's first and last pressure
    solve, the median of each part of the fluid's CPU split (FLUID_SPLIT)
    and the median CPU seconds of a step (ExecutionTime's steps within one
    start of the solver)."""
    steps = []  # per step: time, p iterations, p initial residuals, fluid split, ExecutionTime
    with open(log, errors="replace") as f:
        for line in f:
            if m := TIME.match(line.rstrip("\n")):
                steps.append({"t": float(m[1]), "iterations": 0, "initial": [], "split": None, "cpu": None})
            elif not steps:
                continue
            elif m := P_SOLVE.match(line):
                steps[-1]["iterations"] += int(m[2])
                steps[-1]["initial"].append(float(m[1]))
            elif m := FLUID_SPLIT.match(line):
                steps[-1]["split"] = [float(v) for v in m.groups()]
            elif m := CLOCK.match(line):
                steps[-1]["cpu"] = float(m[1])
            elif line.startswith("Create time"):  # a restart: ExecutionTime counts from 0 again
                steps.append({"t": math.nan, "restart": True})
    end = max((s["t"] for s in steps if not s.get("restart")), default=math.nan)
    # a step's CPU seconds: its ExecutionTime less the one before it, within one start
    for before, step in zip(steps, steps[1:]):
        step["dcpu"] = (step["cpu"] - before["cpu"]) if not step.get("restart") and not before.get("restart") \
            and step["cpu"] is not None and before["cpu"] is not None else None
    late = [s for s in steps if not s.get("restart") and s["t"] > end - last_s and s["initial"]]
    if not late:
        raise ValueError(f"{log}: no pressure solve in the last {last_s:g} s of simulated time")
    splits = [s["split"] for s in late if s["split"] is not None]
    cpu = [s["dcpu"] for s in late if s.get("dcpu") is not None]
    return {
        "from_s": end - last_s, "to_s": end, "steps": len(late),
        "p_iterations_per_step": sum(s["iterations"] for s in late) / len(late),
        "p_first_initial_residual": sum(s["initial"][0] for s in late) / len(late),
        "p_last_initial_residual": sum(s["initial"][-1] for s in late) / len(late),
        **{f"{part}_s": statistics.median(v[i] for v in splits) if splits else None
           for i, part in enumerate(FLUID_PARTS)},
        "step_cpu_s": statistics.median(cpu) if cpu else None,
    }
