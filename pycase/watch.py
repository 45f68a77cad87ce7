"""Watching the solver's log for divergence: the diagnosis that stops a
run whose numbers have blown up, before it writes them."""
from __future__ import annotations

import math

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
