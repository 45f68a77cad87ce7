"""The compiled particle-force classes on one particle in a prescribed shear
flow (openfoam/tests/particleForcesEval), for tests and for users comparing
force models in a generated case."""
from __future__ import annotations

import json
import subprocess
from pathlib import Path

from . import foamenv

EVAL_APP = foamenv.PLATFORMS / "bin" / "particleForcesEval"


def _vec(v) -> str:
    return "(" + " ".join(repr(float(x)) for x in v) + ")"


def evaluate(case: Path, *, position=(0.0, 0.0, 0.3), up=(0.0, 0.0, 0.0), spin=(0.0, 0.0, 0.0),
             u_turb=(0.0, 0.0, 0.0), uc0: float = 0.0, shear: float = 0.0, strain: float = 0.0, d: float = 2e-3, rho_p: float = 2450.0,
             alpha: float = 1.0, pressure_gradient=(0.0, 0.0, 0.0), steps: int = 0, dt: float = 1e-4) -> dict:
    """Forces of the case's particleForces on one particle, the carrier
    velocity being (uc0 + shear x + strain z) e_z, its volume fraction
    alpha and the gradient of its pressure less the hydrostatic head
    pressure_gradient (Pa/m), both uniform, and the random walk's u' held by the
    particle u_turb (added to the carrier velocity it sees); then, for `steps` steps of `dt`, the
    spin under the cloud functions (fluid torque).  Needs the case's mesh."""
    args = [str(EVAL_APP), "-case", str(case), "-position", _vec(position), "-Up", _vec(up),
            "-spin", _vec(spin), "-UTurb", _vec(u_turb), "-Uc0", repr(float(uc0)), "-shear", repr(float(shear)), "-strain", repr(float(strain)),
            "-d", repr(float(d)), "-rhoP", repr(float(rho_p)), "-alpha", repr(float(alpha)),
            "-pressureGradient", _vec(pressure_gradient), "-steps", str(int(steps)), "-dt", repr(float(dt))]
    out = subprocess.run(args, capture_output=True, text=True, env=foamenv.environment())
    if out.returncode != 0:
        raise RuntimeError(f"particleForcesEval failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}")
    line = next(line for line in reversed(out.stdout.splitlines()) if line.startswith("{"))
    return json.loads(line)


def evaluate_states(case: Path, states, *, position=(0.002, 0.001, 0.3), d: float = 2e-3,
                    rho_p: float = 2450.0) -> list[dict]:
    """The forces of the case's particleForces for many states in one run of
    the application: each state (uc0, shear, up, spin, u_turb) is a carrier
    (uc0 + shear (x - x_p)) e_z, so that the particle sees uc0, and the
    particle's velocity, spin and random-walk u'; the particle sits at the
    centre of the cell holding `position` (x_p its x).  One dict per state: Uc (u' included), Re, and each
    force's Su and Sp."""
    lines = []
    for uc0, shear, up, spin, u_turb in states:
        values = [uc0, shear, *up, *spin, *u_turb]
        lines.append(" ".join(repr(float(v)) for v in values))
    path = Path(case) / "forceStates"
    path.write_text(f"{len(lines)}\n" + "\n".join(lines) + "\n")
    args = [str(EVAL_APP), "-case", str(case), "-states", str(path), "-position", _vec(position),
            "-d", repr(float(d)), "-rhoP", repr(float(rho_p))]
    out = subprocess.run(args, capture_output=True, text=True, env=foamenv.environment())
    if out.returncode != 0:
        raise RuntimeError(f"particleForcesEval failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}")
    results = [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]
    if len(results) != len(lines):
        raise RuntimeError(f"particleForcesEval answered {len(results)} of {len(lines)} states")
    return results
