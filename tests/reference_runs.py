"""The smoke runs that CI makes and compares with the stored reference data
(tests/reference/), in one place for the tests and for `make reference`."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from pycase import cli
from pycase.post.readers import read_columns, read_results
from pycase.post.results import area_mean

REFERENCE = Path(__file__).parent / "reference"

# name -> run-case run options after "--preset smoke"
RUNS = {
    "smoke": [],                                   # particles: C_v 0.5 %, U_f 4.5 m/s, d 2 mm, 0.2 s
    "water": ["--cv", "0", "--end-time", "0.1"],   # water alone, 0.1 s
}
PROFILES = ("alpha_p", "Uz_fluid_m_s", "u_rms_m_s", "Uz_particle_m_s")
# Each compared value may move by 4 combined standard errors (batch means)
# plus a floor: the batch errors of a 0.1 s window of 2-3 samples understate
# the run-to-run spread (floors as in the serial/parallel comparison)
N_SIGMA = 4.0
FLOORS = {"alpha_p": 0.0, "Uz_fluid_m_s": 0.09, "u_rms_m_s": 0.01, "Uz_particle_m_s": 0.1, "I_total": 0.0}
# A velocity profile as a whole: its area mean over the rings within N_SIGMA
# combined errors plus 0.05 m/s (about 1 % of the velocity; a ring's batch
# error of 2-3 samples understates the spread, as in the serial/parallel
# comparison), so that a 5 % change of the whole profile fails where each
# ring's own tolerance would let it through
AREA_MEAN_PROFILES = ("Uz_fluid_m_s", "Uz_particle_m_s")
AREA_MEAN_FLOOR = 0.05


def make_run(out: Path, name: str) -> tuple[Path, dict, dict]:
    assert cli.main(["run", "--preset", "smoke", "--quiet", "--out", str(out), *RUNS[name]]) == 0
    return out, *read_run(out)


def read_run(out: Path) -> tuple[dict, dict]:
    return read_results(out)


def read_reference(name: str) -> tuple[dict, dict]:
    """The stored summary numbers and profiles of a reference run."""
    return json.loads((REFERENCE / f"{name}.json").read_text()), read_columns(REFERENCE / f"{name}_profiles.csv")


def differences(run: tuple[dict, dict], reference: tuple[dict, dict]) -> list[str]:
    """What lies outside its tolerance: one line per quantity and ring."""
    (summary, prof), (ref, ref_prof) = run, reference
    out = []
    if not np.allclose(prof["r_over_R"], ref_prof["r_over_R"]):
        return ["the radial bins differ from the reference's"]
    for name in PROFILES:
        both = np.isfinite(prof[name]) & np.isfinite(ref_prof[name])
        if (np.isfinite(prof[name]) != np.isfinite(ref_prof[name])).any():
            out.append(f"{name}: rings with data differ from the reference's")
        err = np.hypot(np.nan_to_num(prof[f"{name}_stderr"]), np.nan_to_num(ref_prof[f"{name}_stderr"]))
        tol = N_SIGMA * err + FLOORS[name]
        for i in np.flatnonzero(both & (np.abs(prof[name] - ref_prof[name]) > tol)):
            out.append(f"{name} ring {i} (r/R {prof['r_over_R'][i]:.3f}): {prof[name][i]:.5g}, reference "
                       f"{ref_prof[name][i]:.5g} +- {tol[i]:.3g}")
    for name in AREA_MEAN_PROFILES:
        (a, ea), (b, eb) = (area_mean(x[name], np.nan_to_num(x[f"{name}_stderr"])) for x in (prof, ref_prof))
        tol = N_SIGMA * math.hypot(ea, eb) + AREA_MEAN_FLOOR
        if np.isfinite(a) and np.isfinite(b) and abs(a - b) > tol:
            out.append(f"{name} area mean: {a:.5g}, reference {b:.5g} +- {tol:.3g}")
    p, q = summary["pressure"], ref["pressure"]
    tol = N_SIGMA * math.hypot(p["I_total_stderr"], q["I_total_stderr"]) + FLOORS["I_total"]
    if abs(p["I_total"] - q["I_total"]) > tol:
        out.append(f"I_total: {p['I_total']:.5g}, reference {q['I_total']:.5g} +- {tol:.3g}")
    return out


# The CPU features that pick glibc's maths kernels (exp, log, pow): two
# machines that agree on them and on the CPU model run the same binaries to
# the same last bit; others may differ there, and the DEM's collisions make
# such differences grow into a statistical difference within 0.2 s
_LIBM_FLAGS = ("avx", "avx2", "avx512f", "fma", "sse4_2")


def machine_kind() -> dict:
    """The CPU model and the maths-relevant flags of this machine."""
    model, flags = "unknown", set()
    for line in Path("/proc/cpuinfo").read_text().splitlines() if Path("/proc/cpuinfo").exists() else []:
        key, _, value = line.partition(":")
        if key.strip() == "model name" and model == "unknown":
            model = value.strip()
        elif key.strip() == "flags" and not flags:
            flags = set(value.split())
    return {"cpu_model": model, "cpu_flags": sorted(flags & set(_LIBM_FLAGS))}


def reference_record(summary: dict) -> dict:
    """The summary numbers stored beside the profiles, and the machine kind
    that made them (the bit-for-bit comparison holds only on that kind)."""
    return {"inputs": summary["inputs"], "git_commit": summary["git_commit"],
            "simulated_time_s": summary["simulated_time_s"], "pressure": summary["pressure"],
            "particles": summary["particles"], "machine": machine_kind()}


def exact_differences(run: tuple[dict, dict], reference: tuple[dict, dict]) -> list[str]:
    """What differs from the reference beyond the files' own precision: the
    serial smoke runs are deterministic (fixed seeds, one process) and were
    measured bit-for-bit equal across rebuilds and reruns on one machine
    kind.  I_total and dp from summary.json (full doubles: 1e-12), every
    profile value from profiles.csv (8 significant digits: 1e-7), the
    particle counts exactly."""
    (summary, prof), (ref, ref_prof) = run, reference
    out = []
    for key in ("I_total", "dp_Pa"):
        a, b = summary["pressure"][key], ref["pressure"][key]
        if not math.isclose(a, b, rel_tol=1e-12):
            out.append(f"{key}: {a!r}, reference {b!r}")
    for key in ("injected", "in_pipe", "escaped"):
        if summary["particles"][key] != ref["particles"][key]:
            out.append(f"particles {key}: {summary['particles'][key]}, reference {ref['particles'][key]}")
    for name in ref_prof:
        a, b = np.asarray(prof[name]), np.asarray(ref_prof[name])
        if a.shape != b.shape or not np.allclose(a, b, rtol=1e-7, atol=0, equal_nan=True):
            out.append(f"{name}: {np.array2string(a, precision=8)}, reference {np.array2string(b, precision=8)}")
    return out


def assert_same_statistics(run: tuple[dict, dict], reference: tuple[dict, dict]) -> None:
    """A run of the smoke case that differs from the reference run (or from
    another run of that case) only in its random draws (a run on 2
    processes, an interrupted and resumed run): the same particles injected
    (the injection is exact), escaped counts within Poisson noise (3 sigma),
    the profiles within 4 combined standard errors (batch means; plus 2 % of
    the velocity scale for the water's profiles, whose batch errors of a
    0.1 s window understate the run-to-run spread), the particles'
    area-mean axial velocity, I_total and dp within 4 combined standard
    errors, and the run's own momentum balance closed (the momentum-balance
    test's 2 %)."""
    (summary, prof), (other, other_prof) = run, reference
    p, q = summary["particles"], other["particles"]
    assert p["balance_error"] == 0
    assert p["injected"] == q["injected"]
    assert abs(p["escaped"] - q["escaped"]) <= 3 * math.sqrt(p["escaped"] + q["escaped"])
    # the water's interstitial mean, U_f within the in-situ alpha_p's departure
    # from C_v (tests/cases/test_smoke_run.py, test_mean_fluid_velocity_...)
    assert summary["pressure"]["Uz_fluid_mean_plane_m_s"] == pytest.approx(4.5, rel=2.5e-3)
    for name, floor in (("alpha_p", 0.0), ("Uz_fluid_m_s", 0.09), ("u_rms_m_s", 0.01)):
        err = np.hypot(prof[f"{name}_stderr"], other_prof[f"{name}_stderr"])
        assert np.all(np.abs(prof[name] - other_prof[name]) <= 4 * err + floor), name
    # The particles' axial velocity as the area mean over the rings: a ring's
    # mean is over a handful of beads in 2-3 samples, whose batch error is
    # unreliable (measured, serial against 2 processes: ring 1 apart by
    # 0.19 m/s against 4 sigma = 0.12 m/s; the area means 4.417 +- 0.021 and
    # 4.480 +- 0.012 m/s); plus 0.05 m/s, 1 % of the velocity, for the same reason
    (va, ea), (vb, eb) = (area_mean(x["Uz_particle_m_s"], x["Uz_particle_m_s_stderr"]) for x in (prof, other_prof))
    assert abs(va - vb) <= 4 * math.hypot(ea, eb) + 0.05
    a, b = summary["pressure"], other["pressure"]
    assert abs(a["I_total"] - b["I_total"]) <= 4 * math.hypot(a["I_total_stderr"], b["I_total_stderr"])
    assert abs(a["dp_Pa"] - b["dp_Pa"]) <= 4 * math.hypot(a["dp_Pa_stderr"], b["dp_Pa_stderr"])
    assert abs(summary["momentum_residual_fraction"]) < 0.02
