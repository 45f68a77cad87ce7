"""Readers of what OpenFOAM writes: function-object output, the plane and
slab samples and the particle cloud (through pyvista); the solver log is
read in pycase.logs (through PyFoam)."""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
from foamlib import FoamFile


_VECTOR = re.compile(r"\(([^()]*)\)")

# A run's results/ file of the particles in the slab round the profile plane
# at the window's end (written by post.results.write_plane_particles)
PLANE_PARTICLES_FILE = "profile_plane_particles.csv"

# s: written times are the steps' decimal strings, a window's ends sums of them
TIME_SLACK = 1e-9


def gravity(run_dir: Path) -> np.ndarray:
    """The case's own gravity vector (m/s^2, constant/g)."""
    return np.asarray(FoamFile(Path(run_dir) / "constant" / "g")["value"], dtype=float)


def in_window(t, t_lo: float, t_hi: float):
    """Whether a written time (a number or an array) lies in [t_lo, t_hi]."""
    return (t >= t_lo - TIME_SLACK) & (t <= t_hi + TIME_SLACK)


def steps_in_window(t, t_lo: float, t_hi: float, dt: float):
    """Whether the CFD step ending at t, covering (t - dt, t], lies in the
    window (t_lo, t_hi]: half a step of slack for the written times' rounding."""
    return (t > t_lo + dt / 2) & (t <= t_hi + dt / 2)


def surface_field_value(run_dir: Path, name: str) -> dict[str, np.ndarray]:
    """Time series of a surfaceFieldValue function object: {'t': ..., column: ...}.
    Restarts write further files (surfaceFieldValue_<t>.dat, or new start-time
    folders); they are merged, a later file winning for a repeated time."""
    rows: dict[float, list[float]] = {}
    header: list[str] = []
    files = sorted((run_dir / "postProcessing" / name).glob("*/surfaceFieldValue*.dat"),
                   key=lambda p: (float(p.parent.name), p.stat().st_mtime))
    for path in files:
        for line in path.read_text().splitlines():
            if line.startswith("# Time"):
                header = [h.strip() for h in line[1:].split("\t") if h.strip()]
            elif line and not line.startswith("#"):
                line = _VECTOR.sub(lambda m: m.group(1), line)
                values = [float(v) for v in line.split()]
                rows[values[0]] = values[1:]
    if not rows:
        raise FileNotFoundError(f"no output of function object {name!r} under {run_dir / 'postProcessing'}")
    times = np.array(sorted(rows))
    data = np.array([rows[t] for t in times])
    out = {"t": times}
    col = 0
    for head in header[1:]:
        width = 3 if "(U" in head else 1
        out[head] = data[:, col] if width == 1 else data[:, col:col + width]
        col += width
    return out


# Columns older momentumBalance files lack, with the value they stood for:
# before the pressure-gradient option every run gave the water the whole gradient.
MOMENTUM_BALANCE_DEFAULTS = {"pressureOnSolids_N": 0.0}


def momentum_balance(run_dir: Path, name: str = "momentumBalance") -> dict:
    """The momentumBalance function object's output (every CFD step in runs
    made before casegen.MOMENTUM_BALANCE_STEPS, every 10th since):
    {'header': {key: value} (the slab's face layers, areas, volume),
    't': ..., column: ...}.  Restart folders are merged, the later start
    winning for a repeated time; a line cut by an interruption is skipped.
    A column an older file lacks is MOMENTUM_BALANCE_DEFAULTS' value there
    (NaN for any other)."""
    rows: dict[float, dict[str, float]] = {}
    header: dict[str, float] = {}
    names: dict[str, None] = {}
    folder = run_dir / "postProcessing" / name
    for path in sorted(folder.glob("*/momentumBalance.dat"), key=lambda p: float(p.parent.name)):
        columns: list[str] = []
        for line in path.read_text().splitlines():
            if line.startswith("# Time"):
                columns = line[1:].split()[1:]
                names.update(dict.fromkeys(columns))
            elif line.startswith("#"):  # "# zLow_m   : 1.7", or a title
                key, _, value = line[1:].partition(":")
                try:
                    header[key.strip()] = float(value)
                except ValueError:
                    pass
            elif line.strip():
                values = [float(v) for v in line.split()]
                if len(values) == len(columns) + 1:
                    rows[values[0]] = dict(zip(columns, values[1:]))
    if not rows:
        raise FileNotFoundError(f"no output of function object {name!r} under {folder}")
    names.update(dict.fromkeys(MOMENTUM_BALANCE_DEFAULTS))
    times = np.array(sorted(rows))
    return {"header": header, "t": times,
            **{c: np.array([rows[t].get(c, MOMENTUM_BALANCE_DEFAULTS.get(c, math.nan)) for t in times])
               for c in names}}


def collision_counts(run_dir: Path, cloud: str = "kinematicCloud") -> dict[str, np.ndarray]:
    """Per-CFD-step collision counts of the collisionCounter cloud function:
    {'t', 'pp_window', 'pw_window', 'pp_all', 'pw_all', 'pp_window_impacts',
    'pw_window_impacts' (contacts in the window faster than its impactSpeed),
    'pp_bins', 'pw_bins' (steps x bins: the window's contacts by normal
    impact speed), 'impact_speed_edges' (m/s), 'impact_speed' (m/s)}.  Runs
    written before the impact speeds were counted give NaN impacts and no
    bins.  Restart folders are merged, the later start winning for a
    repeated time."""
    rows: dict[float, list[float]] = {}
    edges: list[float] = []
    impact_speed = math.nan
    folder = run_dir / "postProcessing" / "lagrangian" / cloud / "collisionCounter"
    for path in sorted(folder.glob("*/collisions.dat"), key=lambda p: float(p.parent.name)):
        width = 5
        for line in path.read_text().splitlines():
            if line.startswith("# impactSpeedEdges"):
                edges = [float(v) for v in line.split()[2:]]
                width = 7 + 2 * len(edges)
            elif line.startswith("# impactSpeed "):
                impact_speed = float(line.split()[2])
            elif line and not line.startswith("#"):
                values = [float(v) for v in line.split()]
                if len(values) == width:  # a line cut by an interruption is skipped
                    rows[values[0]] = values[1:]
    times = np.array(sorted(rows))
    n = len(edges)
    # rows of an older format (no impacts) padded with NaN
    data = np.array([rows[t] + [math.nan] * (6 + 2 * n - len(rows[t])) for t in times]).reshape(-1, 6 + 2 * n)
    return {"t": times, "pp_window": data[:, 0], "pw_window": data[:, 1],
            "pp_all": data[:, 2], "pw_all": data[:, 3],
            "pp_window_impacts": data[:, 4], "pw_window_impacts": data[:, 5],
            "pp_bins": data[:, 6:6 + n], "pw_bins": data[:, 6 + n:],
            "impact_speed_edges": np.array(edges), "impact_speed": impact_speed}


def slab_samples(run_dir: Path, cloud: str = "kinematicCloud") -> dict[float, dict]:
    """Particles in the slab round the profile plane, per sampled time
    (slabSampler output): {t: {'points', 'U', 'd'}}."""
    out = {}
    folder = run_dir / "postProcessing" / "lagrangian" / cloud / "slabSampler"
    for path in folder.glob("*/particles.dat") if folder.exists() else []:
        lines = [line for line in path.read_text().splitlines() if line and not line.startswith("#")]
        data = np.array([[float(v) for v in line.split()] for line in lines]).reshape(-1, 7)
        out[float(path.parent.name)] = {"points": data[:, :3], "U": data[:, 3:6], "d": data[:, 6]}
    return dict(sorted(out.items()))


def plane_samples(run_dir: Path, name: str = "profilePlane", surface: str = "zProfile") -> dict:
    """The profile plane's cut faces with their cell values, per write time
    (surfaces function object, vtk format, read with pyvista): {t: PolyData}."""
    import pyvista as pv

    out = {}
    folder = run_dir / "postProcessing" / name
    for path in folder.glob(f"*/{surface}.vtp") if folder.exists() else []:
        try:
            out[float(path.parent.name)] = pv.read(path)
        except ValueError:
            continue
    return dict(sorted(out.items()))


def cloud_at_times(run_dir: Path, times: list[float], cloud: str = "kinematicCloud") -> dict[float, dict]:
    """Particle positions, velocities and diameters at written times (pyvista)."""
    import pyvista as pv

    foam = run_dir / "case.foam"
    foam.touch()
    reader = pv.OpenFOAMReader(str(foam))
    reader.reader.EnableAllLagrangianArrays()
    out = {}
    for t in times:
        reader.set_active_time_value(t)
        data = reader.read()
        try:
            c = data["lagrangian"][cloud]
        except (KeyError, TypeError):
            c = None
        if c is None or c.n_points == 0:
            out[t] = {"points": np.zeros((0, 3)), "U": np.zeros((0, 3)), "d": np.zeros(0)}
        else:
            out[t] = {"points": np.asarray(c.points), "U": np.asarray(c.point_data["U"]),
                      "d": np.asarray(c.point_data["d"])}
    return out


def read_columns(path: Path) -> dict[str, np.ndarray]:
    """A CSV file of numbers (profiles.csv, collisions.csv) as columns; empty values as NaN."""
    import csv

    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {k: np.array([float(r[k]) if r[k] not in ("", "nan") else np.nan for r in rows]) for k in rows[0]}


def summary_of(run_dir: Path) -> dict:
    """A post-processed run's results/summary.json."""
    import json

    return json.loads((Path(run_dir) / "results" / "summary.json").read_text())


def profiles_of(run_dir: Path) -> dict[str, np.ndarray]:
    """A post-processed run's results/profiles.csv, as columns."""
    return read_columns(Path(run_dir) / "results" / "profiles.csv")


def read_results(run_dir: Path) -> tuple[dict, dict[str, np.ndarray]]:
    """A post-processed run's results/summary.json and results/profiles.csv."""
    return summary_of(run_dir), profiles_of(run_dir)
