"""The compiled contact, injection and collision-counting models on particles
in still water (openfoam/tests/demEval): the case's cloud evolves alone, the
water does not move.  For tests and for users checking contact settings
(restitution, friction, DEM step) on a generated case."""
from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import NamedTuple

import numpy as np

from . import foamenv
from .post.readers import collision_counts

EVAL_APP = foamenv.PLATFORMS / "bin" / "demEval"
# Columns of one particle in the output: tag, x, y, z, U, omega, d, the
# dispersion model's fluctuation u' and eddy clock tTurb
TAG, POS, VEL, SPIN, DIAM, UTURB, TTURB = 0, slice(1, 4), slice(4, 7), slice(7, 10), 10, slice(11, 14), 14
N_COLUMNS = 15


class State(NamedTuple):
    """One printed step: time, particle rows (sorted by tag), and the divided
    method's totals: solid volume given to the cells, particle volume, and
    the momentum the step gave the water."""
    t: float
    rows: np.ndarray
    solid: float
    particle_volume: float
    momentum_source: np.ndarray
    cells: np.ndarray  # with cells=True: rows (x, y, z, V, solid, S_k, S_eps)


def write_particles(path: Path, particles) -> None:
    """particles: rows (x, y, z, ux, uy, uz, wx, wy, wz, d), SI."""
    rows = [tuple(float(v) for v in row) for row in particles]
    if any(len(row) != 10 for row in rows):
        raise ValueError("each particle needs x y z ux uy uz wx wy wz d")
    lines = [f"{len(rows)}", "("] + ["(" + " ".join(repr(v) for v in row) + ")" for row in rows] + [")"]
    path.write_text("\n".join(lines) + "\n")


def evolve(case: Path, particles, steps: int, every: int = 1, n_procs: int = 1, k: float = 0.0,
           epsilon: float = 1.0, cells: bool = False, timeout: float | None = None) -> list[State]:
    """Run demEval on `case` (its mesh, decomposed if n_procs > 1) with the
    given particles for `steps` CFD steps, in still water with uniform k and
    epsilon; return the printed states.  `timeout` (s): a hang guard."""
    case = Path(case)
    particle_file = case / "demParticles"
    write_particles(particle_file, particles)
    cmd = [str(EVAL_APP), "-case", str(case), "-particles", str(particle_file.resolve()), "-steps", str(steps),
           "-every", str(every), "-k", repr(float(k)), "-epsilon", repr(float(epsilon))]
    if cells:
        cmd.append("-cells")
    if n_procs > 1:
        cmd = ["mpirun", "-np", str(n_procs), *cmd, "-parallel"]
    out = subprocess.run(cmd, capture_output=True, text=True, env=foamenv.environment(), timeout=timeout)
    (case / "log.demEval").write_text(out.stdout + out.stderr)
    if out.returncode != 0:
        raise RuntimeError(f"demEval failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}")
    states = []
    for line in out.stdout.splitlines():
        if line.startswith('{"t"'):
            state = json.loads(line)
            rows = np.array(state["p"], dtype=float).reshape(-1, N_COLUMNS)
            states.append(State(state["t"], rows[np.argsort(rows[:, TAG])], state["solid"], state["Vp"],
                                np.array(state["UTrans"]), np.array(state["cells"], dtype=float).reshape(-1, 7)))
    return states


def impact_totals(case: Path) -> dict:
    """The window's contact starts of the whole demEval run by normal impact
    speed (collisionCounter output): {'edges' (m/s), 'pp', 'pw' (counts per
    bin), 'pp_impacts', 'pw_impacts' (above its impactSpeed)}."""
    counts = collision_counts(Path(case))
    return {"edges": counts["impact_speed_edges"].tolist(),
            "pp": counts["pp_bins"].sum(axis=0).astype(int).tolist(),
            "pw": counts["pw_bins"].sum(axis=0).astype(int).tolist(),
            "pp_impacts": int(counts["pp_window_impacts"].sum()),
            "pw_impacts": int(counts["pw_window_impacts"].sum())}


def collision_totals(case: Path) -> dict[str, int]:
    """Collision counts of the whole demEval run (collisionCounter output)."""

    counts = collision_counts(Path(case))
    return {name: int(counts[name].sum()) for name in ("pp_window", "pw_window", "pp_all", "pw_all")}
