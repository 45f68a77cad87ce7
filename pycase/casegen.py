"""Generate a run directory from the template case and a CaseConfig.

The template (cases/verticalPipe) holds every dictionary; this module only
copies it and writes the parameters: system/caseParameters (the case's inputs)
and system/blockGeometry (the O-grid from pycase.mesh), plus case.json.  The
directory is built beside its destination and renamed into place, so a run
directory is either complete or absent.
"""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

from foamlib import FoamFile

from . import foamenv
from .atomic import atomic_path, atomic_write
from .config import VOLUME_SPREADS, WALL_FUNCTIONS, CaseConfig
from .mesh import INSERTION_GAP, cell_centre_z, insertion_radius, ogrid


def case_parameters(cfg: CaseConfig) -> dict:
    """The entries of system/caseParameters (SI)."""
    m, t, s, mat = cfg.mesh, cfg.timing, cfg.sampling, cfg.material
    return {
        "pipeLength": m.length,
        "Uf": cfg.uf,
        "rhoWater": cfg.rho_f,
        "nuWater": cfg.nu_f,
        "inletTurbulentIntensity": 0.05,
        "inletMixingLength": 0.07 * m.diameter,
        "cloudActive": cfg.cv > 0,
        "cloudCoupled": True,
        "liftModel": cfg.lift,
        "liftSlip": cfg.lift_slip,
        "lothSpin": cfg.loth_spin,
        "modulationSlip": cfg.modulation_slip,
        "pressureGradientForce": cfg.pressure_gradient,
        "volumeSpread": VOLUME_SPREADS[cfg.volume_spread],
        "volumeSmoothingWidth": cfg.smoothing_width * cfg.dp,
        "injectionModel": "inletPatch",
        "manualInjectionUz": 0.0,  # m/s, the manual injection's particle velocity
        "collisionModel": "pipePairCollision",
        "demLoop": cfg.dem_loop,
        "flatWall": cfg.flat_wall,
        "pipeRadius": m.diameter / 2,
        "dispersionModel": "paperRandomWalk",
        "turbulenceModulation": cfg.turbulence_modulation,
        "nutWallFunction": WALL_FUNCTIONS[cfg.wall_function][0],
        "epsilonLowReCorrection": WALL_FUNCTIONS[cfg.wall_function][1],
        "dp": cfg.dp,
        "rhoParticle": mat.rho_p,
        "youngsModulus": mat.youngs_modulus,
        "poissonsRatio": mat.poissons_ratio,
        "particlesPerSecond": cfg.injection_rate,
        "insertionRadius": insertion_radius(cfg),
        "seed": cfg.seed,
        "insertionGap": INSERTION_GAP,
        "restitutionPP": mat.restitution_pp,
        "restitutionPW": mat.restitution_pw,
        "frictionPP": mat.friction_pp,
        "frictionPW": mat.friction_pw,
        "rollingFrictionPP": mat.rolling_friction_pp,
        "rollingFrictionPW": mat.rolling_friction_pw,
        "wallYoungsModulus": mat.wall_e,
        "wallPoissonsRatio": mat.wall_nu,
        "deltaT": t.dt_cfd,
        "demTimeStep": t.dt_dem,
        "endTime": t.end_time,
        "writeInterval": t.write_interval,
        "writeSteps": round(t.write_interval / t.dt_cfd),
        "keepTimes": t.keep_times,
        "pCoarsestCells": coarsest_cells(m, cfg.n_procs),
        "momentumPredictor": cfg.fluid_solver.momentum_predictor,
        "nCorrectors": cfg.fluid_solver.n_correctors,
        "pRelTol": cfg.fluid_solver.p_rel_tol,
        "pFinalRelTol": cfg.fluid_solver.p_final_rel_tol,
        "momentumBalanceSteps": MOMENTUM_BALANCE_STEPS,
        "zProfile": cell_centre_z(s.z_profile, m),
        "zPressureLow": cell_centre_z(s.z_pressure_low, m),
        "zPressureHigh": cell_centre_z(s.z_pressure_high, m),
        "slabZMin": cell_centre_z(s.z_profile, m) - s.slab_half_width,
        "slabZMax": cell_centre_z(s.z_profile, m) + s.slab_half_width,
        "collisionZMin": s.collision_window[0],
        "collisionZMax": s.collision_window[1],
        "collisionImpactSpeed": cfg.impact_speed,
    }


# The momentumBalance function object's interval, in CFD steps.  Its
# whole-mesh operators (the viscous matrix, the stress tensor, the
# convection and ddt terms) cost 0.09-0.11 s a step on the paper mesh, 12-15 %
# of a two-phase step (measured: docs/performance.md); on every 10th step
# the window means keep 500 samples a simulated second on the paper preset
# (2e-4 s steps; 200 on quick),
# each error from batch means as before.
MOMENTUM_BALANCE_STEPS = 10


def coarsest_cells(mesh, n_procs: int) -> int:
    """GAMG's coarsest level for the pressure, in cells per processor: 10 per
    axial layer that the processor holds (the decomposition is axial).  The
    slow mode of the pressure solve is along the pipe; GAMG's default of 10
    cells in all stalls it (measured: system/fvSolution)."""
    return max(10, 10 * mesh.n_axial // max(n_procs, 1))


# Bytes on disk, measured on quick runs (binary fields): a written time takes
# 128 B per cell (U, p, k, epsilon, nut, alpha, phi, the cloud's sources) and
# 290 B per parcel (its fields and contact records), the mesh 111 B per cell;
# the function objects about 300 B per CFD step (pressure planes, collision
# counts) and 250 B per profile-plane face per write; the solver log 2.4 kB
# per step; results and figures about 0.5 MB.
BYTES_PER_CELL, BYTES_PER_PARCEL, BYTES_MESH_PER_CELL = 128, 290, 111
BYTES_PER_STEP, BYTES_PER_PLANE_FACE, BYTES_LOG_PER_STEP, BYTES_RESULTS = 300, 250, 2400, 5e5


def disk_estimate(cfg: CaseConfig) -> dict:
    """Expected disk use of a finished run (bytes): the mesh and the kept
    field times (twice while decomposed: the processor directories and the
    reconstruction), with the pipe filling at U_f, and the function-object
    output, the log and the results.  Measured against finished runs (every
    time kept): 144 MB for 138 (quick, C_v 5 %, U_f 1.5 m/s, 0.6 s, 2
    processes), 132 for 130 (quick, C_v 1 %), 14.0 for 14.4 (smoke, C_v 1 %)."""
    m, t = cfg.mesh, cfg.timing
    grid = ogrid(m)
    writes = round(t.end_time / t.write_interval)
    kept = writes if t.keep_times == 0 else min(writes, t.keep_times)
    times = [t.write_interval * i for i in range(writes - kept + 1, writes + 1)]
    parcels = [min(cfg.injection_rate * time, cfg.pipe_particles) for time in times]
    fields = sum(BYTES_PER_CELL * grid.n_cells + BYTES_PER_PARCEL * n for n in parcels)
    copies = 2 if cfg.n_procs > 1 else 1
    plane_faces = grid.n_cells / m.n_axial
    steps = t.end_time / t.dt_cfd
    functions = BYTES_PER_STEP * steps + BYTES_PER_PLANE_FACE * plane_faces * writes
    stored = (fields + BYTES_MESH_PER_CELL * grid.n_cells) * copies
    other = BYTES_LOG_PER_STEP * steps + BYTES_RESULTS
    return {"times_kept": kept, "per_time_last": BYTES_PER_CELL * grid.n_cells + BYTES_PER_PARCEL * parcels[-1],
            "fields_and_mesh": stored, "function_objects": functions, "logs_and_results": other,
            "total": stored + functions + other}


def git_commit() -> str:
    try:
        return subprocess.run(["git", "-C", str(foamenv.ROOT), "rev-parse", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def case_record(cfg: CaseConfig) -> dict:
    return {"config": cfg.to_dict(), "build_id": foamenv.build_id(), "git_commit": git_commit(),
            "openfoam": "v1912 (Debian 1912.200626)", "solver": foamenv.SOLVER}


def write_parameters(case_dir: Path, cfg: CaseConfig) -> None:
    with FoamFile(case_dir / "system" / "caseParameters") as f:
        for key, value in case_parameters(cfg).items():
            f[key] = value
    with FoamFile(case_dir / "system" / "blockGeometry") as f:
        for key, value in ogrid(cfg.mesh).parameters().items():
            f[key] = value
    n = cfg.n_procs
    with FoamFile(case_dir / "system" / "decomposeParDict") as f:
        f["numberOfSubdomains"] = n
        f["simpleCoeffs"]["n"] = [1, 1, n]


def generate(cfg: CaseConfig, run_dir: Path) -> Path:
    """Create run_dir from the template.  run_dir must not exist yet."""
    cfg.validate()
    run_dir = Path(run_dir)
    if run_dir.exists():
        raise FileExistsError(f"{run_dir} exists already")
    run_dir.parent.mkdir(parents=True, exist_ok=True)
    staging = run_dir.with_name(run_dir.name + ".partial")
    shutil.rmtree(staging, ignore_errors=True)
    shutil.copytree(foamenv.TEMPLATE, staging)
    write_parameters(staging, cfg)
    (staging / "case.json").write_text(json.dumps(case_record(cfg), indent=2, sort_keys=True) + "\n")
    staging.rename(run_dir)
    return run_dir


def resume_warnings(run_dir: Path) -> list[str]:
    """Why a run directory's own files may not be what a fresh run would get:
    a resumed run keeps the dictionaries it was generated with, so a template
    change (or a solver rebuild) since then is not in it.  Compared with a
    case generated now from its case.json into a scratch directory."""
    import tempfile

    run_dir = Path(run_dir)
    record = json.loads((run_dir / "case.json").read_text())
    warnings = []
    with tempfile.TemporaryDirectory() as tmp:
        fresh = generate(stored_config(record), Path(tmp) / "case")
        changed = sorted(str(f.relative_to(fresh)) for f in fresh.rglob("*")
                         if f.is_file() and f.name != "case.json"
                         and not ((run_dir / f.relative_to(fresh)).is_file()
                                  and (run_dir / f.relative_to(fresh)).read_bytes() == f.read_bytes()))
    if changed:
        warnings.append(f"{run_dir}: its case files differ from the current template's: {', '.join(changed)}; "
                        "it resumes with its own (a new directory gets the current ones)")
    if record.get("build_id") != foamenv.build_id():
        warnings.append(f"{run_dir}: generated with solver build {record.get('build_id')}, resuming with "
                        f"{foamenv.build_id()} (git {record.get('git_commit')} then)")
    return warnings


def retime(run_dir: Path, cfg: CaseConfig) -> Path | None:
    """Give a run directory a new end time and averaging window (cfg: its
    case with only those changed; Run.retimes says so): the
    solver's endTime in system/caseParameters and case.json (each written
    whole), the change recorded in case.json's "retimed".  Results of the
    old end time are kept: results/ moves to results-to-<end>s/, which is
    returned (None when there were none)."""
    run_dir = Path(run_dir)
    record = json.loads((run_dir / "case.json").read_text())
    old = stored_config(record).timing
    kept = None
    if (run_dir / "results").exists():
        kept = run_dir / f"results-to-{old.end_time:g}s"
        for n in range(2, 100):
            if not kept.exists():
                break
            kept = run_dir / f"results-to-{old.end_time:g}s-{n}"
        (run_dir / "results").rename(kept)
    parameters = run_dir / "system" / "caseParameters"
    with atomic_path(parameters) as tmp:
        tmp.write_bytes(parameters.read_bytes())
        with FoamFile(tmp) as f:
            f["endTime"] = case_parameters(cfg)["endTime"]
    record.setdefault("retimed", []).append(
        {"from": {"end_time": old.end_time, "average": [old.average_start, old.average_end]},
         "to": {"end_time": cfg.timing.end_time, "average": [cfg.timing.average_start, cfg.timing.average_end]},
         "build_id": foamenv.build_id(), "git_commit": git_commit()})
    record["config"] = cfg.to_dict()
    atomic_write(run_dir / "case.json", json.dumps(record, indent=2, sort_keys=True) + "\n")
    return kept


def stored_config(record: dict) -> CaseConfig:
    """The case of a case.json record.  A run written before an option
    existed ran with what it had: OpenFOAM's rho_f V DU_f/Dt before the
    pressure-gradient option, the plain divided method before the volume
    spread, OpenFOAM's DEM loop before the flat one; its case says so, and
    resuming it keeps them."""
    data = dict(record["config"])
    data.setdefault("pressure_gradient", "carrier-acceleration")
    data.setdefault("volume_spread", "divided")
    data.setdefault("dem_loop", "openfoam")
    return CaseConfig.from_dict(data)


def read_config(run_dir: Path) -> CaseConfig:
    """The run's own case (case.json)."""
    return stored_config(json.loads((Path(run_dir) / "case.json").read_text()))
