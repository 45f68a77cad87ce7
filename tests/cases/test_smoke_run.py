"""End to end: real `smoke` runs of the solver through the CLI, checked for
conservation and physical sanity.  These are the CI's OpenFOAM runs."""
import csv
import json
import math
import shutil

import numpy as np
import pytest

from pycase import cli, liftmap, locks, timedirs
from pycase.casegen import disk_estimate, read_config
from pycase.config import WATER_DENSITY, WATER_VISCOSITY
from pycase.post.readers import plane_samples
from pycase.post.results import area_mean, equal_area_edges, section_ring_means
from pycase.validation import colebrook_friction_factor
from reference_runs import (AREA_MEAN_FLOOR, FLOORS, N_SIGMA, RUNS, differences, exact_differences, machine_kind, make_run,
                            read_reference, read_run)

pytestmark = pytest.mark.solver
G = 9.81


def run(tmp_path_factory, name, *argv):
    out = tmp_path_factory.mktemp(name) / "run"
    assert cli.main(["run", "--preset", "smoke", "--quiet", "--out", str(out), *argv]) == 0
    return out, *read_run(out)


@pytest.fixture(scope="module")
def particles(tmp_path_factory, built):
    return make_run(tmp_path_factory.mktemp("smoke") / "run", "smoke")


@pytest.fixture(scope="module")
def water(tmp_path_factory, built):
    return make_run(tmp_path_factory.mktemp("water") / "run", "water")


@pytest.mark.parametrize("name", list(RUNS))
def test_matches_the_stored_reference(name, request):
    """The CI's smoke runs against tests/reference/ (tolerances there)."""
    out, summary, prof = request.getfixturevalue({"smoke": "particles", "water": "water"}[name])
    problems = differences((summary, prof), read_reference(name))
    assert not problems, "\n".join(problems) + "\n(if the change is intended: make reference, review the diff)"


@pytest.mark.parametrize("name", list(RUNS))
def test_matches_the_stored_reference_bit_for_bit(name, request):
    """The CI's serial smoke runs are deterministic: on the machine kind
    that made tests/reference/ they give its numbers to the files' precision
    (measured: I_total 1.5785951488469188 in three runs across two builds),
    so any change to the results fails here and is made deliberate by
    `make reference`.  Elsewhere the last bits of the maths library may
    differ (tests/reference_runs.machine_kind): skipped, the statistical
    comparison above still holds."""
    reference = read_reference(name)
    made_on = reference[0].get("machine")
    if made_on != machine_kind():
        pytest.skip(f"reference made on {made_on}, this machine is {machine_kind()}: `make reference` here "
                    "to compare bit for bit")
    _, summary, prof = request.getfixturevalue({"smoke": "particles", "water": "water"}[name])
    problems = exact_differences((summary, prof), reference)
    assert not problems, "\n".join(problems) + "\n(if the change is intended: make reference, review the diff)"


def test_reference_comparison_catches_a_change(particles):
    """The comparison itself: the run against itself passes; a profile value
    moved by 5 of its tolerances, or I_total by 5, is reported."""
    _, summary, prof = particles
    assert differences((summary, prof), (summary, prof)) == []
    moved = {k: v.copy() for k, v in prof.items()}
    tol = N_SIGMA * math.sqrt(2) * prof["Uz_fluid_m_s_stderr"][0] + FLOORS["Uz_fluid_m_s"]
    moved["Uz_fluid_m_s"][0] += 5 * tol
    found = differences((summary, moved), (summary, prof))  # the ring, and with it the profile's area mean
    assert any(p.startswith("Uz_fluid_m_s ring 0 ") for p in found)
    assert all(p.startswith("Uz_fluid_m_s") for p in found), found
    shifted = json.loads(json.dumps(summary))
    shifted["pressure"]["I_total"] += 5 * N_SIGMA * math.sqrt(2) * summary["pressure"]["I_total_stderr"]
    assert [p.split(":")[0] for p in differences((shifted, prof), (summary, prof))] == ["I_total"]
    # Issue 19's floors: a 3 % change in I_total fails, and so does a 5 % change of
    # the water's velocity profile as a whole, or of the particles' once it is beyond
    # the area mean's own tolerance (this run's particle velocities are noisier: about
    # 6 % at 4 combined errors); for both the area mean is what catches it
    shifted["pressure"]["I_total"] = 1.03 * summary["pressure"]["I_total"]
    assert [p.split(":")[0] for p in differences((shifted, prof), (summary, prof))] == ["I_total"]
    for name in ("Uz_fluid_m_s", "Uz_particle_m_s"):
        mean, error = area_mean(prof[name], np.nan_to_num(prof[f"{name}_stderr"]))
        change = max(0.05, 1.2 * (N_SIGMA * math.sqrt(2) * error + AREA_MEAN_FLOOR) / mean)
        if name == "Uz_fluid_m_s":
            assert change == 0.05
        scaled = {k: v.copy() for k, v in prof.items()}
        scaled[name] = (1 + change) * prof[name]
        assert f"{name} area mean" in [p.split(":")[0] for p in differences((summary, scaled), (summary, prof))], name


def test_contract_files(particles):
    out, summary, profiles = particles
    record = json.loads((out / "case.json").read_text())
    assert record["config"]["preset"] == "smoke" and record["build_id"]
    for key in ("dp_Pa", "I_total", "I_excess", "particles", "in_situ_solids_fraction_profile_plane",
                "mean_slip_velocity_m_s", "wall_time_s"):
        assert key in summary
    assert list(profiles)[:3] == ["r_over_R", "alpha_p", "alpha_p_stderr"]
    assert (out / "Allrun").exists() and (out / "log.checkMesh").exists()
    # The disk use announced before the run (casegen.disk_estimate) against
    # the finished directory: 25 %
    used = sum(p.stat().st_size for p in out.rglob("*") if p.is_file())
    assert disk_estimate(read_config(out))["total"] == pytest.approx(used, rel=0.25)
    # Every figure of a run, with its pixel size (matplotlib's figure size at
    # 110 dpi; the pyvista window), read from the PNG header
    sizes = {"profiles": (1430, 440), "pressure_drop": (880, 396), "particles": (1210, 550),
             "particles_3d": (1400, 900), "collisions": (880, 396)}
    assert sorted(p.stem for p in (out / "results" / "figures").glob("*.png")) == sorted(sizes)
    for name, size in sizes.items():
        png = (out / "results" / "figures" / f"{name}.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000
        assert (int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")) == size, name


def test_slab_sampler_matches_the_written_cloud(particles):
    """The slabSampler's particles at each 0.05 s are exactly the written
    cloud's particles within the slab round the profile plane."""
    from pycase.casegen import case_parameters
    from pycase.post.readers import cloud_at_times, slab_samples

    out, _, _ = particles
    cfg = read_config(out)
    params = case_parameters(cfg)
    slabs = slab_samples(out)
    assert sorted(slabs) == pytest.approx([0.05, 0.1, 0.15, 0.2])
    for t, cloud in cloud_at_times(out, list(slabs)).items():
        sel = (cloud["points"][:, 2] >= params["slabZMin"]) & (cloud["points"][:, 2] <= params["slabZMax"])
        key = lambda pts: pts[np.lexsort(pts.T)]  # noqa: E731
        assert len(slabs[t]["points"]) == sel.sum()
        np.testing.assert_allclose(key(slabs[t]["points"]), key(cloud["points"][sel]), atol=1e-9)


def test_the_profile_plane_particles_are_the_slab_at_the_window_end(particles):
    """results/profile_plane_particles.csv (the cross-section pictures): the
    slab sampler's particles at its last sample in the window (0.2 s), within
    the slab and inside the pipe, with their velocities and diameters."""
    from pycase.casegen import case_parameters
    from pycase.post.readers import read_columns, slab_samples

    out, _, _ = particles
    cfg = read_config(out)
    params = case_parameters(cfg)  # the slab: +-slab_half_width round the cell centre nearest the plane
    col = read_columns(out / "results" / "profile_plane_particles.csv")
    last = slab_samples(out)[0.2]
    assert set(col["t_s"]) == {0.2} and len(col["x_m"]) == len(last["d"]) > 0
    assert np.all((col["z_m"] >= params["slabZMin"] - 1e-9) & (col["z_m"] <= params["slabZMax"] + 1e-9))
    assert params["slabZMax"] - params["slabZMin"] == pytest.approx(2 * cfg.sampling.slab_half_width)
    assert np.all(np.hypot(col["x_m"], col["y_m"]) < cfg.mesh.diameter / 2)
    assert np.allclose(col["d_m"], cfg.dp) and np.all(col["Uz_m_s"] > 0)  # 2 mm beads carried up
    np.testing.assert_allclose(np.sort(col["Uz_m_s"]), np.sort(last["U"][:, 2]), rtol=1e-5)


def test_particles_are_conserved_exactly(particles):
    _, summary, _ = particles
    p = summary["particles"]
    assert p["injected"] > 300 and p["in_pipe"] > 100 and p["escaped_by_patch"]["outlet"] > 0
    assert p["injected"] == p["in_pipe"] + p["escaped"]
    assert p["balance_error"] == 0


def test_injection_rate_is_exact(particles):
    # pipeInletInjection keeps floor(N t) inserted by time t, N = C_v U_f A / V_p:
    # by hand 0.005 x 4.5 m/s x pi (15.2 mm)^2 / (pi (2 mm)^3 / 6) = 3,898.8 /s
    _, summary, _ = particles
    p = summary["particles"]
    assert p["injection_rate_per_s"] == pytest.approx(3898.8, rel=1e-5)
    assert p["injected"] == math.floor(p["injection_rate_per_s"] * summary["simulated_time_s"] + 1e-9)


def test_collisions_output(particles):
    out, summary, _ = particles
    c = summary["collisions"]
    assert c["window_z_m"] == [0.3, 0.5]  # the smoke preset's pressure planes
    with open(out / "results" / "collisions.csv") as f:
        rows = list(csv.DictReader(f))
    # One row per 0.05 s interval of the 0.2 s run; the totals are the rows' sums
    assert [float(r["t_end_s"]) for r in rows] == pytest.approx([0.05, 0.1, 0.15, 0.2])
    for name in ("pp_window", "pw_window", "pp_all", "pw_all"):
        assert c[f"{name}_total"] == sum(int(r[name]) for r in rows)
    # Particles do reach the wall and each other in the pipe, and the window is part of the pipe
    assert c["pw_all_total"] > 0 and c["pp_all_total"] > 0
    assert c["pw_window_total"] <= c["pw_all_total"] and c["pp_window_total"] <= c["pp_all_total"]
    png = out / "results" / "figures" / "collisions.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_mean_fluid_velocity_equals_inlet_velocity(particles, water):
    """The area mean of the water's (interstitial) U_z over the upper pressure
    plane.  Water alone: incompressible, it carries U_f A through every
    plane; the cells' mean differs from the faces' flux by interpolation only
    (4e-8 measured), so 1e-5.  With C_v 0.5 %: the inlet lets in U_f (1 - C_v)
    of water, so the mean is U_f (1 - C_v)/(1 - alpha_p) ~ U_f (1 + alpha_p - C_v)
    with alpha_p the plane's solids fraction (+1.1e-4 measured); 2.5e-3 holds
    alpha_p within half of C_v of it and tells it from the superficial
    U_f (1 - C_v), 0.5 % low."""
    for (_, summary, _), rel in ((particles, 2.5e-3), (water, 1e-5)):
        u = summary["pressure"]["Uz_fluid_mean_plane_m_s"]
        assert u == pytest.approx(summary["inputs"]["uf_m_s"], rel=rel)


def test_pressure_drop_exceeds_water_column(particles, water):
    for _, summary, _ in (particles, water):
        p = summary["pressure"]
        assert p["water_column_Pa"] == pytest.approx(WATER_DENSITY * G * (p["z_high_m"] - p["z_low_m"]))
        # The mean exceeds the column by at least two standard errors.
        assert p["dp_Pa"] - p["water_column_Pa"] > 2 * p["dp_Pa_stderr"]
        assert p["I_excess"] > 0


def test_momentum_balance_closes_and_the_wall_holds_the_water_back(particles, water):
    """The water's axial momentum in the slab between the pressure planes
    (momentumBalance function object, summary.json "momentum_balance"): the
    pressure, gravity, viscous, exchange, convection and unsteady terms the
    solver applies must add up to nothing.  Water alone closes to round-off
    (measured 3e-6 of the pressure force).  With particles the step's
    momentum is converged to within 2 % of the pressure force on average
    (measured 0.1 %); before the inlet took the injected volume into account
    and with two pressure correctors the residual was -6 % (-0.134 N of
    2.16 N), which was the whole of the 'friction deficit' with particles.
    Directions: the wall drags the upflow down (tau_w > 0, wall force < 0),
    the particles pull the water down (exchange < 0) and, with the paper's
    F_p = -V_p grad p, take part of the pressure force from it (pressure on
    solids > 0): together about their buoyant weight in the slab, within
    20 % (measured 0.95 of it with F_p and the axial spline; 0.79 with the
    divided method's pressure pulses, which held part of the weight; 0.91 with
    OpenFOAM's rho V DU/Dt, where the exchange alone carries it; the beads
    are still settling into their slip on the short pipe)."""
    for run_dir, summary, _ in (water, particles):
        b = summary["momentum_balance"]
        timing = read_config(run_dir).timing  # sampled on every 10th CFD step of the window
        assert b["n_steps"] == round((timing.average_end - timing.average_start) / (10 * timing.dt_cfd))
        assert b["length_m"] > 0.19
        assert summary["tau_w_Pa"] > 0 and b["wall_shear_N"] < 0 and b["pressure_N"] > 0
        assert summary["momentum_residual_fraction"] == b["residual_fraction_of_pressure"]
        # tau_w against Colebrook at 4.5 m/s, D = 30.4 mm (f = 0.0169): f/8 rho U^2 = 42.7 Pa;
        # 10 %: the smoke planes sit in the developing region on a coarse mesh (measured 40.4 Pa)
        assert summary["tau_w_Pa"] == pytest.approx(0.0169 / 8 * WATER_DENSITY * 4.5**2, rel=0.10)
    assert abs(water[1]["momentum_residual_fraction"]) < 1e-3
    assert abs(particles[1]["momentum_residual_fraction"]) < 0.02
    b = particles[1]["momentum_balance"]
    assert b["exchange_N"] < 0 and b["solids_buoyant_weight_N"] < 0 and b["pressure_on_solids_N"] > 0
    assert b["exchange_N"] - b["pressure_on_solids_N"] == pytest.approx(b["solids_buoyant_weight_N"], rel=0.2)
    assert abs(water[1]["momentum_balance"]["pressure_on_solids_N"]) < 1e-9


def test_particles_add_their_weight_to_the_pressure_drop(particles, water):
    """What the particles cost: I with particles is at least water's plus
    the in-situ solids' buoyant weight between the planes,
    (rho_p - rho_f) alpha_p / rho_f, within 3 combined standard errors plus
    0.01 (the water run's window is 0-0.1 s, start-up included, the
    particles' 0.1-0.2 s: water gives 1.5854 +- 0.0248 over the first and
    1.5783 +- 0.0017 over the second).  Measured: 1.5832 +- 0.0171 against
    1.5783 + 0.0073 on the same window (1.5786 +- 0.0155 with OpenFOAM's
    rho V DU/Dt instead of the paper's F_p).  Before the momentum fixes it
    was 1.4925 +- 0.040, whose noise this tolerance would still have let
    through: the momentum-balance test above is the one that caught that
    (residual -6 %).  And the swing of the pressure drop from step to step,
    within 10 % of its mean (issue 19's target): the injected volume used to
    push the whole column every step (standard deviation 6.5 times the mean
    on smoke, 19.4 kPa round 3.0 kPa); the inlet now lets that much less
    water in (1.3 times, 3.8 kPa round 3.1 kPa, the rest from the divided
    method's parts crossing cell faces one at a time), and the axial spline
    moves each part's volume smoothly (measured 39 Pa round 3.1 kPa, 1.3 %)."""
    (out, p_sum, _), (_, w_sum, _) = particles, water
    b = p_sum["momentum_balance"]
    alpha_p = b["solids_volume_m3"] / (b["area_m2"] * b["length_m"])  # in-situ, between the planes
    rho_p = read_config(out).material.rho_p
    expected = w_sum["pressure"]["I_total"] + (rho_p - WATER_DENSITY) / WATER_DENSITY * alpha_p
    column = w_sum["pressure"]["water_column_Pa"]
    tol = 3 * math.hypot(p_sum["pressure"]["I_total_stderr"], w_sum["pressure"]["I_total_stderr"]) + 0.01
    assert p_sum["pressure"]["I_total"] > expected - tol
    from pycase.post.readers import surface_field_value

    low, high = surface_field_value(out, "pressurePlaneLow"), surface_field_value(out, "pressurePlaneHigh")
    window = (low["t"] >= p_sum["averaging_window_s"][0] - 1e-9) & (low["t"] <= p_sum["averaging_window_s"][1] + 1e-9)
    dp = (low["areaAverage(p)"] - high["areaAverage(p)"])[window] * WATER_DENSITY + column
    assert p_sum["pressure"]["dp_Pa_step_std"] == pytest.approx(np.std(dp), rel=1e-9)  # the summary's, by hand
    assert p_sum["pressure"]["dp_Pa_step_change_rms"] == pytest.approx(np.sqrt(np.mean(np.diff(dp) ** 2)), rel=1e-9)
    assert np.std(dp) < 0.10 * np.mean(dp)


def test_single_phase_friction_near_colebrook(water):
    # docs/models.md, The case: 4.5 m/s in D = 30.4 mm, Re = 1.37e5, f = 0.0169, ~5.6 kPa/m.
    _, summary, _ = water
    d, u = 0.0304, summary["inputs"]["uf_m_s"]
    re = WATER_DENSITY * u * d / WATER_VISCOSITY
    f = colebrook_friction_factor(re)  # pinned to the Moody chart in test_validation.py
    assert f == pytest.approx(0.0169, abs=3e-4)
    expected = f / d * WATER_DENSITY * u**2 / 2
    p = summary["pressure"]
    measured = (p["dp_Pa"] - p["water_column_Pa"]) / (p["z_high_m"] - p["z_low_m"])
    # 20 %: the smoke pipe is 0.6 m long (the planes sit 10-16 D from the
    # inlet, in the developing region) and its mesh is coarse; the single-phase
    # validation against 10 % on the paper mesh is the verification issue's.
    assert measured == pytest.approx(expected, rel=0.20)


def test_profiles_directions(particles, water):
    for _, summary, prof in (particles, water):
        u, k = prof["Uz_fluid_m_s"], prof["u_rms_m_s"]
        assert np.all(np.isfinite(u)) and np.all(np.isfinite(k))
        # Turbulent pipe flow: fastest in the core, slowest in the wall ring;
        # fluctuations strongest near the wall.
        assert u[0] > u[-1] and u.max() < 1.3 * summary["inputs"]["uf_m_s"]
        assert k[-1] > k[0] > 0
    _, summary, prof = particles
    assert np.all(prof["alpha_p"] >= 0) and np.all(prof["alpha_p"] < 0.1)
    # Particles reach the profile plane and move up.  (Their slip is not
    # asserted: injected at U_f, 0.5 m is within their relaxation length.)
    assert np.isfinite(prof["Uz_particle_m_s"]).sum() >= 3
    assert np.nanmin(prof["Uz_particle_m_s"]) > 0
    assert math.isfinite(summary["mean_slip_velocity_m_s"])


def test_lift_map_reads_the_water_profile(water):
    """The lift map's profile (pycase.liftmap.water_profile: the profile
    plane's faces pooled over the window, binned and fitted by a smoothing
    spline even in r) against ring means made the way profiles.csv makes
    them (the faces clipped per ring, post.results.section_ring_means) and
    averaged over the window's times: the fit, area-averaged over each ring,
    gives the same U_z within 1 % (3 % in the wall ring, whose steep gradient
    the bins round).  k within 20 %: this water is still developing (its k
    rises five-fold across the 0.45-0.63 ring between faces 0.1 R apart,
    where the faces' piecewise-constant values and a smooth fit differ by
    15 %); on the developed quick water run the two agree within 3 %.  U
    falls and k rises towards the wall; the frictional gradient is the run's."""
    out, summary, prof = water
    cfg = read_config(out)
    edges = equal_area_edges(len(prof["r_over_R"]))
    samples = [s for t, s in plane_samples(out).items()
               if cfg.timing.average_start - 1e-9 <= t <= cfg.timing.average_end + 1e-9]
    rings = [section_ring_means(s, cfg.mesh.diameter / 2, edges) for s in samples]
    ring_u = np.mean([r["U.water"][:, 2] for r in rings], axis=0)
    ring_k = np.mean([r["k.water"] for r in rings], axis=0)
    assert ring_u == pytest.approx(prof["Uz_fluid_m_s"], rel=1e-6)  # the same rings as profiles.csv
    fine = np.linspace(0, 1, 801)
    profile = liftmap.water_profile(out, radii=fine)
    for i, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        ring = (fine >= lo) & (fine <= hi)
        weights = fine[ring] + 1e-12  # area: r dr
        assert np.average(profile.uz[ring], weights=weights) == pytest.approx(
            ring_u[i], rel=0.03 if i == len(edges) - 2 else 0.01)
        assert np.average(profile.k[ring], weights=weights) == pytest.approx(ring_k[i], rel=0.2)
    assert np.all(profile.duz_dr[1:] < 0) and profile.k[-1] > profile.k[0]
    assert profile.frictional_gradient == pytest.approx(summary["momentum_balance"]["frictional_gradient_Pa_m"])


def test_rerun_resumes_without_recomputing(water, capsys):
    # The same command on a finished run directory resumes it from its latest
    # time (here the end time): nothing is recomputed, results are rewritten the same.
    out, summary, _ = water
    log = out / "log.denseParticleFoamLoth"
    steps_before = log.read_text().count("\nTime = ")
    argv = ["run", "--preset", "smoke", "--quiet", "--out", str(out), "--cv", "0", "--end-time", "0.1"]
    assert cli.main(argv) == 0
    assert "resuming" in capsys.readouterr().out
    assert log.read_text().count("\nTime = ") == steps_before
    again = json.loads((out / "results" / "summary.json").read_text())
    assert again["dp_Pa"] == summary["dp_Pa"] and again["particles"] == summary["particles"]
    # A different case in the same directory is refused before anything runs.
    assert cli.main(argv[:-4] + ["--cv", "1", "--end-time", "0.1"]) == 2


def test_a_finished_run_continues_to_a_later_end_time(water, tmp_path, capsys):
    """run-case run --resume DIR --end-time T on a finished run (a copy of the
    0.1 s water run): the solver goes on from 0.1 s to 0.15 s, 250 steps of
    2e-4 s and no more (the solver reads the new endTime), and the results
    are of the window of the old length ending at 0.15 s.  Without --quiet
    and with its output not a terminal (captured here, as in a batch job's
    log) the run's progress is status lines on standard error."""
    source, summary, _ = water
    out = tmp_path / "run"
    shutil.copytree(source, out)
    log = out / "log.denseParticleFoamLoth"
    steps_before = log.read_text().count("\nTime = ")
    assert cli.main(["run", "--resume", str(out), "--end-time", "0.15"]) == 0
    status = [line for line in capsys.readouterr().err.splitlines() if " / 0.15 s, " in line]
    # The first step's time comes before its cloud's count in the log
    assert status and status[0].startswith(f"run-case: {out}: t = 0.1002 / 0.15 s, particles not yet counted")
    assert log.read_text().count("\nTime = ") - steps_before == 250
    assert timedirs.latest_time(out) == pytest.approx(0.15)
    again = json.loads((out / "results" / "summary.json").read_text())
    assert again["simulated_time_s"] == pytest.approx(0.15)
    assert again["averaging_window_s"] == pytest.approx([0.05, 0.15])
    assert json.loads((out / "results-to-0.1s" / "summary.json").read_text())["dp_Pa"] == summary["dp_Pa"]
    # Water alone at 4.5 m/s is steady by 0.05 s: the pressure drop of the later window is the same
    assert again["dp_Pa"] == pytest.approx(summary["dp_Pa"], rel=0.02)


def test_unstable_run_is_stopped_with_a_diagnosis(tmp_path, capsys, built):
    """A CFD step 125 x too large (2.5e-2 s instead of 2e-4 s): the divergence
    watch stops the run with the time, the quantity and the likely cause —
    an error exit, not a hang or a traceback — and no blown-up time is left.
    (1e-2 s, 50 x, used to blow up; since the inlet lets the injected volume
    in and the step has three pressure correctors it runs to the end:
    I_total 1.523.  2.5e-2 s stops at 0.075 s, continuity error 0.0174.)"""
    config = tmp_path / "unstable.toml"
    config.write_text('preset = "smoke"\n[timing]\ndt_cfd = 0.025\n')
    out = tmp_path / "run"
    assert cli.main(["run", "--config", str(config), "--out", str(out), "--quiet"]) == 1
    err = capsys.readouterr().err
    assert "run-case: error:" in err and "Traceback" not in err
    assert "at t = " in err and "likely causes" in err and "CFD step 0.025 s" in err
    assert "stopped by the divergence watch" in (out / "log.denseParticleFoamLoth").read_text()
    assert timedirs.latest_time(out) < 0.2
    assert not (out / locks.LOCK_NAME).exists()


def test_window_results_of_a_finished_run(particles, tmp_path):
    """The time study's re-averaging: over the run's own window it gives the
    run's own profiles and I; over a shorter one, other numbers of the same run."""
    from pycase.post.results import window_results
    out, summary, prof = particles
    cfg = read_config(out)
    again = read_run(window_results(out, cfg, tmp_path / "same"))
    assert again[0]["pressure"]["I_total"] == pytest.approx(summary["pressure"]["I_total"], rel=1e-12)
    for name in prof:
        np.testing.assert_allclose(again[1][name], prof[name], rtol=1e-7, equal_nan=True)
    cfg.timing.average_start = 0.15
    shorter = read_run(window_results(out, cfg.validate(), tmp_path / "shorter"))
    assert shorter[0]["averaging_window_s"] == [0.15, 0.2]
    assert shorter[0]["pressure"]["n_samples"] < summary["pressure"]["n_samples"]


def test_post_again_gives_the_same_results_and_keeps_the_run_timings(particles):
    """`run-case post` on a finished run: the same numbers, and the runner's
    mesh and solver wall times stay in summary.json (a re-post dropped them)."""
    out, summary, prof = particles
    assert cli.main(["post", str(out)]) == 0
    again, again_prof = read_run(out)
    assert again["wall_time_s"] == summary["wall_time_s"] and again["wall_time_s"]["solver_s"] > 0
    assert again["pressure"]["I_total"] == summary["pressure"]["I_total"]
    for name in prof:
        np.testing.assert_array_equal(again_prof[name], prof[name])
