"""Radial profiles, pressure drop and run summary (docs/run-directory.md).

Averages are over the config's window [average_start, average_end]; each
quantity's standard error comes from batch means: the window's samples are cut
into `N_BATCHES` consecutive batches, whose means are treated as independent.
"""
from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import numpy as np

from .. import foamenv, plots, render
from ..atomic import atomic_write
from ..formulas import u_rms
from ..casegen import case_parameters, read_config
from ..logs import fluid_cost, solver_log
from ..timedirs import latest_time
from .readers import (PLANE_PARTICLES_FILE, cloud_at_times, collision_counts, gravity, in_window, momentum_balance,
                      plane_samples, read_columns, slab_samples, steps_in_window, surface_field_value)

N_BATCHES = 5


def batch_mean(samples: np.ndarray, n_batches: int = N_BATCHES) -> tuple[float, float]:
    """Mean and its standard error from batch means (NaN error if too few samples)."""
    samples = np.asarray(samples, dtype=float)
    samples = samples[np.isfinite(samples)]
    if samples.size == 0:
        return math.nan, math.nan
    if samples.size < 2 * n_batches:
        err = samples.std(ddof=1) / math.sqrt(samples.size) if samples.size > 1 else math.nan
        return float(samples.mean()), float(err)
    batches = np.array([b.mean() for b in np.array_split(samples, n_batches)])
    return float(batches.mean()), float(batches.std(ddof=1) / math.sqrt(n_batches))


def equal_area_edges(n_bins: int) -> np.ndarray:
    """r/R bin edges of n rings of equal area."""
    return np.sqrt(np.arange(n_bins + 1) / n_bins)


def ring_centres(edges: np.ndarray) -> np.ndarray:
    """r/R of each ring's area-median circle, sqrt((r_i^2 + r_(i+1)^2)/2)."""
    return np.sqrt(0.5 * (edges[1:] ** 2 + edges[:-1] ** 2))


def ring_means(r_over_r: np.ndarray, values: np.ndarray, edges: np.ndarray,
               weights: np.ndarray | None = None) -> np.ndarray:
    """Mean of values in each ring [edges[i], edges[i+1]) of r/R, weighted by
    weights (face areas for an area average; None: plain mean, e.g. over
    particles); NaN for an empty ring.  Points beyond the last edge (the
    faceted wall's corners) count in the last ring."""
    idx = np.clip(np.digitize(r_over_r, edges) - 1, 0, len(edges) - 2)
    weights = np.ones_like(values, dtype=float) if weights is None else np.asarray(weights, dtype=float)
    total = np.bincount(idx, weights=weights, minlength=len(edges) - 1)
    weighted = np.bincount(idx, weights=weights * values, minlength=len(edges) - 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(total > 0, weighted / total, np.nan)


def section_ring_means(section, radius: float, edges: np.ndarray, subdivide: int = 2) -> dict[str, np.ndarray]:
    """Area averages of a cut plane's face values over the rings of r/R: each
    face is split along the ring circles (pyvista clip on r), so a face that
    straddles two rings counts in each by its area there.  The faces are first
    subdivided (4^subdivide triangles each) because the clip follows r
    interpolated linearly over a triangle: on the quick mesh's 1.7 mm faces the
    inner disc came out 1.4 % small without, 0.1 % with subdivide=2.  Faces
    beyond r = R (the faceted wall's corners) count in the last ring."""
    cut = section.triangulate().subdivide(subdivide, "linear") if subdivide else section.triangulate()
    cut.point_data["r_over_R"] = np.hypot(cut.points[:, 0], cut.points[:, 1]) / radius
    names = list(section.cell_data.keys())
    out = {name: np.full((len(edges) - 1, *np.shape(section.cell_data[name])[1:]), np.nan) for name in names}
    for i, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        ring = cut.clip_scalar(scalars="r_over_R", value=lo, invert=False) if lo > 0 else cut
        if i < len(edges) - 2:
            ring = ring.clip_scalar(scalars="r_over_R", value=hi, invert=True)
        if ring.n_cells == 0:
            continue
        area = np.asarray(ring.compute_cell_sizes(length=False, volume=False)["Area"])
        for name in names:
            out[name][i] = np.average(np.asarray(ring.cell_data[name], dtype=float), weights=area, axis=0)
    return out


def radial_profiles(run_dir: Path, cfg) -> tuple[list[str], list[list[float]]]:
    """Profiles over r/R at the profile plane: header and rows (SI)."""
    t_lo, t_hi = cfg.timing.average_start, cfg.timing.average_end
    radius = cfg.mesh.diameter / 2.0
    edges = equal_area_edges(cfg.sampling.n_bins)
    centres = ring_centres(edges)
    samples = {t: s for t, s in plane_samples(run_dir).items() if in_window(t, t_lo, t_hi)}
    if not samples:
        folder = run_dir / "postProcessing" / "profilePlane"
        legacy = sorted(folder.glob("*/*.raw")) if folder.exists() else []
        raise FileNotFoundError(
            f"no profile-plane samples (zProfile.vtp) in {folder} within the averaging window "
            f"{t_lo:g}-{t_hi:g} s" + (": this run was sampled in the old raw format, which has no face areas; "
                                      "re-sample its written times: copy cases/verticalPipe/system/sampling into the "
                                      "run's system/ and run `postProcess -fields '(U.water k.water alpha.water p)'` "
                                      "in the run directory" if legacy else ""))
    per_time = {"alpha_p": [], "Uz_fluid_m_s": [], "u_rms_m_s": [], "Uz_particle_m_s": []}
    for t, s in samples.items():
        s.cell_data["u_rms"] = u_rms(s.cell_data["k.water"])
        rings = section_ring_means(s, radius, edges)
        per_time["alpha_p"].append(1.0 - rings["alpha.water"])
        per_time["Uz_fluid_m_s"].append(rings["U.water"][:, 2])
        per_time["u_rms_m_s"].append(rings["u_rms"])
    z_plane = case_parameters(cfg)["zProfile"]
    if cfg.cv > 0 and samples:
        # The slab sampler's output where the run has it, else the written clouds
        slabs = {t: c for t, c in slab_samples(run_dir).items() if in_window(t, t_lo, t_hi)}
        clouds = slabs or cloud_at_times(run_dir, list(samples))
        for c in clouds.values():
            sel = np.abs(c["points"][:, 2] - z_plane) <= cfg.sampling.slab_half_width
            r = np.hypot(c["points"][sel, 0], c["points"][sel, 1]) / radius
            per_time["Uz_particle_m_s"].append(ring_means(r, c["U"][sel, 2], edges))  # particle average
    header = ["r_over_R"]
    columns = [centres]
    for name, series in per_time.items():
        arr = np.array(series) if series else np.full((1, len(centres)), np.nan)
        stats = [batch_mean(arr[:, i]) for i in range(len(centres))]
        header += [name, f"{name}_stderr"]
        columns += [np.array([m for m, _ in stats]), np.array([e for _, e in stats])]
    return header, [list(map(float, row)) for row in zip(*columns)]


def pressure_drop(run_dir: Path, cfg) -> dict:
    """Static pressure drop between the two pressure planes, in Pa, and I."""
    low = surface_field_value(run_dir, "pressurePlaneLow")
    high = surface_field_value(run_dir, "pressurePlaneHigh")
    t = low["t"]
    window = in_window(t, cfg.timing.average_start, cfg.timing.average_end)
    params = case_parameters(cfg)
    dz = params["zPressureHigh"] - params["zPressureLow"]
    # The solver's p is the kinematic dynamic pressure (p_static - rho_f g.x)/rho_f;
    # the static drop adds the water column back: rho_f g.(x_low - x_high).
    g = gravity(run_dir)
    column = cfg.rho_f * float(np.dot(g, [0.0, 0.0, -dz]))
    dp = (low["areaAverage(p)"] - high["areaAverage(p)"]) * cfg.rho_f + column
    dp_mean, dp_err = batch_mean(dp[window])
    u_mean, u_err = batch_mean(high["areaAverage(U.water)"][window, 2])
    # How much dp moves from one CFD step to the next: the standard deviation
    # of the window's step values and the rms change between consecutive steps
    # (sqrt(2) x the standard deviation for white noise, ~0 for a smooth signal)
    steps = dp[window]
    return {
        "series": {"t": t, "dp_series_Pa": dp},
        "z_low_m": params["zPressureLow"], "z_high_m": params["zPressureHigh"],
        "dp_Pa": dp_mean, "dp_Pa_stderr": dp_err,
        "dp_Pa_step_std": float(np.std(steps)) if len(steps) > 1 else math.nan,
        "dp_Pa_step_change_rms": float(np.sqrt(np.mean(np.diff(steps) ** 2))) if len(steps) > 1 else math.nan,
        "water_column_Pa": column,
        "I_total": dp_mean / column, "I_total_stderr": dp_err / column,
        "I_excess": (dp_mean - column) / column, "I_excess_stderr": dp_err / column,
        "Uz_fluid_mean_plane_m_s": u_mean, "Uz_fluid_mean_plane_m_s_stderr": u_err,
        "n_samples": int(window.sum()),
    }


# momentumBalance's columns in its order (N unless named) and their summary.json keys
BALANCE_TERMS = {"pressure_N": "pressure_N", "gravity_N": "gravity_N",
                 "pressureOnSolids_N": "pressure_on_solids_N", "viscous_N": "viscous_N",
                 "wallShear_N": "wall_shear_N", "exchange_N": "exchange_N", "momentumFlux_N": "momentum_flux_N",
                 "unsteady_N": "unsteady_N", "residual_N": "residual_N",
                 "solidsVolume_m3": "solids_volume_m3", "solidsBuoyantWeight_N": "solids_buoyant_weight_N",
                 "tauWall_Pa": "tau_w_Pa", "alphaWall": "alpha_wall", "nutWall_m2_s": "nut_wall_m2_s",
                 "kWallCell_m2_s2": "k_wall_cell_m2_s2"}


def momentum_balance_summary(run_dir: Path, cfg) -> dict | None:
    """The water's axial momentum balance in the slab between the face layers
    nearest to the pressure planes (momentumBalance function object), each
    term's window mean with its batch-means error, and what follows from it:
    the residual as a fraction of the pressure force, the wall shear stress
    tau_w, and the frictional gradient two ways: from the pressure force less
    the water column and the solids' buoyant weight, (P + G + W_s)/(A L), and
    from the wall shear, tau_w (wall area)/(A L) = 4 tau_w/D for a round pipe.
    None for a run without the function object (older runs)."""
    try:
        data = momentum_balance(run_dir)
    except FileNotFoundError:
        return None
    head = data["header"]
    t_lo, t_hi = cfg.timing.average_start, cfg.timing.average_end
    dt = cfg.timing.dt_cfd
    sel = steps_in_window(data["t"], t_lo, t_hi, dt)
    length = head["zHigh_m"] - head["zLow_m"]
    area = 0.5 * (head["areaLow_m2"] + head["areaHigh_m2"])
    out = {"z_low_m": head["zLow_m"], "z_high_m": head["zHigh_m"], "length_m": length, "area_m2": area,
           "wall_area_m2": head["wallArea_m2"], "n_steps": int(sel.sum())}  # the sampled steps
    for column, key in BALANCE_TERMS.items():
        out[key], out[f"{key}_stderr"] = batch_mean(data[column][sel])
    pressure = data["pressure_N"][sel]
    out["residual_fraction_of_pressure"] = out["residual_N"] / out["pressure_N"] if out["pressure_N"] else math.nan
    friction = (pressure + data["gravity_N"][sel] + data["solidsBuoyantWeight_N"][sel]) / (area * length)
    out["frictional_gradient_Pa_m"], out["frictional_gradient_Pa_m_stderr"] = batch_mean(friction)
    wall = data["tauWall_Pa"][sel] * head["wallArea_m2"] / (area * length)
    out["frictional_gradient_from_tau_w_Pa_m"], out["frictional_gradient_from_tau_w_Pa_m_stderr"] = batch_mean(wall)
    return out


COLLISION_COLUMNS = ("pp_window", "pw_window", "pp_all", "pw_all", "pp_window_impacts", "pw_window_impacts")


def collision_series(steps: dict[str, np.ndarray], cfg) -> dict[str, np.ndarray]:
    """Collision counts per sampling interval (the write interval, 0.05 s),
    from the per-step counts (readers.collision_counts):
    {'t_start', 't_end', column: counts} for the intervals the run covered."""
    width = cfg.timing.write_interval
    n = int(math.floor(steps["t"].max() / width + 1e-6)) if steps["t"].size else 0
    t_start = np.arange(n) * width
    # Step ending at t belongs to the interval (t_start, t_start + width]
    index = np.ceil(steps["t"] / width - 1e-6).astype(int) - 1
    out = {"t_start": t_start, "t_end": t_start + width}
    for name in COLLISION_COLUMNS:
        counts = steps.get(name, np.full(steps["t"].size, np.nan))  # NaN: not counted by this run
        out[name] = np.bincount(index[index < n], weights=counts[index < n], minlength=n)[:n]
    for kind in ("pp", "pw"):  # the window's contacts by impact speed, per interval
        bins = steps.get(f"{kind}_bins", np.zeros((steps["t"].size, 0)))
        out[f"{kind}_bins"] = np.array([np.bincount(index[index < n], weights=bins[index < n, j], minlength=n)[:n]
                                        for j in range(bins.shape[1])]).T.reshape(n, bins.shape[1])
    return out


def collision_rates(steps: dict[str, np.ndarray], cfg) -> dict:
    """Collision rates (1/s) over the averaging window, from the counts of
    its CFD steps, with the standard error of N_BATCHES batch means, as for
    the profiles and the pressure drop (batches of the 0.05 s write interval
    gave only 2 on a 0.1 s window: an error from one degree of freedom)."""
    t_lo, t_hi = cfg.timing.average_start, cfg.timing.average_end
    dt = cfg.timing.dt_cfd
    sel = steps_in_window(steps["t"], t_lo, t_hi, dt)
    out = {"window_z_m": list(cfg.sampling.collision_window), "n_steps": int(sel.sum()),
           "n_batches": N_BATCHES}
    for name in COLLISION_COLUMNS:
        if name not in steps or np.isnan(steps[name][sel]).all():  # a run from before impacts were counted
            continue
        mean, err = batch_mean(steps[name][sel] / dt)
        out[f"{name}_per_s"], out[f"{name}_per_s_stderr"] = mean, err
        out[f"{name}_total"] = int(np.nansum(steps[name]))
    # What a collision is (docs/models.md, Contacts): the window's contact
    # starts by normal impact speed, over the averaging window
    if np.size(steps.get("impact_speed_edges", [])):
        out["impact_speed_m_s"] = steps["impact_speed"]
        out["impact_speed_edges_m_s"] = steps["impact_speed_edges"].tolist()
        for kind in ("pp", "pw"):
            out[f"{kind}_window_by_impact_speed"] = np.nansum(steps[f"{kind}_bins"][sel], axis=0).astype(int).tolist()
    return out


def profile_plane_particles(run_dir: Path, cfg) -> dict | None:
    """The particles in the slab round the profile plane (slabSampler, every
    write interval) at the samples of the averaging window, and the first
    sample with any: whether the particles had reached the plane for the whole
    window, which a profile or trend needs.  None without slab samples."""
    samples = slab_samples(run_dir)
    if not samples:
        return None
    t_lo, t_hi = cfg.timing.average_start, cfg.timing.average_end
    counts = {t: int(len(c["d"])) for t, c in samples.items()}
    window = {t: n for t, n in counts.items() if in_window(t, t_lo, t_hi)}
    first = next((t for t, n in counts.items() if n > 0), None)
    return {"first_sample_with_particles_s": first, "window_sample_times_s": list(window),
            "window_counts": list(window.values()),
            "present_throughout_window": bool(window) and min(window.values()) > 0}


def bead_centre_profile(run_dir: Path, cfg) -> dict | None:
    """Where the beads are, by their centres: the bead centres in the slab
    round the profile plane (slabSampler) counted in the profiles' equal-area
    rings at each sample of the averaging window, each ring's count over the
    mean ring's (1 everywhere for beads spread evenly over the section), with
    its batch-means error.  The Eulerian alpha_p of profiles.csv is each
    cell's share of bead volume and depends on how volume reaches the cells
    (the spread, the smoothing); this does not.  None without slab samples
    in the window or without beads in them."""
    t_lo, t_hi = cfg.timing.average_start, cfg.timing.average_end
    samples = {t: c for t, c in slab_samples(run_dir).items() if in_window(t, t_lo, t_hi)}
    edges = equal_area_edges(cfg.sampling.n_bins)
    radius = cfg.mesh.diameter / 2.0
    counts = np.array([np.histogram(np.hypot(c["points"][:, 0], c["points"][:, 1]) / radius, bins=edges)[0]
                       for c in samples.values()], dtype=float).reshape(-1, len(edges) - 1)
    if not counts.sum():
        return None
    relative = counts / (counts.sum() / (len(samples) * counts.shape[1]))
    stats = [batch_mean(relative[:, i]) for i in range(counts.shape[1])]
    return {"r_over_R": ring_centres(edges).tolist(),
            "relative_density": [m for m, _ in stats], "relative_density_stderr": [e for _, e in stats],
            "samples": len(samples), "beads_per_sample": float(counts.sum() / len(samples))}


PLANE_PARTICLES_COLUMNS = ("t_s", "x_m", "y_m", "z_m", "Ux_m_s", "Uy_m_s", "Uz_m_s", "d_m")


def write_plane_particles(run_dir: Path, cfg, dest: Path) -> Path | None:
    """dest/results/profile_plane_particles.csv: the particles within the slab
    round the profile plane (slabSampler) at its last sample in the averaging
    window, for the cross-section pictures (paper Figs. 3, 7, 11); tens to
    hundreds of rows, so it is published with the run.  None when no sample
    lies in the window (or the run has no particles)."""
    t_lo, t_hi = cfg.timing.average_start, cfg.timing.average_end
    samples = {t: c for t, c in slab_samples(run_dir).items() if in_window(t, t_lo, t_hi)}
    if not samples:
        return None
    t, cloud = max(samples.items())
    buf = io.StringIO()
    writer = csv.writer(buf)
    writer.writerow(PLANE_PARTICLES_COLUMNS)
    for point, velocity, d in zip(cloud["points"], cloud["U"], cloud["d"]):
        writer.writerow([f"{t:.6g}", *(f"{v:.6g}" for v in (*point, *velocity, d))])
    path = Path(dest) / "results" / PLANE_PARTICLES_FILE
    atomic_write(path, buf.getvalue())
    return path


def _window_fluid_cost(run_dir: Path, cfg) -> dict | None:
    """What the fluid's step cost over the averaging window (logs.fluid_cost:
    pressure iterations a step, initial residuals, the fluid split); None
    when the log has no pressure solve there."""
    try:
        return fluid_cost(run_dir / f"log.{foamenv.SOLVER}", cfg.timing.average_end - cfg.timing.average_start)
    except ValueError:
        return None


def post_process(run_dir: Path, timings: dict | None = None) -> dict:
    """Write results/summary.json and results/profiles.csv; return the summary."""
    run_dir = Path(run_dir)
    cfg = read_config(run_dir)
    record = json.loads((run_dir / "case.json").read_text())
    previous = run_dir / "results" / "summary.json"
    if timings is None and previous.exists():
        # post-processed again (`run-case post`): keep the runner's timings of the run
        timings = {key: value for key, value in json.loads(previous.read_text()).get("wall_time_s", {}).items()
                   if key not in ("solver_execution_time_s", "solver_clock_time_s", "solver_starts")}
    log = solver_log(run_dir, foamenv.SOLVER)
    header, rows = radial_profiles(run_dir, cfg)
    pressure = pressure_drop(run_dir, cfg)
    series = pressure.pop("series")
    prof = {name: [row[i] for row in rows] for i, name in enumerate(header)}
    escaped = sum(log["particles_escaped"].values())
    steps = collision_counts(run_dir) if cfg.cv > 0 else None
    collisions = collision_series(steps, cfg) if steps is not None else None
    balance = momentum_balance_summary(run_dir, cfg)
    summary = {
        "inputs": {"cv": cfg.cv, "uf_m_s": cfg.uf, "dp_m": cfg.dp, "preset": cfg.preset,
                   "table2_row": cfg.table2_row, "n_procs": cfg.n_procs},
        "build_id": record.get("build_id"), "git_commit": record.get("git_commit"),
        "simulated_time_s": log["time"],
        "averaging_window_s": [cfg.timing.average_start, cfg.timing.average_end],
        "pressure": pressure,
        "dp_Pa": pressure["dp_Pa"], "I_total": pressure["I_total"], "I_excess": pressure["I_excess"],
        "particles": {
            "injected": log["particles_injected"], "in_pipe": log["particles_in_pipe"],
            "escaped_by_patch": log["particles_escaped"], "escaped": escaped,
            "balance_error": log["particles_injected"] - log["particles_in_pipe"] - escaped,
            "injection_rate_per_s": cfg.injection_rate,
        },
        "in_situ_solids_fraction_profile_plane": area_mean(prof["alpha_p"])[0],
        "profile_plane_particles": profile_plane_particles(run_dir, cfg) if cfg.cv > 0 else None,
        "bead_centres": bead_centre_profile(run_dir, cfg) if cfg.cv > 0 else None,
        "mean_slip_velocity_m_s": solids_mean_slip(prof),
        "collisions": collision_rates(steps, cfg) if steps is not None else None,
        "momentum_balance": balance,
        "tau_w_Pa": balance["tau_w_Pa"] if balance else None,
        "tau_w_Pa_stderr": balance["tau_w_Pa_stderr"] if balance else None,
        "momentum_residual_fraction": balance["residual_fraction_of_pressure"] if balance else None,
        "wall_time_s": dict(timings or {}, solver_execution_time_s=log["execution_time_s"],
                            solver_clock_time_s=log["clock_time_s"], solver_starts=log["starts"]),
        "fluid_cost": _window_fluid_cost(run_dir, cfg),
    }
    _write_profiles(run_dir / "results" / "profiles.csv", header, rows)
    if collisions is not None:
        buf = io.StringIO()
        writer = csv.writer(buf)
        writer.writerow(["t_start_s", "t_end_s", *COLLISION_COLUMNS])
        for i in range(len(collisions["t_start"])):
            writer.writerow([f"{collisions['t_start'][i]:.6g}", f"{collisions['t_end'][i]:.6g}",
                             *("" if np.isnan(collisions[name][i]) else int(collisions[name][i])
                               for name in COLLISION_COLUMNS)])
        atomic_write(run_dir / "results" / "collisions.csv", buf.getvalue())
        edges = steps.get("impact_speed_edges", np.zeros(0))
        if edges.size:
            _write_impact_speeds(run_dir / "results" / "impact_speeds.csv", collisions, edges)
    if cfg.cv > 0:
        write_plane_particles(run_dir, cfg, run_dir)
    atomic_write(run_dir / "results" / "summary.json", json.dumps(_clean(summary), indent=2) + "\n")
    figures(run_dir, cfg, dict(series, **pressure), collisions)
    return summary


def _write_impact_speeds(path: Path, collisions: dict, edges: np.ndarray) -> None:
    """The window's contact starts by normal impact speed, per interval: a
    column per kind and bin, named by the bin's lower edge in m/s (the last
    bin open above)."""
    buf = io.StringIO()
    writer = csv.writer(buf)
    writer.writerow(["t_start_s", "t_end_s", *(f"{kind}_from_{e:g}_m_s" for kind in ("pp", "pw") for e in edges)])
    for i in range(len(collisions["t_start"])):
        writer.writerow([f"{collisions['t_start'][i]:.6g}", f"{collisions['t_end'][i]:.6g}",
                         *(int(v) for kind in ("pp", "pw") for v in collisions[f"{kind}_bins"][i])])
    atomic_write(path, buf.getvalue())


# The speed bands (m/s) a report splits the window's contact starts into by
# their normal impact speed: below the first edge the chatter of beads that
# rest or roll on a wall or on each other, above the last the hard impacts
IMPACT_BANDS_M_S = (0.02, 0.05, 0.1, 0.2)


def impact_bands(run_dir: Path, window: tuple[float, float], bands=IMPACT_BANDS_M_S) -> dict[str, list] | None:
    """The rate (1/s) of contact starts in each normal-impact-speed band over
    the averaging window, pp and pw, each with its standard error (batch
    means of the 0.05 s intervals' rates), from results/impact_speeds.csv:
    {kind: [(low m/s, high m/s or inf, rate, stderr), ...]}; None for a run
    without the file.  The bands' edges must be among the file's."""
    path = Path(run_dir) / "results" / "impact_speeds.csv"
    if not path.exists():
        return None
    table = read_columns(path)
    inside = in_window(table["t_start_s"], *window) & in_window(table["t_end_s"], *window)
    width = table["t_end_s"] - table["t_start_s"]
    out = {}
    for kind in ("pp", "pw"):
        columns = {float(name[len(kind) + 6:-4]): name for name in table if name.startswith(f"{kind}_from_")}
        edges = sorted(columns)
        limits = [edges[0], *bands, math.inf]
        for edge in bands:
            if edge not in columns:
                raise ValueError(f"{path}: no bin starts at {edge:g} m/s (its bins start at {edges})")
        out[kind] = []
        for low, high in zip(limits[:-1], limits[1:]):
            counts = sum(table[columns[e]] for e in edges if low <= e < high)
            out[kind].append((low, high, *batch_mean(counts[inside] / width[inside])))
    return out


def _write_profiles(path: Path, header: list[str], rows: list[list[float]]) -> None:
    buf = io.StringIO()
    writer = csv.writer(buf)
    writer.writerow(header)
    writer.writerows([[f"{v:.8g}" for v in row] for row in rows])
    atomic_write(path, buf.getvalue())


def window_results(run_dir: Path, cfg, dest: Path) -> Path:
    """The profiles, pressure drop and collision rates of a finished run over
    another averaging window (cfg's, within the run's simulated time), written
    as dest/results/{profiles.csv,summary.json}: for the time study."""
    header, rows = radial_profiles(run_dir, cfg)
    pressure = pressure_drop(run_dir, cfg)
    pressure.pop("series")
    _write_profiles(Path(dest) / "results" / "profiles.csv", header, rows)
    summary = {"source_run": str(run_dir), "averaging_window_s": [cfg.timing.average_start, cfg.timing.average_end],
               "pressure": pressure,
               "collisions": collision_rates(collision_counts(run_dir), cfg) if cfg.cv > 0 else None,
               "profile_plane_particles": profile_plane_particles(run_dir, cfg) if cfg.cv > 0 else None,
               "bead_centres": bead_centre_profile(run_dir, cfg) if cfg.cv > 0 else None}
    if cfg.cv > 0:
        write_plane_particles(run_dir, cfg, dest)
    atomic_write(Path(dest) / "results" / "summary.json", json.dumps(_clean(summary), indent=2) + "\n")
    return Path(dest)


def figures(run_dir: Path, cfg, pressure_series: dict, collisions: dict | None = None) -> list[Path]:
    """results/figures/*.png of this run."""
    out = [plots.profiles_figure(run_dir, cfg), plots.pressure_figure(run_dir, cfg, pressure_series)]
    if collisions is not None:
        out.append(plots.collisions_figure(run_dir, cfg, collisions))
    t = latest_time(run_dir)
    if cfg.cv > 0 and t > 0:
        cloud = cloud_at_times(run_dir, [t])[t]
        out.append(plots.particles_figure(run_dir, cfg, cloud, t))
        out.append(render.particles_picture(run_dir, cfg, cloud, t))
    return out


def area_mean(values, stderr=None) -> tuple[float, float]:
    """Mean over the radial profile's rings, which are of equal area
    (radial_profiles), so the area average; empty (NaN) rings are left out.
    Returned with its standard error from the rings' errors `stderr` taken as
    independent (0 without them)."""
    values = np.asarray(values, dtype=float)
    ok = np.isfinite(values)
    if not ok.any():
        return math.nan, 0.0
    se = np.zeros_like(values) if stderr is None else np.nan_to_num(np.asarray(stderr, dtype=float))
    return float(values[ok].mean()), float(np.sqrt(np.sum(se[ok] ** 2)) / ok.sum())


def ring_slip(prof) -> np.ndarray:
    """Each ring's slip U_f - U_p of the beads (m/s; NaN in a ring without
    beads), from a radial profile's columns."""
    return np.asarray(prof["Uz_fluid_m_s"], dtype=float) - np.asarray(prof["Uz_particle_m_s"], dtype=float)


def solids_mean_slip(prof) -> float:
    """The beads' mean slip, U_f - U_p, over the section: each ring's slip
    weighted by its solids fraction, so the mean over the beads rather than
    over the area (a ring next to the wall holding a few fast beads would
    otherwise count as much as a full one); rings without beads are left out."""
    alpha = np.asarray(prof["alpha_p"], dtype=float)
    slip = ring_slip(prof)
    ok = np.isfinite(alpha) & np.isfinite(slip) & (alpha > 0)
    if not ok.any():
        return math.nan
    return float(np.sum(alpha[ok] * slip[ok]) / np.sum(alpha[ok]))


def ratio(a: float, a_err: float, b: float, b_err: float) -> tuple[float, float]:
    """a/b with its standard error, the two errors taken as independent
    (first-order propagation); NaN when b is zero or either is missing."""
    if not (math.isfinite(a) and math.isfinite(b)) or b == 0:
        return math.nan, math.nan
    if a == 0:
        return 0.0, abs(a_err / b)
    q = a / b
    return q, abs(q) * math.hypot(a_err / a, b_err / b)


# The profile's shape (issue: the lift and modulation studies): draws of the
# rings' values within their errors that give the peak ring's radius its spread
PEAK_DRAWS = 4000
MID_RADIUS = 0.5  # r/R of the "mid-radius ring": the ring whose centre is nearest


def ring_nearest(r_over_r, target: float) -> int:
    """Index of the ring whose centre is nearest r/R = target."""
    return int(np.argmin(np.abs(np.asarray(r_over_r, dtype=float) - target)))


def alpha_p_shape(r_over_r, alpha, alpha_stderr) -> dict:
    """Where the solids sit across the pipe, from an alpha_p profile over
    equal-area rings:
      - centre_to_wall: the centre ring's alpha_p over the wall ring's (> 1: a
        centre peak), with its propagated error;
      - peak_r_over_R: the centre radius of the ring holding the most solids;
        its error is the spread of that radius over PEAK_DRAWS profiles drawn
        within the rings' standard errors (normal, fixed seed, so a report is
        reproducible): 0 when the peak ring stands clear of the others, about
        a ring's spacing when two rings are level within the noise.
    NaN (and NaN error) where the profile has no solids."""
    r = np.asarray(r_over_r, dtype=float)
    a = np.asarray(alpha, dtype=float)
    e = np.nan_to_num(np.asarray(alpha_stderr, dtype=float))
    out = dict(zip(("centre_to_wall", "centre_to_wall_stderr"), ratio(float(a[0]), float(e[0]), float(a[-1]), float(e[-1]))))
    ok = np.isfinite(a)
    if not ok.any() or np.nanmax(a) <= 0:
        return dict(out, peak_r_over_R=math.nan, peak_r_over_R_stderr=math.nan)
    draws = np.random.default_rng(0).normal(np.where(ok, a, -np.inf), np.where(ok, e, 0.0),
                                            size=(PEAK_DRAWS, a.size))
    peaks = r[np.argmax(draws, axis=1)]
    spread = 0.0 if np.all(peaks == peaks[0]) else float(peaks.std())
    return dict(out, peak_r_over_R=float(r[int(np.nanargmax(a))]), peak_r_over_R_stderr=spread)


def alpha_p_nonuniformity(alpha, alpha_stderr) -> tuple[float, float]:
    """How unevenly the solids spread over the section: the coefficient of
    variation of alpha_p over the equal-area rings (their standard deviation
    over their mean; 0 for solids spread evenly), with its error the spread
    over PEAK_DRAWS profiles drawn within the rings' standard errors (normal,
    fixed seed).  Empty (NaN) rings are left out; NaN without solids."""
    a = np.asarray(alpha, dtype=float)
    e = np.nan_to_num(np.asarray(alpha_stderr, dtype=float))
    ok = np.isfinite(a)
    if ok.sum() < 2 or a[ok].mean() <= 0:
        return math.nan, math.nan
    a, e = a[ok], e[ok]
    draws = np.random.default_rng(0).normal(a, e, size=(PEAK_DRAWS, a.size))
    spreads = draws.std(axis=1) / draws.mean(axis=1)
    return float(a.std() / a.mean()), float(spreads.std())


def _clean(obj):
    """JSON has no NaN: write null for a quantity that could not be computed."""
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj
