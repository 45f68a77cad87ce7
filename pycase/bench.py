"""`make bench` (issue 8): stock DPMFoam against denseParticleFoamLoth on the
same pre-filled pipe, written to bench/latest.json.

Both solvers start from the same parcels, placed at random without overlaps in
the paper's pipe (89,600 cells) and moving at U_f, with no further injection,
and run the same CFD steps.  Stock DPMFoam gets OpenFOAM's nearest models
(spring-slider-dashpot contacts sub-cycled by the fastest parcel, sphere drag,
pressure gradient, virtual mass, Saffman-Mei lift, stochastic dispersion,
plain k-epsilon, the particle volume in the cell holding its centre); ours the
paper's physics (Hertz-Mindlin at the 2e-5 s DEM step, Di Felice drag, Loth
lift, the divided fluid fraction, Crowe modulation, the paper's random walk).

Per solver: seconds per CFD step (median over the measured steps, the
solver's ExecutionTime differences), parcels, cells, DEM sub-steps per CFD
step, max RSS; for ours the split of a step (cloud, sources, fluid fraction,
fluid: its "Step CPU split" line; the fluid's own parts, momentum,
pressure, k-epsilon: its "Fluid CPU split" line; the pressure solver's
iterations per step) and the cloud's cost per parcel and DEM sub-step; ours
again with the flat DEM loop (--dem-loop flat, one process; for the 2 mm
case also on two processes, and against the facets); ours with water
alone on the same mesh and steps (the single-phase fluid step the two-phase
one is measured against); the ratio ours/stock, the np = 2 speed-up and the
projected wall time of the paper preset's 4 s.  Cases: 11,000 parcels of 2 mm
(C_v 2.5 %), 22,000 of 2 mm (C_v 5 %) and 88,000 of 1 mm (C_v 2.5 %).
"""
from __future__ import annotations

import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from foamlib import FoamFile
from scipy.spatial import cKDTree

from . import casegen, foamenv
from .atomic import atomic_write
from .config import make_config
from .logs import FLUID_PARTS, FLUID_SPLIT, P_SOLVE
from .mesh import INSERTION_GAP, insertion_radius, ogrid

WARMUP_STEPS = 3  # the first steps: parcels injected, contact lists built, solvers settling
MEASURED_STEPS = 20


def prefill(cfg, n: int, seed: int = 1, batch: int = 20000) -> np.ndarray:
    """n non-overlapping centres, uniform in the pipe with a clearance of
    0.1 % of d from the faceted wall and each other, 1 cm from the ends
    (random sequential addition)."""
    rng = np.random.default_rng(seed)
    d = cfg.dp * (1 + INSERTION_GAP)
    radius = insertion_radius(cfg)
    z_lo, z_hi = 0.01, cfg.mesh.length - 0.01
    accepted = np.zeros((0, 3))
    while len(accepted) < n:
        r, phi = radius * np.sqrt(rng.random(batch)), 2 * math.pi * rng.random(batch)
        cand = np.column_stack([r * np.cos(phi), r * np.sin(phi), rng.uniform(z_lo, z_hi, batch)])
        if len(accepted):
            dist, _ = cKDTree(accepted).query(cand, distance_upper_bound=d)
            cand = cand[dist >= d]
        clash = {j for _, j in cKDTree(cand).query_pairs(d)}
        cand = cand[[i for i in range(len(cand)) if i not in clash]]
        accepted = np.vstack([accepted, cand[: n - len(accepted)]])
    return accepted


def _write_positions(case: Path, positions: np.ndarray) -> None:
    lines = ["FoamFile { version 2.0; format ascii; class vectorField; object kinematicCloudPositions; }",
             f"{len(positions)}", "("] + [f"({x:.9g} {y:.9g} {z:.9g})" for x, y, z in positions] + [")"]
    (case / "constant" / "kinematicCloudPositions").write_text("\n".join(lines) + "\n")


def our_case(folder: Path, cfg, positions: np.ndarray, steps: int) -> Path:
    """The run directory of ours: the generated case, the parcels injected at
    t = 0 with the manual injection, `steps` CFD steps, one write at the end."""
    case = casegen.generate(cfg, folder / "denseParticleFoamLoth")
    with FoamFile(case / "system" / "caseParameters") as f:
        f["endTime"] = steps * cfg.timing.dt_cfd
        f["writeInterval"] = steps * cfg.timing.dt_cfd
        f["writeSteps"] = steps
        f["injectionModel"] = "manual"
        f["manualInjectionUz"] = cfg.uf
    # The solver alone, as the stock one runs: no sampling function objects
    with FoamFile(case / "system" / "controlDict") as f:
        f["functions"] = {}
    _write_positions(case, positions)
    subprocess.run(["blockMesh"], cwd=case, env=foamenv.environment(), capture_output=True, check=True)
    return case


# The stock solver's dictionaries (its cloud and plain k-epsilon), with the
# case's parameters by #include
STOCK_TEMPLATE = foamenv.ROOT / "openfoam" / "bench" / "DPMFoam"


def stock_case(folder: Path, ours: Path) -> Path:
    """The same case for stock DPMFoam: the mesh, fields, parcels, injection
    and steps of ours; OpenFOAM's own models (openfoam/bench/DPMFoam) and no
    project library."""
    case = folder / "DPMFoam"
    shutil.copytree(ours, case)
    for path in STOCK_TEMPLATE.rglob("*"):
        if path.is_file():
            shutil.copy(path, case / path.relative_to(STOCK_TEMPLATE))
    with FoamFile(case / "system" / "controlDict") as f:
        f["application"] = "DPMFoam"
        del f["libs"]
        f["functions"] = {}
    # The inlet's solidsDisplacingInletVelocity is the project library's: a
    # plain fixed value (the parcels are all in the pipe at t = 0 here, so
    # nothing is injected and the two are the same)
    u_file = case / "0" / "U.water"
    u_file.write_text(re.sub(r"type\s+solidsDisplacingInletVelocity;(.*?)value",
                             "type            fixedValue;\n        value", u_file.read_text(), flags=re.S))
    return case


_EXEC = re.compile(r"^ExecutionTime = ([0-9.eE+-]+) s")
_FRACTION = re.compile(r"^Fluid fraction \(64 parts\): ([0-9.eE+-]+) s CPU this step")
_SUBCYCLES = re.compile(r"^\s*(\d+) move-collide subCycles")
_PARCELS = re.compile(r"^\s*Current number of parcels\s*=\s*(\d+)")
_COURANT = re.compile(r"^Courant Number mean: \S+ max: ([0-9.eE+-]+)")
_SPLIT = re.compile(r"^Step CPU split \(s\): cloud (\S+) sources (\S+) fluidFraction (\S+) fluid (\S+)")
# the flat DEM loop's parts of its cloud step (docs/models.md, The DEM loop)
_FLAT_SPLIT = re.compile(r"^Flat DEM split \(s\): forces (\S+) motion (\S+) contacts (\S+) handBack (\S+) track (\S+)")
FLAT_PARTS = ("forces", "motion", "contacts", "hand_back", "track")
SPLIT_PARTS = ("cloud", "sources", "fluid_fraction", "fluid")


def _per_step(lines: list[str], pattern: re.Pattern, group: int = 1) -> list[int]:
    """Sum of pattern's integer (its group) over each CFD step ("Time = " starts one)."""
    steps: list[int] = []
    for line in lines:
        if line.startswith("Time = "):
            steps.append(0)
        elif steps and (m := pattern.match(line)):
            steps[-1] += int(m.group(group))
    return steps


def on_two_processes(case: Path, folder: Path, cfg) -> Path:
    """A copy of the prepared `case` in `folder` for two processes (run_timed
    decomposes it): its coarsest pressure level sized for two."""
    shutil.copytree(case, folder, ignore=shutil.ignore_patterns("log.*", "[1-9]*", "0.*"))
    with FoamFile(folder / "system" / "caseParameters") as f:
        f["pCoarsestCells"] = casegen.coarsest_cells(cfg.mesh, 2)
    return folder


def run_timed(case: Path, solver: str, n_procs: int = 1) -> dict:
    """Run `solver` on `case` (decomposed axially when n_procs > 1); the
    per-step figures from its log and its max RSS (the process tree's, from
    wait4)."""
    env = foamenv.environment()
    if n_procs > 1:
        with FoamFile(case / "system" / "decomposeParDict") as f:
            f["numberOfSubdomains"] = n_procs
            f["simpleCoeffs"]["n"] = [1, 1, n_procs]
        subprocess.run(["decomposePar", "-force"], cwd=case, env=env, capture_output=True, check=True)
        args = ["mpirun", "--oversubscribe", "-np", str(n_procs), solver, "-parallel"]
    else:
        args = [solver]
    log_path = case / f"log.{solver}.np{n_procs}"
    t0 = time.monotonic()
    with open(log_path, "w") as log:
        proc = subprocess.Popen(args, cwd=case, env=env, stdout=log, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    text = log_path.read_text(errors="replace")
    if proc.returncode != 0:
        raise RuntimeError(f"{solver} failed on {case} (exit {proc.returncode}); see {log_path}:\n{text[-2000:]}")
    lines = text.splitlines()
    exec_times = [float(m.group(1)) for line in lines if (m := _EXEC.match(line))]
    step_times = np.diff([0.0, *exec_times])
    measured = step_times[WARMUP_STEPS:]
    fractions = [float(m.group(1)) for line in lines if (m := _FRACTION.match(line))][WARMUP_STEPS:]
    subcycles = [int(m.group(1)) for line in lines if (m := _SUBCYCLES.match(line))][WARMUP_STEPS:]
    parcels = [int(m.group(1)) for line in lines if (m := _PARCELS.match(line))]
    # ours prints the split of every step (cloud, sources, fluid fraction, fluid)
    splits = np.array([[float(v) for v in m.groups()] for line in lines if (m := _SPLIT.match(line))])
    split = None
    if len(splits) > WARMUP_STEPS:
        medians = np.median(splits[WARMUP_STEPS:], axis=0)
        split = {f"{part}_s": float(v) for part, v in zip(SPLIT_PARTS, medians)}
        if subcycles and len(parcels) > WARMUP_STEPS:
            split["cloud_us_per_parcel_substep"] = (1e6 * split["cloud_s"]
                                                    / (parcels[WARMUP_STEPS] * statistics.median(subcycles)))
    fluid = np.array([[float(v) for v in m.groups()] for line in lines if (m := FLUID_SPLIT.match(line))])
    fluid_split = None
    if len(fluid) > WARMUP_STEPS:
        fluid_split = {f"{part}_s": float(v) for part, v in zip(FLUID_PARTS, np.median(fluid[WARMUP_STEPS:], axis=0))}
    p_iterations = _per_step(lines, P_SOLVE, group=2)[WARMUP_STEPS:]
    courant = [float(m.group(1)) for line in lines if (m := _COURANT.match(line))]
    flat = np.array([[float(v) for v in m.groups()] for line in lines if (m := _FLAT_SPLIT.match(line))])
    flat_split = None
    if len(flat) > WARMUP_STEPS and subcycles and len(parcels) > WARMUP_STEPS:
        medians = np.median(flat[WARMUP_STEPS:], axis=0)
        flat_split = {f"{part}_s": float(v) for part, v in zip(FLAT_PARTS, medians)}
        per = 1e6 / (parcels[WARMUP_STEPS] * statistics.median(subcycles))
        # per parcel and DEM sub-step: the sub-steps' own work, and all of the cloud's
        flat_split["substep_us_per_parcel_substep"] = per * (flat_split["motion_s"] + flat_split["contacts_s"])
        flat_split["contacts_us_per_parcel_substep"] = per * flat_split["contacts_s"]
        flat_split["all_us_per_parcel_substep"] = per * float(np.median(flat[WARMUP_STEPS:].sum(axis=1)))
    return {
        "n_procs": n_procs, "steps": len(step_times), "measured_steps": len(measured),
        "s_per_step_median": float(statistics.median(measured)) if len(measured) else math.nan,
        "s_per_step_min": float(measured.min()) if len(measured) else math.nan,
        "s_per_step_max": float(measured.max()) if len(measured) else math.nan,
        "parcels_start": parcels[WARMUP_STEPS] if len(parcels) > WARMUP_STEPS else None,
        "parcels_end": parcels[-1] if parcels else None,
        "dem_substeps_per_step_median": float(statistics.median(subcycles)) if subcycles else None,
        "fluid_fraction_s_per_step_median": float(statistics.median(fractions)) if fractions else None,
        "split_median_s": split,
        "fluid_split_median_s": fluid_split,
        "p_iterations_per_step_median": float(statistics.median(p_iterations)) if p_iterations else None,
        # the largest of the steps' Courant numbers, warm-up included: a sane start keeps water alone's
        "courant_max": max(courant) if courant else None,
        "flat_dem_split_median_s": flat_split,
        # wait4's maximum resident set: the largest single process (one rank on np > 1)
        "max_rss_mb": usage.ru_maxrss / 1024, "wall_s": wall,
        "log": str(log_path),  # made relative to the record's folder by benchmark()
    }


def machine() -> dict:
    model = ""
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    mem = 0
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal"):
                mem = int(line.split()[1]) / 1024**2
    return {"cpu": model, "cores": os.cpu_count(), "memory_gib": round(mem, 1), "os": platform.platform(),
            "python": platform.python_version()}


def benchmark(out: Path, small: bool = False, log=print, command: str = "python -m pycase.bench") -> dict:
    """Run the benchmark into out/ (work folders) and return its record.
    small: the smoke pipe with a few hundred parcels (a check of the
    machinery, seconds instead of minutes)."""
    foamenv.check_built()
    out = Path(out)
    shutil.rmtree(out / "work", ignore_errors=True)
    steps = WARMUP_STEPS + (5 if small else MEASURED_STEPS)
    preset = "smoke" if small else "paper"
    # name: (d_p, parcels, C_v in the paper pipe, whether stock DPMFoam runs it too: the 2 mm cases,
    # where ours/stock is measured); the parcels are the full pipe's (CaseConfig.pipe_particles:
    # 10,830, 21,660 and 86,640) rounded, and kept round so that the records compare
    cases = {"2mm": (2e-3, 300, 0.025, True)} if small else \
        {"2mm": (2e-3, 11_000, 0.025, True), "2mm_cv5": (2e-3, 22_000, 0.05, True), "1mm": (1e-3, 88_000, 0.025, False)}
    # the bench's own earlier record does not count as a change to the code
    dirty = subprocess.run(["git", "-C", str(foamenv.ROOT), "status", "--porcelain", "--untracked-files=no",
                            "--", ".", ":(exclude)bench"], capture_output=True, text=True).stdout.strip()
    record = {"machine": machine(), "command": command, "git_commit": casegen.git_commit(),
              "uncommitted_changes": bool(dirty),
              "date": time.strftime("%Y-%m-%dT%H:%M:%S"), "preset": preset, "cases": {}}
    water_fluid_s = None
    for name, (dp, n, cv, with_stock) in cases.items():
        # OpenFOAM's DEM loop as "denseParticleFoamLoth" (the name the records have kept); the flat loop below
        cfg = make_config(preset, table2_row=None, cv=cv, uf=4.5, dp=dp, n_procs=1, dem_loop="openfoam")
        work = out / "work" / name
        positions = prefill(cfg, n)
        ours = our_case(work, cfg, positions, steps)
        entry = {"dp_m": dp, "parcels": n, "cv": cv, "cells": ogrid(cfg.mesh).n_cells, "cfd_steps": steps,
                 "dt_cfd_s": cfg.timing.dt_cfd, "dt_dem_s": cfg.timing.dt_dem}
        if name == "2mm":
            # water alone on the same mesh and steps: the single-phase fluid step
            water = our_case(work / "water", cfg.model_copy(update={"cv": 0.0}), positions[:0], steps)
            log(f"bench: {name}: denseParticleFoamLoth, water alone, {steps} steps")
            entry["denseParticleFoamLoth_water"] = run_timed(water, foamenv.SOLVER)
            water_fluid_s = entry["denseParticleFoamLoth_water"]["split_median_s"]["fluid_s"]
        if with_stock:
            stock = stock_case(work, ours)
            log(f"bench: {name}: DPMFoam, {n} parcels, {steps} steps")
            entry["DPMFoam"] = run_timed(stock, "DPMFoam")
        log(f"bench: {name}: denseParticleFoamLoth, {n} parcels, {steps} steps")
        entry["denseParticleFoamLoth"] = run_timed(ours, foamenv.SOLVER)
        # the same case with the flat DEM loop (docs/models.md, The DEM loop)
        flat = our_case(work / "flat", cfg.model_copy(update={"dem_loop": "flat"}), positions, steps)
        log(f"bench: {name}: denseParticleFoamLoth --dem-loop flat, {n} parcels, {steps} steps")
        entry["denseParticleFoamLoth_flat"] = run_timed(flat, foamenv.SOLVER)
        entry["flat_speedup_per_step"] = (entry["denseParticleFoamLoth"]["s_per_step_median"]
                                          / entry["denseParticleFoamLoth_flat"]["s_per_step_median"])
        if "DPMFoam" in entry:
            entry["ratio_vs_dpmfoam"] = (entry["denseParticleFoamLoth"]["s_per_step_median"]
                                         / entry["DPMFoam"]["s_per_step_median"])
            entry["flat_ratio_vs_dpmfoam"] = (entry["denseParticleFoamLoth_flat"]["s_per_step_median"]
                                              / entry["DPMFoam"]["s_per_step_median"])
        if name == "2mm":
            log(f"bench: {name}: denseParticleFoamLoth on 2 processes")
            entry["denseParticleFoamLoth_np2"] = run_timed(on_two_processes(ours, work / "np2", cfg), foamenv.SOLVER,
                                                           n_procs=2)
            ours_s = entry["denseParticleFoamLoth"]["s_per_step_median"]
            entry["np2_speedup"] = ours_s / entry["denseParticleFoamLoth_np2"]["s_per_step_median"]
            # the flat loop on 2 processes (its halos), and on one against the facets
            log(f"bench: {name}: denseParticleFoamLoth --dem-loop flat on 2 processes")
            entry["denseParticleFoamLoth_flat_np2"] = run_timed(on_two_processes(flat, work / "flat-np2", cfg),
                                                                foamenv.SOLVER, n_procs=2)
            entry["flat_np2_speedup"] = (entry["denseParticleFoamLoth_flat"]["s_per_step_median"]
                                         / entry["denseParticleFoamLoth_flat_np2"]["s_per_step_median"])
            log(f"bench: {name}: denseParticleFoamLoth --dem-loop flat --flat-wall mesh")
            flat_mesh = our_case(work / "flat-mesh", cfg.model_copy(update={"dem_loop": "flat", "flat_wall": "mesh"}),
                                 positions, steps)
            entry["denseParticleFoamLoth_flat_mesh"] = run_timed(flat_mesh, foamenv.SOLVER)
            paper = make_config("paper")
            entry["projected_paper_baseline_h_np2"] = (entry["denseParticleFoamLoth_np2"]["s_per_step_median"]
                                                       * paper.timing.end_time / paper.timing.dt_cfd / 3600)
            # the same with the flat loop (the default): the paper preset's row at C_v 2.5 % on two processes
            entry["projected_paper_flat_h_np2"] = (entry["denseParticleFoamLoth_flat_np2"]["s_per_step_median"]
                                                   * paper.timing.end_time / paper.timing.dt_cfd / 3600)
        for solver, e in entry.items():
            if isinstance(e, dict) and "s_per_step_median" in e:
                # per simulated second: solvers or presets on different CFD steps compare here
                e["s_per_simulated_s"] = e["s_per_step_median"] / cfg.timing.dt_cfd
                # the two-phase fluid step against water alone's (issue 21 item 2's target: <= 1.2),
                # both on one core
                split = e["split_median_s"]
                if split and water_fluid_s and solver != "denseParticleFoamLoth_water" and e["n_procs"] == 1:
                    e["fluid_vs_water"] = split["fluid_s"] / water_fluid_s
        for figures in entry.values():  # each solver's log, from the record's folder
            if isinstance(figures, dict) and "log" in figures:
                figures["log"] = str(Path(figures["log"]).relative_to(out))
        record["cases"][name] = entry
    write_record(out / ("smoke.json" if small else "latest.json"), record)
    return record


def write_record(path: Path, record: dict) -> None:
    """Write the bench's record, keeping the real runs of the one it
    replaces: they are measured apart from the bench (record_run)."""
    path = Path(path)
    if path.exists() and REAL_RUNS not in record:
        real = json.loads(path.read_text()).get(REAL_RUNS)
        if real:
            record = dict(record, **{REAL_RUNS: real})
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, json.dumps(record, indent=2) + "\n")


# bench/latest.json's section of whole real runs' measured wall times (issue 21
# item 4: the paper preset's row 2 to 4 s on two cores), beside the bench's steps
REAL_RUNS = "real_runs"


def real_run_entry(run_dir: Path, command: str) -> dict:
    """A finished run's measured cost for bench/latest.json: the solver's
    wall (ClockTime) and CPU (ExecutionTime) seconds summed over its
    sittings (summary.json's wall_time_s), per simulated second, the fluid's cost over
    the averaging window (summary.json's fluid_cost), and what the run was.
    The machine is the recorder's: record a run on the machine that ran it."""
    run_dir = Path(run_dir)
    summary_path = run_dir / "results" / "summary.json"
    if not summary_path.exists():
        raise ValueError(f"{run_dir} has no results/summary.json: record a finished run")
    summary = json.loads(summary_path.read_text())
    cfg = casegen.read_config(run_dir)
    wall = summary["wall_time_s"]  # the solver log's sums over the sittings (post.results.post_process)
    simulated = summary["simulated_time_s"]
    return {
        "run": str(run_dir), "command": command, "recorded": time.strftime("%Y-%m-%dT%H:%M:%S"),
        "machine": machine(), "git_commit": summary.get("git_commit"), "build_id": summary.get("build_id"),
        "preset": cfg.preset, "table2_row": cfg.table2_row, "cv": cfg.cv, "uf_m_s": cfg.uf, "dp_m": cfg.dp,
        "n_procs": cfg.n_procs, "dem_loop": cfg.dem_loop, "dt_cfd_s": cfg.timing.dt_cfd,
        "dt_dem_s": cfg.timing.dt_dem, "simulated_time_s": simulated,
        "particles_in_pipe": summary["particles"]["in_pipe"],
        "solver_starts": wall.get("solver_starts"), "solver_wall_s": wall["solver_clock_time_s"],
        "solver_cpu_s": wall["solver_execution_time_s"], "solver_wall_h": wall["solver_clock_time_s"] / 3600,
        "wall_s_per_simulated_s": wall["solver_clock_time_s"] / simulated,
        "window_fluid_cost": summary.get("fluid_cost"),
    }


def record_run(run_dir: Path, out: Path, command: str) -> dict:
    """Add (or replace) a finished run's entry in out/latest.json's real
    runs, keeping the rest of the record; return the entry."""
    run_dir = Path(run_dir)
    entry = real_run_entry(run_dir, command)
    path = Path(out) / "latest.json"
    record = json.loads(path.read_text()) if path.exists() else {}
    name = f"{entry['preset']}-" + (f"row{entry['table2_row']}" if entry["table2_row"] else run_dir.name) + \
        f"-np{entry['n_procs']}"
    record.setdefault(REAL_RUNS, {})[name] = entry
    write_record(path, record)
    return entry


SOLVER_ENTRIES = ("DPMFoam", "denseParticleFoamLoth", "denseParticleFoamLoth_flat", "denseParticleFoamLoth_np2",
                  "denseParticleFoamLoth_flat_np2", "denseParticleFoamLoth_flat_mesh", "denseParticleFoamLoth_water")


def main(argv: list[str] | None = None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="python -m pycase.bench", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", type=Path, default=foamenv.ROOT / "bench")
    p.add_argument("--small", action="store_true", help="the smoke pipe, a few hundred parcels (a quick check)")
    p.add_argument("--record-run", type=Path, metavar="RUN_DIR",
                   help="instead of benchmarking, add a finished run's measured wall time to the record's real runs")
    args = p.parse_args(argv)
    command = " ".join(["python -m pycase.bench", *(argv if argv is not None else sys.argv[1:])])
    if args.record_run:
        try:
            e = record_run(args.record_run, args.out, command)
        except (ValueError, OSError, KeyError) as err:
            print(f"bench: {err}", file=sys.stderr)
            return 2
        print(f"bench: {e['run']}: {e['simulated_time_s']:g} s simulated in {e['solver_wall_h']:.2f} h of wall "
              f"({e['solver_starts']} sittings, {e['n_procs']} processes, CPU {e['solver_cpu_s']:.0f} s): "
              f"{args.out / 'latest.json'}")
        return 0
    record = benchmark(args.out, small=args.small, command=command)
    for name, entry in record["cases"].items():
        for solver in SOLVER_ENTRIES:
            if solver in entry:
                e = entry[solver]
                print(f"bench: {name} {solver}: {e['s_per_step_median']:.3f} s per CFD step "
                      f"({e['parcels_start']} parcels, {e['dem_substeps_per_step_median']} DEM sub-steps, "
                      f"max RSS {e['max_rss_mb']:.0f} MB)")
                if e["split_median_s"]:
                    print("bench:     split (median s): " + ", ".join(f"{k} {v:.3g}" for k, v in e["split_median_s"].items()))
                if e.get("fluid_split_median_s"):
                    print("bench:     fluid (median s): "
                          + ", ".join(f"{k} {v:.3g}" for k, v in e["fluid_split_median_s"].items())
                          + f"; {e['p_iterations_per_step_median']:.0f} pressure iterations a step"
                          + (f"; {e['fluid_vs_water']:.2f} x water alone" if "fluid_vs_water" in e else ""))
                if e.get("flat_dem_split_median_s"):
                    print("bench:     flat DEM loop (median s): "
                          + ", ".join(f"{k} {v:.3g}" for k, v in e["flat_dem_split_median_s"].items()))
        print(f"bench: {name}: flat DEM loop {entry['flat_speedup_per_step']:.2f} x faster per CFD step")
        if "ratio_vs_dpmfoam" in entry:
            print(f"bench: {name}: ours/stock {entry['ratio_vs_dpmfoam']:.2f}, flat loop/stock "
                  f"{entry['flat_ratio_vs_dpmfoam']:.2f}")
        if "np2_speedup" in entry:
            print(f"bench: {name}: np=2 speed-up "
                  f"{entry['np2_speedup']:.2f}, paper baseline (4 s) projected "
                  f"{entry['projected_paper_baseline_h_np2']:.1f} h on 2 cores")
        if "flat_np2_speedup" in entry:
            print(f"bench: {name}: flat DEM loop np=2 speed-up {entry['flat_np2_speedup']:.2f}; against the "
                  f"facets {entry['denseParticleFoamLoth_flat_mesh']['s_per_step_median']:.3f} s per CFD step")
    return 0


if __name__ == "__main__":
    sys.exit(main())
