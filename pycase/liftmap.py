"""The net radial lift across the pipe, by model and reading (`run-case
models lift-map`).

For the developed profile of a water run (U_z and k over its profile plane,
averaged over its window) and a bead of the case, the radial lift each lift
model and reading gives at r/R, in units of the bead's buoyant weight,
centre-ward positive (docs/models.md, Readings of the lift).  The bead lags
the water by its equilibrium slip of the developed flow, drag + V_p G_fric =
(rho_p - rho_f) V_p g (docs/models.md, Particle motion), and spins at half
the water's vorticity, the spin the fluid torque relaxes it to: so Loth's
`absolute` and `equilibrium` readings coincide here, and the Magnus part of
Saffman-Mei + Magnus is zero.  With the instantaneous slip the lift is
averaged over the random walk's u' (each component normal, variance 2k/3,
docs/models.md, Random walk) by Gauss-Hermite quadrature; the mean slip has
no u'.  Every force comes from the compiled classes (particleForcesEval
-states): nothing of the models is recomputed here.

With the slip a run's beads had (`measured_slip`, a run with particles) in
place of the equilibrium slip, the map is the lift those beads felt on the
mean: next to the wall they lead the water (they come from the fast core),
and a leading bead's shear lift points the other way.
"""
from __future__ import annotations

import csv
import json
import math
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from foamlib import FoamFile
from scipy.interpolate import make_smoothing_spline

from . import casegen, forces, foamenv
from .config import ConfigError, make_config
from .formulas import sphere_volume, u_rms
from .post.readers import gravity, in_window, plane_samples, read_columns
from .post.results import ring_means, ring_slip

# (lift set, Loth spin reading, column label); the bead spins at omega_f/2
LIFT_READINGS = (
    ("loth", "absolute", "Loth, spin = ω_f/2 (absolute or equilibrium)"),
    ("loth", "relative", "Loth, relative spin (Ω_p − ω_f/2 = 0)"),
    ("saffman-magnus", "absolute", "Saffman–Mei + Magnus"),
)
SLIPS = ("instantaneous", "mean")
RADII = np.round(np.linspace(0.05, 0.95, 19), 4)  # r/R of the map
HERMITE_POINTS = 5  # per u' component: 125 states per radius
POSITION = (0.002, 0.001, 0.3)  # m, in the force case, clear of the axis's cell corners


@dataclass
class WaterProfile:
    """A developed single-phase profile: U_z, dU_z/dr and k at r/R."""
    r_over_R: np.ndarray
    radius: float  # m, pipe radius
    uz: np.ndarray  # m/s
    duz_dr: np.ndarray  # 1/s
    k: np.ndarray  # m^2/s^2
    frictional_gradient: float  # Pa/m, of the water run's pressure-plane slab
    rho_f: float  # kg/m^3
    mu_f: float  # Pa s
    gravity: float  # m/s^2, |g| of the run
    source: str
    cv: float = 0.0  # the run's inlet solids fraction (> 0: a laden run's water)


def column(lift: str, spin: str, slip: str) -> str:
    """The CSV column of a lift set, Loth spin reading and slip reading."""
    return f"{lift}_{spin}_{slip}" if lift == "loth" else f"{lift}_{slip}"


def water_profile(run_dir: Path, radii=RADII, laden: bool = False) -> WaterProfile:
    """The profile plane of a finished water run (C_v = 0; with `laden`, a
    run with particles: the water profile its beads moved in), its faces pooled
    over the averaging window, binned over r/R and fitted by a smoothing
    spline (generalised cross-validation) even in r, so dU/dr = 0 on the
    axis.  Meant for a developed flow: on the quick preset's water run the
    fit, area-averaged over each ring, is the run's ring mean of k within
    3 % and of U_z within 1 % (2.9 % in the wall ring); a developing flow's
    sharp knee in k is rounded (15 % in one ring of a 0.1 s smoke run)."""
    run_dir = Path(run_dir)
    if not (run_dir / "case.json").exists():
        raise ConfigError("water run", str(run_dir), "not a run directory (no case.json)",
                          "a directory made by run-case run --cv 0")
    cfg = casegen.read_config(run_dir)
    if cfg.cv > 0 and not laden:
        raise ConfigError("water run", str(run_dir), f"has particles (C_v {cfg.cv * 100:g} %)",
                          "a single-phase run (run-case run --cv 0), or --laden for the water profile of "
                          "a run with particles")
    summary_path = run_dir / "results" / "summary.json"
    if not summary_path.exists():
        raise ConfigError("water run", str(run_dir), "not post-processed (no results/summary.json)",
                          "a finished run (run-case run, or run-case post)")
    balance = json.loads(summary_path.read_text()).get("momentum_balance") or {}
    t_lo, t_hi = cfg.timing.average_start, cfg.timing.average_end
    samples = [s for t, s in plane_samples(run_dir).items() if in_window(t, t_lo, t_hi)]
    if not samples:
        raise ConfigError("water run", str(run_dir), f"no profile-plane samples in its window {t_lo:g}-{t_hi:g} s",
                          "a run post-processed by this version")
    radius = cfg.mesh.diameter / 2
    r, uz, k = [], [], []
    for s in samples:
        centres = s.cell_centers().points
        r.append(np.hypot(centres[:, 0], centres[:, 1]) / radius)
        uz.append(np.asarray(s.cell_data["U.water"])[:, 2])
        k.append(np.asarray(s.cell_data["k.water"]))
    r, uz, k = np.concatenate(r), np.concatenate(uz), np.concatenate(k)
    edges = np.linspace(0, r.max() + 1e-9, 31)  # 30 bins of r/R, the cells' plain means in each
    rb = ring_means(r, r, edges)
    used = np.isfinite(rb)
    rb = rb[used]
    fits = {}
    for name, values in (("uz", uz), ("k", k)):
        vb = ring_means(r, values, edges)[used]
        fits[name] = make_smoothing_spline(np.concatenate([-rb[::-1], rb]), np.concatenate([vb[::-1], vb]))
    radii = np.asarray(radii, dtype=float)
    return WaterProfile(r_over_R=radii, radius=radius, uz=fits["uz"](radii),
                        duz_dr=fits["uz"].derivative()(radii) / radius, k=np.maximum(fits["k"](radii), 0.0),
                        frictional_gradient=float(balance.get("frictional_gradient_Pa_m", 0.0)),
                        rho_f=cfg.rho_f, mu_f=cfg.mu_f,
                        gravity=float(np.linalg.norm(gravity(run_dir))),
                        source=str(run_dir), cv=cfg.cv)


def measured_slip(run_dir: Path, radii=RADII) -> np.ndarray:
    """The slip of a run's beads, U_f - U_p of its rings (results/profiles.csv),
    at r/R `radii`: linear between the ring centres, the centre ring's inside
    it, NaN outside the outermost ring with beads (none reach there)."""
    prof = read_columns(Path(run_dir) / "results" / "profiles.csv")
    r = np.asarray(prof["r_over_R"], dtype=float)
    slip = ring_slip(prof)
    ok = np.isfinite(slip)
    if not ok.any():
        raise ConfigError("water run", str(run_dir), "has no particle velocities in its profiles",
                          "a finished run with particles at its profile plane")
    radii = np.asarray(radii, dtype=float)
    return np.where(radii <= r[ok][-1], np.interp(radii, r[ok], slip[ok]), np.nan)


def force_case(case_dir: Path, lift: str, **options) -> Path:
    """A one-particle case for particleForcesEval: the smoke mesh with the
    case's forces for a lift set and other make_config options (readings,
    pressure-gradient form), no injection, no random walk (u' is set per
    state)."""
    cfg = make_config("smoke", lift=lift, **options)
    case = casegen.generate(cfg, Path(case_dir))
    with FoamFile(case / "system" / "caseParameters") as f:
        f["injectionModel"] = "manual"
        f["dispersionModel"] = "none"
    positions = FoamFile(case / "constant" / "kinematicCloudPositions")
    positions[None] = [[0.0, 0.0, 0.3]]
    positions.class_ = "vectorField"
    subprocess.run(["blockMesh"], cwd=case, env=foamenv.environment(), capture_output=True, check=True)
    return case


def buoyant_weight(d: float, rho_p: float, profile: WaterProfile) -> float:
    """(rho_p - rho_f) V_p g of a bead in the run's water (N)."""
    return (rho_p - profile.rho_f) * sphere_volume(d) * profile.gravity


def equilibrium_slip(case: Path, d: float, rho_p: float, profile: WaterProfile) -> float:
    """The slip at which the drag (DiFeliceDrag of the case, from the
    compiled class) and the frictional pressure gradient on the bead,
    V_p G_fric, carry its buoyant weight (rho_p - rho_f) V_p g."""
    volume = sphere_volume(d)
    load = buoyant_weight(d, rho_p, profile) - volume * profile.frictional_gradient
    if load <= 0:
        return 0.0
    slips = np.geomspace(1e-3, 2.0, 80)
    out = forces.evaluate_states(case, [(4.5, 0.0, (0, 0, 4.5 - s), (0, 0, 0), (0, 0, 0)) for s in slips],
                                 position=POSITION, d=d, rho_p=rho_p)
    drag = np.array([o["forces"]["DiFeliceDrag"]["Sp"] * s for o, s in zip(out, slips)])
    if load > drag[-1]:
        raise ValueError(f"the bead's load {load:.3g} N needs a slip above {slips[-1]} m/s")
    return float(np.interp(load, drag, slips))


def lift_map(profile: WaterProfile, work_dir: Path, d: float, rho_p: float, log=print,
             slip_profile: np.ndarray | None = None) -> dict:
    """The map: {"r_over_R", profile columns, the slip, one column per lift
    set and readings (net radial lift / buoyant weight, centre-ward
    positive), "meta"}.  `work_dir` holds the force cases.  The bead lags by
    the equilibrium slip at every radius, or by `slip_profile` (m/s at each
    of the profile's r/R; NaN: no bead there, no lift)."""
    work_dir = Path(work_dir)
    weight = buoyant_weight(d, rho_p, profile)
    nodes, weights = np.polynomial.hermite_e.hermegauss(HERMITE_POINTS)
    weights = weights / weights.sum()
    grid = [(a, b, c, wa * wb * wc) for a, wa in zip(nodes, weights) for b, wb in zip(nodes, weights)
            for c, wc in zip(nodes, weights)]
    out = {"r_over_R": profile.r_over_R, "Uz_m_s": profile.uz, "dUz_dr_1_s": profile.duz_dr, "k_m2_s2": profile.k}
    def case_for(lift, spin, reading):
        case = work_dir / column(lift, spin, reading)
        if not (case / "constant" / "polyMesh" / "owner").exists():
            force_case(case, lift, lift_slip=reading, loth_spin=spin)
        return case

    first_lift, first_spin, _ = LIFT_READINGS[0]
    slip = equilibrium_slip(case_for(first_lift, first_spin, SLIPS[0]), d, rho_p, profile)
    slips = np.full(len(profile.r_over_R), slip) if slip_profile is None else np.asarray(slip_profile, dtype=float)
    out["slip_m_s"] = slips
    for lift, spin, _ in LIFT_READINGS:
        for reading in SLIPS:
            name = column(lift, spin, reading)
            case = case_for(lift, spin, reading)
            states, index = [], []
            for i, (uz, shear, k) in enumerate(zip(profile.uz, profile.duz_dr, profile.k)):
                if not math.isfinite(slips[i]):
                    continue
                sigma = float(u_rms(k))  # each component's spread
                spin_half = (0.0, -shear / 2, 0.0)  # half the vorticity of (uz + shear (x - x_p)) e_z
                for a, b, c, w in (grid if reading == "instantaneous" else [(0, 0, 0, 1.0)]):
                    states.append((uz, shear, (0.0, 0.0, uz - slips[i]), spin_half, (sigma * a, sigma * b, sigma * c)))
                    index.append((i, w))
            log(f"run-case: lift map: {name}: {len(states)} states")
            results = forces.evaluate_states(case, states, position=POSITION, d=d, rho_p=rho_p)
            net = np.where(np.isfinite(slips), 0.0, np.nan)
            lift_forces = [key for key in ("LothLift", "SaffmanMeiLift", "MagnusLift") if key in results[0]["forces"]]
            for (i, w), res in zip(index, results):
                fx = sum(res["forces"][key]["Su"][0] for key in lift_forces)
                net[i] += w * (-fx) / weight  # the bead sits on +x: centre-ward is -x
            out[name] = net
    re_mean = profile.rho_f * slip * d / profile.mu_f
    out["meta"] = {"water_run": profile.source, "water_run_cv": profile.cv, "d_m": d, "rho_p_kg_m3": rho_p,
                   "slip": "equilibrium" if slip_profile is None else "measured",
                   "equilibrium_slip_m_s": slip, "Re_p_equilibrium_slip": re_mean, "buoyant_weight_N": weight,
                   "frictional_gradient_Pa_m": profile.frictional_gradient,
                   "hermite_points_per_component": HERMITE_POINTS}
    return out


def write(result: dict, out_dir: Path) -> list[Path]:
    """lift_map.csv, lift_map.json (the inputs) and lift_map.png in out_dir."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    names = [n for n in result if n != "meta"]
    csv_path = out_dir / "lift_map.csv"
    with csv_path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        for row in zip(*(result[n] for n in names)):
            writer.writerow([f"{v:.6g}" for v in row])
    json_path = out_dir / "lift_map.json"
    json_path.write_text(json.dumps(result["meta"], indent=2) + "\n")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (lift, spin, label), colour in zip(LIFT_READINGS, ("C0", "C1", "C2")):
        for reading, style in zip(SLIPS, ("-", "--")):
            ax.plot(result["r_over_R"], result[column(lift, spin, reading)], color=colour, ls=style,
                    marker="o", ms=3, label=f"{label}, {reading} slip")
    ax.axhline(0, color="k", lw=0.6)
    meta = result["meta"]
    ax.set(xlabel="r/R (–)", ylabel="net radial lift / buoyant weight (–), > 0 towards the centre",
           title=f"Lift across the pipe: d = {meta['d_m'] * 1e3:g} mm, "
                 + (f"slip {meta['equilibrium_slip_m_s']:.3f} m/s (Re_p {meta['Re_p_equilibrium_slip']:.0f} with the mean slip)"
                    if meta.get("slip", "equilibrium") == "equilibrium" else "the run's measured slip")
                 + (f"\nin the water of a run with C_v {meta['water_run_cv'] * 100:g} %"
                    if meta.get("water_run_cv") else ""))
    ax.legend(fontsize=7, handlelength=3.5)
    fig.tight_layout()
    png_path = out_dir / "lift_map.png"
    fig.savefig(png_path, dpi=120)
    plt.close(fig)
    return [csv_path, json_path, png_path]
