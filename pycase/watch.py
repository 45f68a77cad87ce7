"""Watching the solver: its log for divergence (the diagnosis that stops
a run whose numbers have blown up, before it writes them), and its CPU time
for a hang (computing without printing)."""
from __future__ import annotations

import math
import os
from pathlib import Path

from .logs import CONTINUITY, COURANT, KINETIC, MASS, RESIDUAL, TIME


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


def session_cpu_seconds(session: int) -> float:
    """CPU seconds (user + system) used so far by the living processes of
    `session`: the solver, or mpirun and its ranks (the solver runs in a
    session of its own)."""
    tick = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            text = stat.read_text()
        except OSError:
            continue  # gone meanwhile
        fields = text[text.rindex(")") + 2:].split()  # from field 3 (state) on; the name may hold spaces
        if int(fields[3]) == session:  # field 6, the session
            total += (int(fields[11]) + int(fields[12])) / tick  # fields 14 and 15, utime and stime
    return total


class HangWatch:
    """Says when the solver computes without printing: HANG_CPU_S seconds of
    CPU time since its last output line.  A step prints some fifty lines
    and takes at most a few seconds (3.6 s for the paper's 1 mm case, the
    dearest), so that is a solver stuck in a loop, e.g. a particle tracked
    into a face forever.  CPU time, not the clock: a suspended run (SIGSTOP,
    a Slurm suspend) uses none and is not taken for hung."""

    HANG_CPU_S = 600.0

    def __init__(self, session: int, cpu_seconds=session_cpu_seconds):
        self.session, self.cpu_seconds = session, cpu_seconds
        self.lines_seen = -1
        self.cpu_at_last_line = 0.0

    def check(self, lines: int, time: float) -> str | None:
        """A diagnosis if the solver has printed nothing new (its output line
        count is still `lines`) for HANG_CPU_S of CPU time, else None."""
        cpu = self.cpu_seconds(self.session)
        if lines != self.lines_seen:
            self.lines_seen, self.cpu_at_last_line = lines, cpu
            return None
        silent = cpu - self.cpu_at_last_line
        if silent > self.HANG_CPU_S:
            return (f"the solver has printed nothing for {silent:.0f} s of CPU time after t = {time:g} s: it is "
                    f"stuck in a loop (e.g. a particle tracked into a face forever; the flat DEM loop's "
                    f"tracking did so before it stopped at the wall)")
        return None
