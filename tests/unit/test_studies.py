"""The Table 2 matrix and the lift study as sets of runs: which runs, how an
interrupted study resumes, what it writes.  The solver is replaced by a fake
that writes what a finished run leaves (so these run in a second); the real
runs are the smoke tests'."""
import csv
import json
import math
from pathlib import Path

import pytest
from foamlib import FoamFile

import pycase.run
from pycase import casegen, cli, runner, studies, verdicts
from pycase.config import TABLE2, make_config
from pycase.run import same_case


def test_table2_is_seven_runs_for_nine_rows():
    plan = studies.table2_plan("smoke")
    assert len(plan) == 7
    rows = sorted(row for run in plan for row in run.rows)
    assert rows == list(range(1, 10))
    shared = next(run for run in plan if 2 in run.rows)
    assert shared.rows == (2, 6, 9) and shared.name == "row2"
    for run in plan:
        assert (run.cfg.cv, run.cfg.uf, run.cfg.dp) == TABLE2[run.rows[0]]
        assert run.cfg.preset == "smoke"


def test_study_timing_overrides_every_run():
    for plan in (studies.table2_plan("quick", end_time=2.0, window=0.5),
                 studies.lift_plan("quick", end_time=2.0, window=0.5),
                 studies.mesh_plan("quick", end_time=2.0, window=0.5)):
        assert {(r.cfg.timing.average_start, r.cfg.timing.average_end, r.cfg.timing.end_time)
                for r in plan} == {(1.5, 2.0, 2.0)}


def test_study_dem_loop_reaches_every_run():
    """--dem-loop of table2, lift-study and modulation-study (its water runs
    and its --rows runs too): OpenFOAM's when asked, on the preset's
    processes; the flat loop (the default) when not."""
    for plan in (studies.table2_plan("quick", dem_loop="openfoam"),
                 studies.lift_plan("quick", dem_loop="openfoam", table2_row=2),
                 studies.modulation_plan("quick", rows=[1, 2], dem_loop="openfoam")):
        assert {(r.cfg.dem_loop, r.cfg.n_procs) for r in plan} == {("openfoam", 2)}
    assert {r.cfg.dem_loop for r in studies.modulation_plan("quick", rows=[1])} == {"flat"}


def test_lift_plan():
    """Lift off, Saffman-Mei + Magnus, and Loth with each slip reading (the
    issue: "Loth runs with both slip readings"); the validation bead unless
    the case is given."""
    plan = studies.lift_plan("smoke")
    *beads, water = plan
    assert [(run.name, run.cfg.lift, run.cfg.lift_slip) for run in beads] == [
        ("lift-none", "none", "instantaneous"), ("lift-saffman-magnus", "saffman-magnus", "instantaneous"),
        ("lift-loth", "loth", "instantaneous"), ("lift-loth-mean-slip", "loth", "mean")]
    assert all(run.cfg.dp == pytest.approx(2.32e-3) for run in plan)
    assert {run.cfg.loth_spin for run in plan} == {"absolute"}
    # water alone at the case's U_f and timing, which u_RMS is set against
    assert (water.name, water.cfg.cv, water.cfg.uf, water.cfg.timing) == ("water", 0.0, 4.5, beads[0].cfg.timing)
    row2 = studies.lift_plan("smoke", table2_row=2, end_time=0.3)
    assert {(run.cfg.cv, run.cfg.uf, run.cfg.dp) for run in row2[:-1]} == {TABLE2[2]}
    # the same water run as the modulation study's of that row: one run serves both
    assert row2[-1].cfg == studies.modulation_plan("smoke", rows=[2], end_time=0.3)[-1].cfg


def test_modulation_plan_over_rows_shares_one_water_run():
    plan = studies.modulation_plan("smoke", rows=[1, 2, 3])
    names = [run.name for run in plan]
    assert names == [f"row{row}-{name}" for row in (1, 2, 3)
                     for name in ("modulation-off", "modulation-on", "modulation-on-mean-slip")] + ["water"]
    by_name = {run.name: run.cfg for run in plan}
    assert [(by_name[f"row3-{n}"].turbulence_modulation, by_name[f"row3-{n}"].modulation_slip)
            for n in ("modulation-off", "modulation-on", "modulation-on-mean-slip")] == \
        [(False, "instantaneous"), (True, "instantaneous"), (True, "mean")]
    assert (by_name["water"].cv, by_name["water"].uf) == (0.0, 4.5)  # rows 1-3 share U_f 4.5 m/s
    assert by_name["water"].timing == by_name["row1-modulation-on"].timing
    speeds = studies.modulation_plan("smoke", rows=[4, 5])
    assert [run.name for run in speeds if run.name.startswith("water")] == ["water-uf1.5", "water-uf3"]


class FakeSolver:
    """Stands in for runner.run_case and post_process: a run 'reaches' its end
    time (a time folder) and gets results; runs named in `fail` raise."""

    def __init__(self, fail=()):
        self.fail, self.calls = set(fail), []

    def run_case(self, run_dir, quiet=False, log=None):
        run_dir = Path(run_dir)
        self.calls.append(run_dir.name)
        if run_dir.name in self.fail:
            (run_dir / "0.05").mkdir(exist_ok=True)  # got some way, then died
            raise runner.RunError(f"{run_dir.name}: solver diverged (fake)")
        cfg = casegen.read_config(run_dir)
        (run_dir / f"{cfg.timing.end_time:g}").mkdir(exist_ok=True)
        return {"mesh_s": 0.0, "solver_s": 1.0}

    def post_process(self, run_dir, timings=None):
        run_dir = Path(run_dir)
        cfg = casegen.read_config(run_dir)
        i = 1.0 + 10 * cfg.cv + 0.01 * cfg.uf**2
        summary = {"pressure": {"dp_Pa": i * 4896.0, "dp_Pa_stderr": 10.0, "I_total": i, "I_total_stderr": 0.01,
                                "I_excess": i - 1, "I_excess_stderr": 0.01},
                   "collisions": {"pp_window_per_s": 100.0, "pp_window_per_s_stderr": 5.0,
                                  "pw_window_per_s": 50.0, "pw_window_per_s_stderr": 3.0},
                   "inputs": {"cv": cfg.cv, "uf_m_s": cfg.uf, "dp_m": cfg.dp, "preset": cfg.preset,
                              "n_procs": cfg.n_procs},
                   "averaging_window_s": [cfg.timing.average_start, cfg.timing.average_end],
                   "particles": {"injected": 600, "in_pipe": 500}, "simulated_time_s": cfg.timing.end_time,
                   "in_situ_solids_fraction_profile_plane": cfg.cv, "mean_slip_velocity_m_s": 0.2,
                   # the paper's F_p pushes the beads up: less slip, and (in this fake) more friction
                   "momentum_balance": {"frictional_gradient_Pa_m": 5000.0 + 100 * (cfg.pressure_gradient == "full"),
                                        "frictional_gradient_Pa_m_stderr": 12.0},
                   "tau_w_Pa": 40.0, "tau_w_Pa_stderr": 0.25, "momentum_residual_fraction": 1e-4,
                   # the solver's CPU time: in this fake each cheaper fluid setting saves a fixed part
                   "wall_time_s": dict(timings or {}, solver_execution_time_s=100.0
                                       - 20 * (not cfg.fluid_solver.momentum_predictor)
                                       - 10 * (cfg.fluid_solver.p_final_rel_tol > 0)
                                       - 5 * (cfg.fluid_solver.p_rel_tol > 0.01),
                                       solver_clock_time_s=3600.0),
                   # the pressure's work: in this fake the lean final solve saves 3 V-cycles a step
                   "fluid_cost": {"p_iterations_per_step": 17.0 - 3 * (cfg.fluid_solver.p_final_rel_tol > 0)}}
        if cfg.pressure_gradient == "full":
            summary["mean_slip_velocity_m_s"] = 0.15
        results = run_dir / "results"
        results.mkdir(exist_ok=True)
        (results / "summary.json").write_text(json.dumps(summary))
        names = ["alpha_p", "Uz_fluid_m_s", "u_rms_m_s", "Uz_particle_m_s"]
        with open(results / "profiles.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["r_over_R"] + [c for n in names for c in (n, f"{n}_stderr")])
            for r in (0.3, 0.6, 0.9):
                w.writerow([r] + [v for n in names for v in (cfg.cv * (1 - r * r), 0.001)])
        with open(results / "collisions.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t_start_s", "t_end_s", "pp_window", "pw_window", "pp_all", "pw_all"])
            w.writerow([0, 0.05, 3, 1, 10, 4])
        return summary


@pytest.fixture
def fake(monkeypatch):
    def install(fail=()):
        solver = FakeSolver(fail)
        monkeypatch.setattr(studies.runner, "run_case", solver.run_case)
        monkeypatch.setattr(pycase.run, "post_process", solver.post_process)
        monkeypatch.setattr(pycase.run.foamenv, "check_built", lambda: None)
        return solver
    return install


def read_summary(folder):
    with open(folder / "summary.csv") as f:
        return list(csv.DictReader(f))


def test_figures_of_a_published_matrix_and_lift_study_are_drawn_again(tmp_path, fake, capsys):
    """run-case figures: a published study's figures from its committed
    files (study.json, each run's case.json and results), the same figures
    the study drew; a folder without study.json is refused."""
    fake()
    for argv, name in ((["table2", "--preset", "smoke", "--rows", "1,2,3"], "table2"),
                       (["lift-study", "--preset", "smoke"], "lift")):
        out, published = tmp_path / name, tmp_path / f"{name}-published"
        assert cli.main([*argv, "--out", str(out)]) == 0
        drawn = sorted(p.name for p in (out / "figures").glob("*.png"))
        assert drawn and cli.main(["publish", str(out), str(published)]) == 0
        for png in (published / "figures").glob("*.png"):
            png.unlink()
        assert cli.main(["figures", str(published)]) == 0
        assert sorted(p.name for p in (published / "figures").glob("*.png")) == drawn
    capsys.readouterr()
    assert cli.main(["figures", str(tmp_path)]) == 2
    assert "no study.json" in capsys.readouterr().err


def test_a_matrix_published_one_run_at_a_time_keeps_what_was_published(tmp_path, fake, capsys):
    """run-case publish into a folder that holds the study published before,
    from a new study folder (a machine that did not keep runs/): the runs
    published before and not in the new folder are kept, with their summary
    lines and in the figures and verdicts; another study or preset, or a
    run of another case under the same name, is refused before anything is
    written."""
    fake()
    first, second, published = tmp_path / "first", tmp_path / "second", tmp_path / "published"
    assert cli.main(["table2", "--preset", "smoke", "--rows", "1,2", "--out", str(first)]) == 0
    assert cli.main(["publish", str(first), str(published)]) == 0
    rows_before = {line["row"]: line for line in read_summary(published)}
    for png in (published / "figures").glob("table2-uf-*.png"):
        png.unlink()  # the U_f group (row 2's run only, so far) is drawn again from the published run
    assert cli.main(["table2", "--preset", "smoke", "--rows", "3", "--out", str(second)]) == 0
    assert {line["row"]: line["status"] for line in read_summary(second)}["1"] == "not run"
    assert cli.main(["publish", str(second), str(published)]) == 0
    lines = read_summary(published)
    assert [line["row"] for line in lines] == [str(row) for row in range(1, 10)]  # the rows in order
    status = {line["row"]: line["status"] for line in lines}
    assert status == {"1": "done", "2": "done", "3": "done", "4": "not run", "5": "not run", "6": "done",
                      "7": "not run", "8": "not run", "9": "done"}
    for row in ("1", "2", "6", "9"):  # as published before, every column
        assert next(line for line in lines if line["row"] == row) == rows_before[row]
    # the fake's I = 1 + 10 C_v + 0.01 U_f^2: row 3's C_v 5 % at 4.5 m/s gives 1 + 0.5 + 0.2025
    assert float(next(line for line in lines if line["row"] == "3")["I_total"]) == pytest.approx(1.7025)
    assert all((published / name / "results" / "summary.json").exists() for name in ("row1", "row2", "row3"))
    assert json.loads((published / "study.json").read_text())["options"]["rows"] == "1,2,3"  # the kept too
    text = (published / "report.md").read_text()
    assert "C_v 1 → 2.5 → 5 %: I rises" in text  # the C_v group judged: all three runs are published
    assert not list((second / "figures").glob("table2-uf-*.png"))  # the new folder has no U_f run
    assert sorted(p.name for p in (published / "figures").glob("table2-uf-*.png")) == \
        ["table2-uf-I.png", "table2-uf-collisions.png", "table2-uf-profiles.png"]
    # refused, with nothing written: another study, another preset, another case under the same name
    summary_before = (published / "summary.csv").read_text()
    capsys.readouterr()
    lift = tmp_path / "lift"
    assert cli.main(["lift-study", "--preset", "smoke", "--out", str(lift)]) == 0
    assert cli.main(["publish", str(lift), str(published)]) == 2
    assert "holds the table2 study of preset smoke" in capsys.readouterr().err
    other = tmp_path / "other"
    assert cli.main(["table2", "--preset", "smoke", "--rows", "4", "--end-time", "0.2", "--window", "0.1",
                     "--out", str(other)]) == 0
    (other / "row1").mkdir()
    (other / "row1" / "case.json").write_text((other / "row4" / "case.json").read_text())
    assert cli.main(["publish", str(other), str(published)]) == 2
    assert "is another case than" in capsys.readouterr().err
    assert (published / "summary.csv").read_text() == summary_before
    assert not (published / "row4").exists()
    # a summary.csv that another version wrote (a column fewer) cannot keep its lines
    (published / "summary.csv").write_text(summary_before.replace(",solver_cpu_s", "", 1))
    assert cli.main(["publish", str(second), str(published)]) == 2
    assert "has other columns" in capsys.readouterr().err


def test_interrupted_matrix_resumes_without_redoing_finished_runs(tmp_path, fake):
    folder = tmp_path / "table2"
    first = fake(fail={"row5"})
    results, _ = studies.table2("smoke", folder, log=lambda *_: None)
    assert sorted(first.calls) == sorted(run.name for run in studies.table2_plan("smoke"))
    status = {r.run.name: r.status for r in results}
    assert status.pop("row5") == "failed" and set(status.values()) == {"done"}
    lines = read_summary(folder)
    assert [int(line["row"]) for line in lines] == list(range(1, 10))  # row 2's run reported 3 times
    assert {line["status"] for line in lines if line["row"] == "5"} == {"failed"}
    assert "diverged" in next(line["reason"] for line in lines if line["row"] == "5")
    assert [line["I_total"] for line in lines if line["row"] in ("2", "6", "9")] == \
        [lines[1]["I_total"]] * 3

    second = fake()
    results, paths = studies.table2("smoke", folder, log=lambda *_: None)
    assert second.calls == ["row5"]  # the finished six are skipped, the failed one resumes
    assert {r.status for r in results if r.run.name != "row5"} == {"skipped"}
    assert next(r for r in results if r.run.name == "row5").status == "done"
    assert {line["status"] for line in read_summary(folder)} == {"done", "skipped"}
    pngs = [p for p in paths if p.suffix == ".png"]
    assert len(pngs) == 9  # 3 groups x (profiles, collisions, I against the parameter)
    for png in pngs:
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_rows_run_part_of_the_matrix_and_the_summary_keeps_the_rest(tmp_path, fake, monkeypatch):
    """--rows 4,5,6 runs the U_f group (row 6 is row 2's run); a later call
    with other rows adds to the same folder, and the summary lists every row."""
    solver = fake()
    monkeypatch.chdir(tmp_path)
    assert cli.main(["table2", "--preset", "smoke", "--rows", "4,5,6"]) == 0  # the runs asked for finished
    assert sorted(solver.calls) == ["row2", "row4", "row5"]
    folder = tmp_path / "runs" / "table2-smoke"
    status = {int(line["row"]): line["status"] for line in read_summary(folder)}
    assert status == {1: "not run", 2: "done", 3: "not run", 4: "done", 5: "done", 6: "done", 7: "not run",
                      8: "not run", 9: "done"}
    solver.calls.clear()
    assert cli.main(["table2", "--preset", "smoke", "--rows", "1,3"]) == 0
    assert sorted(solver.calls) == ["row1", "row3"]
    status = {int(line["row"]): line["status"] for line in read_summary(folder)}
    assert [row for row, word in status.items() if word == "not run"] == [7, 8]
    assert {status[row] for row in (2, 4, 5)} == {"skipped"}  # finished before, still in the summary
    solver.calls.clear()  # resuming the folder with yet other rows is no conflict: they choose runs in it
    assert cli.main(["table2", "--resume", str(folder), "--rows", "7"]) == 0
    assert solver.calls == ["row7"]
    # study.json names every row asked for in the folder, not the last call's
    assert json.loads((folder / "study.json").read_text())["options"]["rows"] == "1,3,4,5,6,7"
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "| C_v 1 → 2.5 → 5 %: I rises |" in text and "| d 1 → 1.5 → 2 mm: trends | no results: row8 not run |" in text
    for bad in ("0", "4,x"):
        assert cli.main(["table2", "--preset", "smoke", "--rows", bad]) == 2


def test_a_stop_request_starts_no_further_run(tmp_path, fake, monkeypatch):
    """Ctrl-C during a study: the runs after the interrupted one are not
    generated or started (measured before this was checked: the two runs
    after it were meshed and decomposed, then failed), and stay resumable."""
    solver = fake()
    original = solver.run_case

    def stopped_in_row3(run_dir, quiet=False, log=None):
        if Path(run_dir).name == "row3":
            runner.STOP.set()
            raise runner.Interrupted(f"{run_dir}: stopped on request (fake)")
        return original(run_dir, quiet, log)

    monkeypatch.setattr(runner, "run_case", stopped_in_row3)
    folder = tmp_path / "table2"
    try:
        results, _ = studies.table2("smoke", folder, log=lambda *_: None)
    finally:
        runner.STOP.clear()
    status = {r.run.name: r.status for r in results}
    assert status == {"row1": "done", "row2": "done", "row3": "interrupted", "row4": "interrupted",
                      "row5": "interrupted", "row7": "interrupted", "row8": "interrupted"}
    assert sorted(p.name for p in folder.iterdir() if p.name.startswith("row")) == ["row1", "row2", "row3"]
    assert solver.calls == ["row1", "row2"]
    # The report of the stopped study: groups with a run that has no results
    # are inconclusive (it used to fail on the interrupted run's missing results)
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "| C_v 1 → 2.5 → 5 %: trends | no results: row3 interrupted | inconclusive |" in text


def test_lift_study_cli(tmp_path, fake, capsys):
    fake()
    out = tmp_path / "lift"
    assert cli.main(["lift-study", "--preset", "smoke", "--out", str(out)]) == 0
    lines = read_summary(out)
    assert [(line["run"], line["lift"], line["lift_slip"]) for line in lines] == [  # sorted by run name
        ("lift-loth", "loth", "instantaneous"), ("lift-loth-mean-slip", "loth", "mean"),
        ("lift-none", "none", "instantaneous"), ("lift-saffman-magnus", "saffman-magnus", "instantaneous"),
        ("water", "", "")]
    assert float(lines[-1]["cv"]) == 0
    assert (out / "figures" / "lift-study-profiles.png").exists()
    assert "5 of 5 runs finished" in capsys.readouterr().out
    assert json.loads((out / "study.json").read_text())["study"] == "lift"
    # The fake's alpha_p = C_v (1 - r^2) on rings 0.3, 0.6, 0.9, +- 0.001, smoke's
    # C_v 0.5 %: centre/wall 0.00455/0.00095 = 4.79, error 4.79 hypot(1/4.55, 1/0.95)
    # = 5.2.  The centre ring is the peak, but only 0.00135 above the next ring
    # (0.0032), within its combined error 0.0014: the peak's radius spreads
    # over the draws, by less than the ring spacing 0.3
    line = lines[0]
    assert float(line["alpha_p_centre_to_wall"]) == pytest.approx(0.91 / 0.19, rel=1e-4)
    assert float(line["alpha_p_centre_to_wall_stderr"]) == pytest.approx(
        0.91 / 0.19 * math.hypot(1 / 4.55, 1 / 0.95), rel=1e-3)
    assert float(line["alpha_p_peak_r_over_R"]) == 0.3
    assert 0.05 < float(line["alpha_p_peak_r_over_R_stderr"]) < 0.3
    assert float(line["pw_over_pp"]) == pytest.approx(0.5)  # 50/100
    assert float(line["pw_over_pp_stderr"]) == pytest.approx(0.5 * math.hypot(3 / 50, 5 / 100), rel=1e-4)
    # water alone has no beads at the plane, as a real water run says: that does not
    # make the lift runs' comparisons inconclusive
    water = out / "water" / "results" / "summary.json"
    summary = json.loads(water.read_text())
    summary["profile_plane_particles"] = {"present_throughout_window": False, "first_sample_with_particles_s": None}
    water.write_text(json.dumps(summary))
    assert cli.main(["report", str(out)]) == 0
    text = (out / "report.md").read_text()
    assert "no particles at the profile plane" not in text
    # A centre peak is judged against the highest other ring (r/R 0.6: 0.0032), not the
    # wall ring: 0.00455 - 0.0032 = 0.00135 < 2 x 0.0014, inconclusive (against the wall
    # ring, 0.00095, it would be "shown", as a bead-free wall ring gives with no lift)
    # (values to the error's second digit: 0.00455 in binary is a hair below)
    assert "| Loth (instantaneous slip): solids fraction peaks at the centre (centre ring above every other " \
           "ring) | centre 0.0046 ± 0.0010, highest other ring (r/R 0.60) 0.0032 ± 0.0010 | inconclusive |" in text
    assert "| Loth (mean slip): solids fraction peaks at the centre" in text
    assert "| lift-loth-mean-slip | 4.8 ± 5.2 | 0.30 ± " in text
    assert "| u_RMS area mean (m/s) (against water) |" in text and "\n| water |" in text
    assert "| C_v (%) | U_f (m/s) | d (mm) |" in text and "| 0.5 | 4.5 | 2.32 |" in text
    # a run without results (interrupted) makes the comparison inconclusive
    # instead of failing the report on its missing files
    text = out.joinpath("summary.csv").read_text().replace("lift-none,skipped", "lift-none,interrupted")
    text = text.replace("lift-none,done", "lift-none,interrupted")
    out.joinpath("summary.csv").write_text(text)
    (out / "lift-none" / "results" / "summary.json").unlink()
    assert cli.main(["report", str(out)]) == 0
    assert "| lift comparison | no results: lift-none interrupted | inconclusive |" in (out / "report.md").read_text()


def test_study_bad_inputs_fail_before_anything_is_written(tmp_path, fake):
    fake()
    assert cli.main(["table2", "--preset", "huge", "--out", str(tmp_path / "a")]) == 2
    assert cli.main(["table2", "--preset", "smoke", "--jobs", "0", "--out", str(tmp_path / "b")]) == 2
    assert cli.main(["table2", "--preset", "smoke", "--resume", str(tmp_path / "c")]) == 2
    assert not list(tmp_path.iterdir())


def test_study_without_a_summary_resumes_from_its_run_folders(tmp_path, fake):
    """A study stopped hard before its summary (or a folder set up with runs
    linked in) still has its run folders: --resume continues it."""
    folder = tmp_path / "lift"
    fake(fail={"lift-loth"})
    studies.lift_study("smoke", folder, log=lambda *_: None)
    (folder / "summary.csv").unlink()
    second = fake()
    assert cli.main(["lift-study", "--preset", "smoke", "--resume", str(folder)]) == 0
    assert second.calls == ["lift-loth"]


def test_reports_round_each_value_to_its_error():
    """Two significant digits of the error, the value to the same place."""
    from pycase.verdicts import pm
    assert pm(33490.0, 909.0379530030635) == "33490 ± 910"
    assert pm(24150.0, 332.04) == "24150 ± 330"
    assert pm(1.5761, 0.0007) == "1.57610 ± 0.00070"
    assert pm(7836.695, 3.1418, " Pa") == "7836.7 ± 3.1 Pa"
    assert pm(0.5, 0.039) == "0.500 ± 0.039"
    assert pm(-42.04, 1.63, " %") == "-42.0 ± 1.6 %"
    assert pm(0.3, 0.0) == "0.3" and pm(float("nan"), 1.0) == "n/a"


def test_trend_verdicts_use_the_standard_errors():
    from pycase.verdicts import Quantity, trend
    q = lambda v, e=0.1: Quantity(v, e)  # noqa: E731
    assert trend([q(1.0), q(1.5), q(2.0)]) == "shown"            # each step 0.5 > 2 x 0.14
    assert trend([q(1.0), q(1.1), q(2.0)]) == "inconclusive"     # first step within the noise
    assert trend([q(1.0), q(0.5), q(2.0)]) == "contradicted"     # a significant step down
    assert trend([q(2.0), q(1.0)], rising=False) == "shown"


def test_means_over_the_rings_every_profile_has():
    import math

    from pycase.verdicts import common_area_means_q
    # Small beads reach the wall ring (2 m/s there), large ones cannot (NaN):
    # both means leave it out, (5 + 4)/2 = 4.5 and (4.8 + 4.2)/2 = 4.5, not 3.67
    small = {"U": [5.0, 4.0, 2.0], "U_stderr": [0.03, 0.04, 0.1]}
    large = {"U": [4.8, 4.2, math.nan], "U_stderr": [0.03, 0.04, math.nan]}
    a, b = common_area_means_q([small, large], "U")
    assert (a.value, b.value) == (pytest.approx(4.5), pytest.approx(4.5))
    assert a.error == pytest.approx(0.05 / 2)  # the two rings' errors in quadrature over 2


def test_a_statement_of_parts_is_shown_only_when_every_part_is():
    from pycase.verdicts import all_of
    assert all_of(["shown", "shown"]) == "shown"
    assert all_of(["shown", "inconclusive"]) == "inconclusive"
    assert all_of(["inconclusive", "contradicted", "shown"]) == "contradicted"


def test_report_of_matrix_and_run(tmp_path, fake):
    fake()
    folder = tmp_path / "t2"
    studies.table2("smoke", folder, log=lambda *_: None)
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "## The paper's conclusions" in text
    # the report says which collision count stands beside the paper's figures
    assert "whatever their speed: what the paper's collision figures count" in text
    # The fake's I = 1 + 10 C_v + 0.01 U_f^2 (+- 0.01): 1.3025, 1.4525, 1.7025 over C_v
    # (shown); its range over C_v (0.4) exceeds that over U_f (0.18): the paper's
    # "I changes more with U_f" is contradicted by these numbers
    assert "| C_v 1 → 2.5 → 5 %: I rises | 1.303 ± 0.010 → 1.453 ± 0.010 → 1.703 ± 0.010 | shown |" in text
    # The fake's pw is 50 +- 3 /s in every run (no trend), and its profiles are
    # all C_v (1 - r^2) +- 0.001: the centre ring's water velocity 0.91 C_v rises
    # with C_v (0.0091 -> 0.0228 -> 0.0455), so "falls in the core" is contradicted
    assert "| C_v 1 → 2.5 → 5 %: particle-wall collisions rise | 50.0 ± 3.0 /s → 50.0 ± 3.0 /s → 50.0 ± 3.0 /s " \
           "| inconclusive |" in text
    assert "| C_v 1 → 2.5 → 5 %: water axial velocity in the core falls (centre ring) | 0.0091 ± 0.0010 m/s → " \
           "0.0228 ± 0.0010 m/s → 0.0455 ± 0.0010 m/s | contradicted |" in text
    assert "| C_v 1 → 2.5 → 5 %: particle axial velocity in the core falls (centre ring) |" in text
    # alpha_p rises by 0.04 (1 - r^2) +- 0.0014 in each ring from 1 to 5 %: 0.0364 at r/R 0.3,
    # 0.0076 at 0.9 (the least clear); the mean of the three rings by 0.04 x 1.74/3 = 0.0232
    # +- 0.00082 (sqrt(3) 0.001/3 for each run), less than the centre's
    assert "| C_v 1 → 2.5 → 5 %: solids fraction rises everywhere (each ring, lowest C_v to highest) | 3 of 3 " \
           "rings rise; the least clear 0.0076 ± 0.0014 at r/R 0.90 | shown |" in text
    assert "| C_v 1 → 2.5 → 5 %: solids fraction rises most at the centre (centre ring's rise against the section " \
           "mean's) | centre ring 0.0364 ± 0.0014, section mean 0.02320 ± 0.00082 | shown |" in text
    # conclusion 3's "collisions rise": both kinds (the fake's are the same at every U_f)
    assert "| U_f 1.5 → 3 → 4.5 m/s: particle-wall collisions rise | 50.0 ± 3.0 /s → 50.0 ± 3.0 /s → 50.0 ± 3.0 /s " \
           "| inconclusive |" in text
    # conclusion 3's wall gradients, judged on the rings' outermost pair (r/R 0.75 here)
    assert "| U_f 1.5 → 3 → 4.5 m/s: water axial velocity's wall gradient rises (−dU_z/d(r/R) at r/R 0.75) |" in text
    # The paper's "wall ≪ particle-particle" in its two readings: pw 50 +- 3
    # below pp 100 +- 5 (shown), but pw/pp 0.5 +- 0.039 (0.5 hypot(3/50, 5/100))
    # is not under a tenth (contradicted); at 0.05 +- 0.01 it is (shown)
    assert "| C_v 1 → 2.5 → 5 %: wall collisions below particle-particle (largest case) | pw 50.0 ± 3.0 /s, " \
           "pp 100.0 ± 5.0 /s | shown |" in text
    assert "| C_v 1 → 2.5 → 5 %: wall collisions far below particle-particle, pw/pp under 0.1 (largest case) " \
           "| pw/pp 0.500 ± 0.039 | contradicted |" in text
    with open(folder / "summary.csv") as f:
        lines = list(csv.DictReader(f))
    for line in lines:
        if line["row"] == "3":
            line.update(pw_over_pp="0.05", pw_over_pp_stderr="0.01")
    studies.write_csv(folder / "summary.csv", list(lines[0]), lines)
    from pycase.studies.table2 import table2_checks
    far = [c for c in table2_checks(folder) if c[0].startswith("C_v 1 → 2.5 → 5 %: wall collisions far below")]
    assert far == [(far[0][0], "pw/pp 0.050 ± 0.010", "shown")]
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "| I changes more with U_f than with C_v (range of I over each group) | cv: 0.400 ± 0.014, " \
           "uf: 0.180 ± 0.014 | contradicted |" in text
    # The fake's profiles do not depend on d: the centre ring's water velocity
    # and the mean u_RMS range over 0 +- 0.0014 with d, over 0.0364 (0.04 x
    # 0.91) and 0.0232 (0.04 x 1.74/3) with C_v: "change little" shown
    assert "| the water's velocity changes little with d, less than with C_v (range of the centre ring's over each " \
           "group) | dp: 0.0000 ± 0.0014 m/s, cv: 0.0364 ± 0.0014 m/s | shown |" in text
    assert "| u_RMS changes little with d, less than with C_v (range of its area mean over each group) | " \
           "dp: 0.00000 ± 0.00082 m/s, cv: 0.02320 ± 0.00082 m/s | shown |" in text
    # its range over d is nil (no d in the fake's I): least, shown
    assert "| I changes least with d (range of I over each group) | dp: 0.000 ± 0.014, cv: 0.400 ± 0.014, " \
           "uf: 0.180 ± 0.014 | shown |" in text
    assert text.count("![") == 9
    # the cost: the fake's 3600 s of wall time and 100 s of CPU a run, over the
    # smoke preset's simulated time; the run of rows 2, 6 and 9 once
    cost = text[text.index("## Cost"):]
    end = make_config("smoke").timing.end_time
    assert f"| row1 | 1 | 3600 | 1.00 | {3600 / end:.0f} | 100 |" in cost
    assert cost.count("| row2 |") == 1 and cost.count("| row") == 7
    figures = folder / "row1" / "results" / "figures"
    figures.mkdir(parents=True, exist_ok=True)
    (figures / "profiles.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    assert cli.main(["report", str(folder / "row1")]) == 0
    run_report = (folder / "row1" / "results" / "report.md").read_text()
    # the fake's dp = 1.3025 x 4896 = 6377.0 +- 10 Pa, I = 1.3025 +- 0.01; its
    # figures beside the report, linked from where it lies
    assert "| static pressure drop Δp | 6377 ± 10 Pa |" in run_report
    assert "| I_total = Δp/(ρ g ΔL) (–) | 1.303 ± 0.010 |" in run_report
    assert "| particle-particle collisions in the window | 100.0 ± 5.0 1/s |" in run_report
    assert "| solver wall time, 1 process(es), all sittings | 3600 s (1.00 h) |" in run_report
    links = [line[line.index("(") + 1:-1] for line in run_report.splitlines() if line.startswith("![")]
    assert links and all(link.startswith("figures/") and (folder / "row1" / "results" / link).exists()
                         for link in links)
    assert cli.main(["report", str(tmp_path)]) == 2


def test_a_group_whose_particles_had_not_reached_the_plane_is_inconclusive(tmp_path, fake):
    """Quick's 0.6 s at U_f 1.5 m/s: no particle at the profile plane; its
    I is the water's, and the U_f trends would be judged on it."""
    fake()
    folder = tmp_path / "t2"
    studies.table2("smoke", folder, log=lambda *_: None)
    path = folder / "row4" / "results" / "summary.json"
    summary = json.loads(path.read_text())
    summary["profile_plane_particles"] = {"first_sample_with_particles_s": None, "window_counts": [0, 0, 0],
                                          "window_sample_times_s": [0.1, 0.15, 0.2],
                                          "present_throughout_window": False}
    path.write_text(json.dumps(summary))
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "| U_f 1.5 → 3 → 4.5 m/s: trends | no particles at the profile plane for the whole averaging window: " \
           "row 4 (none by the end) | inconclusive |" in text
    assert "| C_v 1 → 2.5 → 5 %: I rises | " in text  # the other groups are judged
    # U_f's group has no verdicts, so neither comparison of I's ranges has
    for what in ("more with U_f than with C_v", "least with d"):
        assert f"| I changes {what} (range of I over each group) | a group has runs missing" in text


def test_the_u_f_groups_peak_and_wall_turbulence_by_hand(tmp_path, fake):
    """The paper's "the peak grows and moves inward" and "u_RMS rises most
    near the wall" with U_f, on profiles written by hand into the fake's
    U_f group (rows 4, 5 and 6 = row2; rings at r/R 0.3, 0.6, 0.9), and a
    ring whose solids fraction falls with C_v."""
    from pycase.studies.table2 import table2_checks
    fake()
    folder = tmp_path / "t2"
    studies.table2("smoke", folder, log=lambda *_: None)
    # alpha_p peaks at r/R 0.9, 0.6, 0.3 with 0.04, 0.05, 0.06 (grows, moves
    # inward); u_RMS rises 0.18 m/s in the wall ring, 0.05 in the centre ring
    hand = {"row4": ([0.01, 0.02, 0.04], [0.10, 0.11, 0.12], 0.9),
            "row5": ([0.02, 0.05, 0.03], [0.12, 0.15, 0.20], 0.6),
            "row2": ([0.06, 0.04, 0.02], [0.15, 0.20, 0.30], 0.3)}

    def write_profiles(run, alpha, u_rms):
        with open(folder / run / "results" / "profiles.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["r_over_R", "alpha_p", "alpha_p_stderr", "Uz_fluid_m_s", "Uz_fluid_m_s_stderr",
                        "u_rms_m_s", "u_rms_m_s_stderr", "Uz_particle_m_s", "Uz_particle_m_s_stderr"])
            for r, a, u in zip((0.3, 0.6, 0.9), alpha, u_rms):
                w.writerow([r, a, 0.001, 1.0, 0.001, u, 0.001, 0.9, 0.001])

    for run, (alpha, u_rms, _) in hand.items():
        write_profiles(run, alpha, u_rms)
    with open(folder / "summary.csv") as f:
        lines = list(csv.DictReader(f))
    for line in lines:
        if line["run"] in hand:
            line.update(alpha_p_peak_r_over_R=str(hand[line["run"]][2]), alpha_p_peak_r_over_R_stderr="0.01")
    studies.write_csv(folder / "summary.csv", list(lines[0]), lines)
    checks = {c[0].removeprefix("U_f 1.5 → 3 → 4.5 m/s: "): c[1:] for c in table2_checks(folder)}
    assert checks["the solids' peak grows (the peak ring's α_p)"] == (
        "0.0400 ± 0.0010 (r/R 0.90) → 0.0500 ± 0.0010 (r/R 0.60) → 0.0600 ± 0.0010 (r/R 0.30)", "shown")
    assert checks["the solids' peak moves inward (its r/R)"] == (
        "0.900 ± 0.010 → 0.600 ± 0.010 → 0.300 ± 0.010", "shown")
    # 0.18 +- 0.0014 against 0.05 +- 0.0014 (each the hypot of two 0.001)
    assert checks["u_RMS rises most near the wall (wall ring's rise against the centre ring's)"] == (
        "wall ring 0.1800 ± 0.0014 m/s, centre ring 0.0500 ± 0.0014 m/s", "shown")
    # and the other way: the peak shrinking outward (row 4's and row 2's
    # exchanged), the centre's turbulence rising most (+0.20 m/s, the wall's +0.03)
    hand = {"row4": ([0.06, 0.04, 0.02], [0.10, 0.11, 0.12], 0.3),
            "row2": ([0.01, 0.02, 0.04], [0.30, 0.20, 0.15], 0.9)}
    for run, (alpha, u_rms, _) in hand.items():
        write_profiles(run, alpha, u_rms)
    for line in lines:
        if line["run"] in hand:
            line.update(alpha_p_peak_r_over_R=str(hand[line["run"]][2]))
    studies.write_csv(folder / "summary.csv", list(lines[0]), lines)
    # the C_v group's rows 1 and 3 (row 2 is the U_f group's 4.5 m/s run too):
    # the wall ring's alpha_p falls from 0.01 to 0.005, so not everywhere
    write_profiles("row1", [0.01, 0.01, 0.01], [0.1, 0.1, 0.1])
    write_profiles("row3", [0.05, 0.05, 0.005], [0.1, 0.1, 0.1])
    checks = {c[0].removeprefix("U_f 1.5 → 3 → 4.5 m/s: "): c[2] for c in table2_checks(folder)}
    assert checks["C_v 1 → 2.5 → 5 %: solids fraction rises everywhere (each ring, lowest C_v to highest)"] == \
        "contradicted"
    assert checks["the solids' peak grows (the peak ring's α_p)"] == "contradicted"
    assert checks["the solids' peak moves inward (its r/R)"] == "contradicted"
    assert checks["u_RMS rises most near the wall (wall ring's rise against the centre ring's)"] == "contradicted"
    # The d group (rows 7, 8 and 9 = row2): the rings' alpha_p coefficient of
    # variation 0 (even), 0.408 (0.01, 0.02, 0.03: std 0.00816 over 0.02) and
    # 0.535 (row 2's 0.01, 0.02, 0.04: 0.01247 over 0.02333), each +- about 0.03
    # from the rings' 0.001: less uniform with d, shown; the other way round, contradicted
    for rows, verdict in ((("row7", "row8"), "shown"), (("row8", "row7"), "contradicted")):
        write_profiles(rows[0], [0.02, 0.02, 0.02], [0.1, 0.1, 0.1])
        write_profiles(rows[1], [0.01, 0.02, 0.03], [0.1, 0.1, 0.1])
        if verdict == "contradicted":
            write_profiles("row2", [0.019, 0.02, 0.021], [0.1, 0.1, 0.1])  # 0.041: more even than row 8's
        found = {c[0]: c[1:] for c in table2_checks(folder)}
        evidence, result = found["d 1 → 1.5 → 2 mm: a less uniform distribution (the rings' α_p coefficient of "
                                 "variation rises)"]
        assert result == verdict, evidence


def test_wall_gradient_by_hand():
    """-dU/d(r/R) between the two outermost rings with values: 0.8 -> 0.5 m/s
    from r/R 0.6 to 0.9 is 1.0 +- hypot(0.01, 0.01)/0.3 = 0.047 m/s at r/R
    0.75; an empty wall ring (the particles') moves it to the rings within."""
    import numpy as np
    from pycase.verdicts import wall_gradient_q
    prof = {"r_over_R": np.array([0.3, 0.6, 0.9]), "Uz_fluid_m_s": np.array([1.0, 0.8, 0.5]),
            "Uz_fluid_m_s_stderr": np.full(3, 0.01), "Uz_particle_m_s": np.array([1.0, 0.7, np.nan]),
            "Uz_particle_m_s_stderr": np.array([0.01, 0.01, np.nan])}
    q, at = wall_gradient_q(prof, "Uz_fluid_m_s")
    assert (q.value, q.error, at) == (pytest.approx(1.0), pytest.approx(0.0471, rel=1e-3), pytest.approx(0.75))
    q, at = wall_gradient_q(prof, "Uz_particle_m_s")
    assert (q.value, at) == (pytest.approx(1.0), pytest.approx(0.45))
    # falling towards the centre instead: negative
    prof["Uz_fluid_m_s"] = np.array([0.5, 0.8, 1.0])
    assert wall_gradient_q(prof, "Uz_fluid_m_s")[0].value == pytest.approx(-2 / 3)


def test_plane_filling_hand_numbers():
    """The window's halves of the profile plane's bead count, each mean with
    the larger of its scatter's error and a Poisson count's (hand numbers)."""
    # Scatter beats Poisson: 10, 20 -> mean 15, std 7.071, error 7.071/sqrt 2 = 5;
    # Poisson sqrt(15/2) = 2.74.  Second half 30, 30: scatter 0, Poisson sqrt(30/2) = 3.873
    first, second = verdicts.plane_filling({"window_counts": [10, 20, 30, 30]})
    assert (first.value, first.error) == pytest.approx((15.0, 5.0))
    assert (second.value, second.error) == pytest.approx((30.0, math.sqrt(15.0)))
    # An odd count leaves the middle sample out; one sample tells nothing
    first, second = verdicts.plane_filling({"window_counts": [4, 100, 9]})
    assert (first.value, first.error, second.value, second.error) == pytest.approx((4, 2, 9, 3))
    assert verdicts.plane_filling({"window_counts": [7]}) is None
    assert verdicts.plane_filling({}) is None


def test_a_run_still_filling_at_the_plane_is_named_and_a_steady_one_is_not():
    """The paper row 1 run's published counts (2-4 s, 41 samples: 35.8 then
    34.6 beads) are steady; quick's C_v 5 % at 0.6 s (136 -> 172 beads in
    0.1 s, the pipe filling) rises by 36 against a combined Poisson error of
    hypot(sqrt 136, sqrt 172) = 17.6: 2.05 errors, below FILLING_SIGMAS (3),
    so two samples cannot call it; a rise of 100 -> 200 over ten samples a
    half can (100 against hypot(sqrt 10, sqrt 20) = 5.5)."""
    published = Path(__file__).parents[2] / "docs" / "results" / "paper" / "row1" / "results" / "summary.json"
    steady = json.loads(published.read_text())
    assert verdicts.still_filling({"row 1": steady}) is None
    few = {"profile_plane_particles": {"window_counts": [136, 150, 172]}}
    assert verdicts.still_filling({"quick C_v 5 %": few}) is None
    filling = {"profile_plane_particles": {"window_counts": [100] * 10 + [200] * 10,
                                           "present_throughout_window": True}}
    why = verdicts.still_filling({"row 1": steady, "row 4": filling})
    assert why.startswith("still filling at the profile plane during the averaging window")
    assert "row 4 (100.0 ± 3.2 beads in the window's first half, 200.0 ± 4.5 in its second)" in why
    assert "row 1" not in why
    # A falling count is not a filling pipe
    assert verdicts.still_filling({"row 4": {"profile_plane_particles": {"window_counts": [200] * 10 + [100] * 10}}}) \
        is None
    # Both reasons together, as the reports give them
    absent = {"profile_plane_particles": {"window_counts": [0, 0], "present_throughout_window": False,
                                          "first_sample_with_particles_s": None}}
    both = verdicts.window_problems({"row 4": filling, "row 5": absent})
    assert both.startswith("no particles at the profile plane for the whole averaging window: row 5 (none by the end); "
                           "still filling")
    assert verdicts.window_problems({"row 1": steady}) is None


def test_mesh_study_meshes_are_the_papers():
    # The paper's meshes: about 6e4, 9e4 and 1.1e5 cells
    from pycase.mesh import ogrid
    cells = [ogrid(run.cfg.mesh).n_cells for run in studies.mesh_plan("paper", table2_row=2)]
    assert cells == [65_280, 89_600, 112_640]
    assert all(run.cfg.table2_row == 2 for run in studies.mesh_plan("paper", table2_row=2))


def test_relative_differences_hand_numbers():
    import numpy as np
    ref = ({"pressure": {"I_total": 1.5, "I_total_stderr": 0.03, "I_excess": 0.5, "I_excess_stderr": 0.03}},
           {"alpha_p": np.array([0.02, 0.04]), "Uz_fluid_m_s": np.array([5.0, 4.0]),
            "Uz_particle_m_s": np.array([np.nan, 3.0]), "u_rms_m_s": np.array([0.2, 0.4])})
    run = ({"pressure": {"I_total": 1.53, "I_total_stderr": 0.04, "I_excess": 0.53, "I_excess_stderr": 0.04}},
           {"alpha_p": np.array([0.021, 0.038]), "Uz_fluid_m_s": np.array([5.1, 4.0]),
            "Uz_particle_m_s": np.array([2.0, 3.3]), "u_rms_m_s": np.array([0.2, 0.4])})
    ref[1]["alpha_p_stderr"], run[1]["alpha_p_stderr"] = np.array([0.001, 0.003]), np.array([0.001, 0.004])
    d = studies.relative_differences(run, ref)
    # signed, the run's less the reference's: the second ring fell by 0.002, the largest in size
    assert d["d_alpha_p"] == pytest.approx(-0.002 / 0.04)      # largest ring difference / largest value
    assert d["d_alpha_p_stderr"] == pytest.approx(0.005 / 0.04)  # hypot(0.003, 0.004) at that ring
    # Over both rings: (0.001 / hypot(0.001, 0.001))^2 + (0.002 / 0.005)^2 = 0.5 + 0.16;
    # chi-square with 2 degrees of freedom: p = exp(-0.66 / 2)
    assert d["p_alpha_p"] == pytest.approx(math.exp(-0.33))
    assert math.isnan(d["p_Uz_fluid_m_s"])  # no errors given: not judged this way
    # Area means (equal-area rings): 0.0295 against 0.03; errors sqrt(1e-6 + 16e-6)/2 and
    # sqrt(1e-6 + 9e-6)/2, combined 0.0025981
    assert d["d_alpha_p_mean"] == pytest.approx(-0.0005 / 0.03)
    assert d["d_alpha_p_mean_stderr"] == pytest.approx(0.0025981 / 0.03, rel=1e-4)
    assert d["d_Uz_fluid_m_s"] == pytest.approx(0.1 / 5.0)
    assert d["d_Uz_particle_m_s"] == pytest.approx(0.3 / 3.0)  # only rings with both values
    assert d["d_u_rms_m_s"] == 0
    assert d["d_I_total"] == pytest.approx(0.02) and d["d_I_excess"] == pytest.approx(0.06)
    assert d["d_I_total_stderr"] == pytest.approx(0.05 / 1.5)
    # No collision rates in either summary: not compared
    assert math.isnan(d["d_pp_window_per_s"]) and math.isnan(d["d_pw_window_per_s_stderr"])
    # Collision rates: pp 1100 +- 40 against 1000 +- 30 (10 % +- 5 %), pw 490 +- 15
    # against 500 +- 20 (a fall: -2 % +- 5 %)
    ref[0]["collisions"] = {"pp_window_per_s": 1000.0, "pp_window_per_s_stderr": 30.0,
                            "pw_window_per_s": 500.0, "pw_window_per_s_stderr": 20.0}
    run[0]["collisions"] = {"pp_window_per_s": 1100.0, "pp_window_per_s_stderr": 40.0,
                            "pw_window_per_s": 490.0, "pw_window_per_s_stderr": 15.0}
    d = studies.relative_differences(run, ref)
    assert d["d_pp_window_per_s"] == pytest.approx(0.1) and d["d_pp_window_per_s_stderr"] == pytest.approx(0.05)
    assert d["d_pw_window_per_s"] == pytest.approx(-0.02) and d["d_pw_window_per_s_stderr"] == pytest.approx(0.05)


def test_convergence_verdict_splits_resolved_differences_from_noise():
    # alpha_p 12 % +- 3 %: beyond 2 sigma (a mesh effect); I_total 4 % +- 3 %:
    # above the paper's 3 % but within 2 sigma (inconclusive); Uz 1 %: below 3 %;
    # u_rms is not judged (the paper's claim is on alpha_p, the velocities and I)
    diff = {"d_alpha_p": 0.12, "d_alpha_p_stderr": 0.03, "d_alpha_p_mean": 0.02, "d_alpha_p_mean_stderr": 0.04,
            "d_I_total": 0.04, "d_I_total_stderr": 0.03,
            "d_Uz_fluid_m_s": 0.01, "d_Uz_fluid_m_s_stderr": 0.001, "d_Uz_particle_m_s": float("nan"),
            "d_Uz_particle_m_s_stderr": float("nan"), "d_u_rms_m_s": 0.5, "d_u_rms_m_s_stderr": 0.01}
    assert studies.convergence_verdict(diff) == "differs: alpha_p 12.0% ± 3.0%; within noise: I_total 4.0% ± 3.0%"
    diff.update(d_alpha_p=0.029, d_I_total=0.0299)
    assert studies.convergence_verdict(diff) == "below 3 %"
    diff.update(d_I_total=0.07)  # 0.07 > 2 x 0.03: resolved
    assert studies.convergence_verdict(diff) == "differs: I_total 7.0% ± 3.0%"
    diff.update(d_alpha_p_mean=0.05)  # the area mean is judged too: 5 % within 2 x 4 %
    assert studies.convergence_verdict(diff) == "differs: I_total 7.0% ± 3.0%; within noise: alpha_p_mean 5.0% ± 4.0%"
    # How often particles collide is judged too (pw 10.6 % +- 2.9 %: beyond 2 sigma)
    diff.update(d_pw_window_per_s=0.106, d_pw_window_per_s_stderr=0.029)
    assert studies.convergence_verdict(diff) == ("differs: I_total 7.0% ± 3.0%, pw_window_per_s 10.6% ± 2.9%; "
                                                 "within noise: alpha_p_mean 5.0% ± 4.0%")
    # A fall is judged as a rise of the same size, and shown with its sign
    diff.update(d_pw_window_per_s=-0.106, d_I_total=-0.07)
    assert studies.convergence_verdict(diff) == ("differs: I_total -7.0% ± 3.0%, pw_window_per_s -10.6% ± 2.9%; "
                                                 "within noise: alpha_p_mean 5.0% ± 4.0%")
    diff.update(d_alpha_p=-0.029, d_I_total=-0.0299, d_alpha_p_mean=0.0, d_pw_window_per_s=-0.02)
    assert studies.convergence_verdict(diff) == "below 3 %"


def test_convergence_verdict_judges_a_profile_over_all_its_rings():
    # The largest ring difference is 4 of its errors, but over all rings noise
    # gives differences as large in 37 % of cases: within noise.  At p 1 %
    # (below the 4.55 % of a 2-sigma normal error) the profile differs.
    diff = {"d_alpha_p": 0.12, "d_alpha_p_stderr": 0.03, "p_alpha_p": 0.37, "d_alpha_p_mean": 0.0,
            "d_alpha_p_mean_stderr": 0.01, "d_I_total": 0.0, "d_I_total_stderr": 0.01, "d_Uz_fluid_m_s": 0.0,
            "d_Uz_fluid_m_s_stderr": 0.01, "d_Uz_particle_m_s": 0.0, "d_Uz_particle_m_s_stderr": 0.01}
    assert studies.P_SIGMAS == pytest.approx(0.0455, abs=1e-4)
    assert studies.convergence_verdict(diff) == "within noise: alpha_p 12.0% ± 3.0% (p 0.37)"
    diff.update(p_alpha_p=0.01)
    assert studies.convergence_verdict(diff) == "differs: alpha_p 12.0% ± 3.0% (p 0.01)"


def run_convergence_study(command: str, out, exit_code: int = 0) -> list[dict]:
    """A study command on smoke through the CLI; its convergence.csv lines."""
    assert cli.main([command, "--preset", "smoke", "--out", str(out)]) == exit_code
    with open(out / "convergence.csv") as f:
        return list(csv.DictReader(f))


def test_mesh_study_cli_and_report(tmp_path, fake, capsys):
    fake()
    out = tmp_path / "mesh"
    lines = run_convergence_study("mesh-study", out)
    assert [line["run"] for line in lines] == ["mesh-coarse", "mesh-medium", "mesh-fine"]
    assert [int(line["n_cells"]) for line in lines] == [11_424, 15_360, 19_008]
    # the reference row has no differences (not 0 +- the error of two runs)
    assert lines[-1]["d_I_total"] == "" and lines[-1]["d_alpha_p_stderr"] == ""
    assert lines[-1]["verdict"] == "reference" and lines[0]["verdict"] and lines[0]["d_I_total"]
    assert lines[0]["d_pw_window_per_s"] and lines[0]["d_pw_window_per_s_stderr"]
    for stem in ("profiles", "collisions", "I"):
        assert (out / "figures" / f"mesh-study-{stem}.png").exists()
    printed = capsys.readouterr().out.splitlines()
    assert [line for line in printed if line.startswith("run-case: mesh-fine (")][0].endswith("; reference")
    coarse = [line for line in printed if line.startswith("run-case: mesh-coarse (")][0]
    assert "from the reference: alpha_p " in coarse and "(area mean)" in coarse
    assert cli.main(["report", str(out)]) == 0
    text = (out / "report.md").read_text()
    assert "# Mesh study" in text and "mesh-study-I" in text
    fine = [row for row in text.splitlines() if row.startswith("| mesh-fine | done | 19008 |")][0]
    assert "%" not in fine and fine.endswith("|  | reference |")


def test_mesh_study_without_its_reference_says_so(tmp_path, fake, capsys):
    # The finest mesh failed: the others' I is still reported, with no
    # differences and a verdict that says why (not blank numbers)
    fake(fail=["mesh-fine"])
    out = tmp_path / "mesh"
    lines = run_convergence_study("mesh-study", out, exit_code=1)
    assert [line["status"] for line in lines] == ["done", "done", "failed"]
    assert float(lines[0]["I_total"]) > 0 and lines[0]["d_I_total"] == ""
    assert lines[0]["verdict"] == lines[1]["verdict"] == "no reference yet: mesh-fine has not finished"
    printed = capsys.readouterr().out
    assert "run-case: mesh-coarse (11424 cells, to 0.2 s, averaged over 0.1-0.2 s): I_total " in printed
    assert "no reference yet: mesh-fine has not finished" in printed and "from the reference" not in printed
    assert cli.main(["report", str(out)]) == 0  # blank differences, the reason in the verdict
    rows = {cells[0]: cells for row in (out / "report.md").read_text().splitlines() if row.startswith("| mesh-")
            for cells in [[c.strip() for c in row.strip("|").split("|")]] if len(cells) > 6}  # not the momentum table
    assert rows["mesh-coarse"][3] == "0.0002"  # the CFD step column
    assert rows["mesh-coarse"][6].startswith("1.") and rows["mesh-coarse"][7:16] == [""] * 9
    assert rows["mesh-coarse"][16] == "no reference yet: mesh-fine has not finished"
    assert rows["mesh-fine"][1] == "failed"


def test_time_study_windows_of_one_run(tmp_path, fake, monkeypatch):
    """One run to 1.5 x the end time, three windows of the preset's length."""
    solver = fake()
    windows = []

    def window_results(run_dir, cfg, dest):
        windows.append((cfg.timing.average_start, cfg.timing.average_end))
        (Path(dest) / "results").mkdir(parents=True)
        summary = solver.post_process(run_dir)
        summary["pressure"]["I_total"] += cfg.timing.average_end  # a different I per window
        summary["averaging_window_s"] = [cfg.timing.average_start, cfg.timing.average_end]
        (Path(dest) / "results" / "summary.json").write_text(json.dumps(summary))
        (Path(dest) / "results" / "profiles.csv").write_text((Path(run_dir) / "results" / "profiles.csv").read_text())
        return Path(dest)

    import pycase.post.results
    monkeypatch.setattr(pycase.post.results, "window_results", window_results)
    lines, paths = studies.time_study("smoke", tmp_path / "time", log=lambda *_: None)
    assert solver.calls == ["run"]
    assert windows == [pytest.approx((0.1, 0.2)), pytest.approx((0.15, 0.25)), pytest.approx((0.2, 0.3))]
    assert [line["run"] for line in lines] == ["window-0.2s", "window-0.25s", "window-0.3s"]
    # the first window's I is 0.1 below the reference window's: a negative difference, 0.1 / I_ref
    i_ref = float(lines[-1]["I_total"])
    assert float(lines[0]["d_I_total"]) == pytest.approx(-0.1 / i_ref, rel=1e-4)
    assert lines[-1]["d_I_total"] == "" and lines[-1]["verdict"] == "reference"
    assert (tmp_path / "time" / "figures" / "time-study-I.png").exists()

    # Another end time and window from the command line: windows of that length
    # ending at 1, 1.25 and 1.5 x it, in a folder named after them
    windows.clear()
    monkeypatch.chdir(tmp_path)
    assert cli.main(["time-study", "--preset", "smoke", "--end-time", "0.4", "--window", "0.2"]) == 0
    assert windows == [pytest.approx((0.2, 0.4)), pytest.approx((0.3, 0.5)), pytest.approx((0.4, 0.6))]
    assert (tmp_path / "runs" / "time-study-smoke-0.4s-w0.2s" / "convergence.csv").exists()


def test_same_case_ignores_what_does_not_change_results():

    a, b = make_config("smoke"), make_config("smoke")
    b.timing.keep_times = 7  # disk retention: a run written before or with another value resumes
    assert same_case(a, b)
    b.cv = 0.02
    assert not same_case(a, b)


def test_a_run_continues_to_a_later_end_time_and_keeps_its_old_results(tmp_path, fake, capsys):
    """run-case run --resume DIR --end-time T [--window S]: the run's case
    with a later end time (the solver's endTime and case.json both), the
    window ending there, the old end time's results kept aside.  A shorter
    end time than what is written, or another case, is refused before
    anything changes."""
    from foamlib import FoamFile

    from pycase import casegen
    fake()
    out = tmp_path / "run"
    assert cli.main(["run", "--preset", "smoke", "--quiet", "--out", str(out)]) == 0
    first = (out / "results" / "summary.json").read_text()
    before = (out / "case.json").read_text()
    for argv, word in ((["--end-time", "0.15"], "written times up to 0.2 s"),  # smoke's 0.2 s are written
                       (["--end-time", "0.3", "--cv", "2"], "--resume takes the case from the run directory"),
                       (["--window", "0.5"], "longer than the run")):
        assert cli.main(["run", "--resume", str(out), "--quiet", *argv]) == 2
        assert word in capsys.readouterr().err
        assert (out / "case.json").read_text() == before and not (out / "results-to-0.2s").exists()

    assert cli.main(["run", "--resume", str(out), "--quiet", "--end-time", "0.3", "--window", "0.15"]) == 0
    assert "to the new end time 0.3 s" in capsys.readouterr().out
    t = casegen.read_config(out).timing
    assert (t.end_time, t.average_start, t.average_end) == pytest.approx((0.3, 0.15, 0.3))
    assert FoamFile(out / "system" / "caseParameters")["endTime"] == pytest.approx(0.3)
    assert (out / "results-to-0.2s" / "summary.json").read_text() == first
    assert json.loads((out / "results" / "summary.json").read_text())["averaging_window_s"] == \
        pytest.approx([0.15, 0.3])
    [change] = json.loads((out / "case.json").read_text())["retimed"]
    assert change["from"] == {"end_time": 0.2, "average": [0.1, 0.2]} and change["to"]["end_time"] == 0.3
    # The retimed run is its new case exactly: resuming it warns of nothing,
    # and the same command again continues nothing further
    assert casegen.resume_warnings(out) == []
    assert cli.main(["run", "--resume", str(out), "--quiet", "--end-time", "0.3", "--window", "0.15"]) == 0
    assert not (out / "results-to-0.3s").exists()
    # Without --resume an existing directory holding the shorter case is refused, not retimed
    other = tmp_path / "other"
    assert cli.main(["run", "--preset", "smoke", "--quiet", "--out", str(other)]) == 0
    assert cli.main(["run", "--preset", "smoke", "--quiet", "--out", str(other), "--end-time", "0.3"]) == 2


def test_a_study_takes_its_run_continued_to_a_later_end_time(tmp_path, fake, capsys):
    """A study's run continued past the study's end time (run-case run --resume
    RUN --end-time S, as a run still filling at the profile plane is) is the
    study's run, finished, over its own window; the report says which window
    each run is averaged over.  Continued only part way, it is not finished,
    and the study resumes it to its continued end time, not back to its own."""
    from pycase.run import Run
    solver = fake()
    folder = tmp_path / "t2"
    assert cli.main(["table2", "--preset", "smoke", "--rows", "1,4", "--out", str(folder)]) == 0
    assert cli.main(["report", str(folder)]) == 0
    assert "Every run is averaged over 0.1–0.2 s of its 0.2 s." in (folder / "report.md").read_text()
    planned = next(run for run in studies.table2_plan("smoke") if run.name == "row4").cfg
    assert cli.main(["run", "--resume", str(folder / "row4"), "--quiet", "--end-time", "0.3", "--window", "0.1"]) == 0
    assert Run(folder / "row4", planned).finished
    solver.calls.clear()
    assert cli.main(["table2", "--resume", str(folder), "--rows", "4"]) == 0
    assert solver.calls == []  # nothing ran again
    lines = {line["row"]: line for line in read_summary(folder)}
    assert (lines["4"]["status"], lines["4"]["simulated_time_s"]) == ("skipped", "0.3")
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "The runs' averaging windows differ: row1 over 0.1–0.2 s of 0.2 s; row4 over 0.2–0.3 s of 0.3 s." in text
    # Another case in the directory is not the study's run, however long it ran
    other = make_config("smoke", table2_row=5)
    assert not Run(folder / "row4", other).finished
    # A continuation not yet finished is not the study's run either
    (folder / "row4" / "0.3").rmdir()
    assert not Run(folder / "row4", planned).finished
    capsys.readouterr()
    assert cli.main(["table2", "--resume", str(folder), "--rows", "4"]) == 0
    assert "row4: C_v 2.5 %, U_f 1.5 m/s, d 2 mm (resuming to its continued end time 0.3 s)" in capsys.readouterr().out
    assert solver.calls == ["row4"] and (folder / "row4" / "0.3").is_dir()
    assert casegen.read_config(folder / "row4").timing.end_time == pytest.approx(0.3)


def test_resume_warns_when_the_case_files_or_the_build_changed(tmp_path):
    """A resumed run keeps the dictionaries it was generated with: a template
    change since then (here fvSchemes edited) or another solver build is said."""
    from pycase import casegen

    run = casegen.generate(make_config("smoke"), tmp_path / "run")
    assert casegen.resume_warnings(run) == []
    (run / "constant" / "polyMesh").mkdir()  # what the run itself adds is not a change
    (run / "constant" / "polyMesh" / "owner").write_text("mesh\n")
    assert casegen.resume_warnings(run) == []
    with open(run / "system" / "fvSchemes", "a") as f:
        f.write("// edited after generation\n")
    record = json.loads((run / "case.json").read_text())
    record["build_id"] = "0123456789abcdef"
    (run / "case.json").write_text(json.dumps(record))
    files, build = casegen.resume_warnings(run)
    assert "system/fvSchemes" in files and "caseParameters" not in files
    assert "0123456789abcdef" in build


def _set_u_rms(run_dir, value):
    """Rewrite a fake run's u_RMS profile: value(old) on every ring."""
    path = run_dir / "results" / "profiles.csv"
    rows = list(csv.DictReader(open(path)))
    for row in rows:
        row["u_rms_m_s"] = str(value(float(row["u_rms_m_s"])))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def test_modulation_study_runs_each_reading_and_water_and_reports_the_differences(tmp_path, fake, monkeypatch):
    fake()
    monkeypatch.chdir(tmp_path)
    assert cli.main(["modulation-study", "--preset", "smoke", "--case", "3"]) == 0
    folder = tmp_path / "runs" / "modulation-study-smoke-row3"
    lines = read_summary(folder)
    assert [(line["run"], line["turbulence_modulation"], line["modulation_slip"], float(line["cv"]))
            for line in lines] == [("modulation-off", "off", "instantaneous", 0.05),
                                   ("modulation-on", "on", "instantaneous", 0.05),
                                   ("modulation-on-mean-slip", "on", "mean", 0.05),
                                   ("water", "", "", 0.0)]  # no particle for the models to act on
    assert casegen.read_config(folder / "modulation-off").turbulence_modulation is False
    assert casegen.read_config(folder / "modulation-on-mean-slip").modulation_slip == "mean"
    assert (folder / "figures" / "modulation-study-profiles.png").exists()
    # The fake gives the three particle runs the same results: u_RMS 0.05 (1 - r^2)
    # on rings 0.3, 0.6, 0.9, +- 0.001: area mean 0.029, error sqrt(3) 0.001 / 3
    # = 0.00058; the difference's error is 0.00082, 2.8 % of 0.029.  Water alone
    # is made 0.05 m/s on every ring: the particle runs are 42 % lower.  Then
    # u_RMS is made 0.01 m/s higher with the modulation (instantaneous slip).
    _set_u_rms(folder / "water", lambda old: 0.05)
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "# Turbulence modulation study" in text
    assert "| u_RMS (area mean), modulation-on against off | 0.02900 ± 0.00058 m/s against 0.02900 ± 0.00058 m/s " \
           "(+0.0 ± 2.8 %) | same within the noise |" in text
    assert "| u_RMS (area mean), modulation-off against water alone | 0.02900 ± 0.00058 m/s against " \
           "0.05000 ± 0.00058 m/s (-42.0 ± 1.6 %) | lower |" in text
    assert "| u_RMS (wall ring), modulation-on-mean-slip against water alone | 0.0095 ± 0.0010 m/s against " \
           "0.0500 ± 0.0010 m/s (-81.0 ± 2.8 %) | lower |" in text
    _set_u_rms(folder / "modulation-on", lambda old: old + 0.01)
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "| u_RMS (area mean), modulation-on against off | 0.03900 ± 0.00058 m/s against 0.02900 ± 0.00058 m/s " \
           "(+34.5 ± 2.8 %) | higher with modulation |" in text
    assert "| u_RMS (area mean), modulation-on-mean-slip against off | " in text
    assert "| I_total, modulation-on against off | " in text and "| particle-wall collisions, modulation-on " in text
    # Published (run-case publish): small files only, and the report written
    # from them is the study's own
    dest = tmp_path / "published" / folder.name
    assert cli.main(["publish", str(folder), str(dest)]) == 0
    files = sorted(p.relative_to(dest).as_posix() for p in dest.rglob("*") if p.is_file())
    assert "modulation-on/results/profiles.csv" in files and "study.json" in files
    assert all(p.endswith((".csv", ".json", ".md", ".png")) for p in files), files
    assert not any("/figures/" in p and not p.startswith("figures/") for p in files)  # no per-run figures
    assert (dest / "report.md").read_text() == text
    assert all((dest / line[line.index("(") + 1:-1]).exists() for line in text.splitlines() if line.startswith("!["))
    assert cli.main(["publish", str(tmp_path / "nothing"), str(tmp_path / "x")]) == 2
    # the shape table: the water run has no solids, the particle runs their
    # u_RMS against water in brackets
    assert "| modulation-on | 4.79 ± 0.52 | 0.3 | 0.500 ± 0.039 |" in text
    assert "| 0.03900 ± 0.00058 (-22.0 ± 1.6 %) |" in text
    assert "| water | " in text


def test_modulation_study_over_rows_judges_u_rms_against_c_v_for_each_reading(tmp_path, fake, monkeypatch):
    """The paper's conclusion 2 (u_RMS falls with C_v) per reading; the fake's
    u_RMS = C_v (1 - r^2) rises with C_v: contradicted, except where one
    reading's runs are made to fall."""
    solver = fake()
    monkeypatch.chdir(tmp_path)
    assert cli.main(["modulation-study", "--preset", "smoke", "--rows", "1,2,3"]) == 0
    assert len(solver.calls) == 10
    folder = tmp_path / "runs" / "modulation-study-smoke-rows1_2_3"
    record = json.loads((folder / "study.json").read_text())
    assert record["study"] == "modulation" and record["rows"] == [1, 2, 3]
    for row, cv in ((1, 0.01), (2, 0.025), (3, 0.05)):  # 0.1 - C_v: 0.09, 0.075, 0.05 on every ring
        _set_u_rms(folder / f"row{row}-modulation-on-mean-slip", lambda old, cv=cv: 0.1 - cv)
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "| u_RMS (area mean) falls with C_v, modulation-off (C_v 1 % → C_v 2.5 % → C_v 5 %) | " \
           "0.00580 ± 0.00058 → 0.01450 ± 0.00058 → 0.02900 ± 0.00058 m/s | contradicted |" in text
    assert "| u_RMS (area mean) falls with C_v, modulation-on-mean-slip (C_v 1 % → C_v 2.5 % → C_v 5 %) | " \
           "0.09000 ± 0.00058 → 0.07500 ± 0.00058 → 0.05000 ± 0.00058 m/s | shown |" in text
    assert "| row 2: u_RMS (area mean), modulation-on against off | " in text
    assert (folder / "figures" / "modulation-study-row3-profiles.png").exists()
    assert cli.main(["modulation-study", "--preset", "smoke", "--rows", "1,2", "--case", "3"]) == 2
    assert cli.main(["modulation-study", "--preset", "smoke", "--rows", "1,12"]) == 2


def test_loop_study_cli_and_report(tmp_path, fake, capsys):
    """run-case loop-study: the case with the flat DEM loop (round wall, then
    the facets) and with OpenFOAM's loop (the reference, last), all on the case's processes,
    each run's own case.json saying so, compared like the meshes of the
    mesh study, figures (no I-against-parameter figure: the loop is a
    choice, not a number) and a report."""
    fake()
    out = tmp_path / "loops"
    assert cli.main(["loop-study", "--preset", "smoke", "--np", "2", "--out", str(out)]) == 0
    with open(out / "convergence.csv") as f:
        lines = list(csv.DictReader(f))
    assert [line["run"] for line in lines] == ["dem-flat", "dem-flat-mesh", "dem-openfoam"]
    configs = [casegen.read_config(out / line["run"]) for line in lines]
    assert [(c.dem_loop, c.flat_wall, c.n_procs) for c in configs] == \
        [("flat", "cylinder", 2), ("flat", "mesh", 2), ("openfoam", "cylinder", 2)]
    parameters = FoamFile(out / "dem-flat-mesh" / "system" / "caseParameters")
    assert (parameters["demLoop"], parameters["flatWall"]) == ("flat", "mesh")
    assert all(c.cv == 0.005 and c.timing.dt_cfd == 2e-4 for c in configs)  # the preset's case, all
    assert lines[-1]["verdict"] == "reference" and lines[0]["verdict"] != "reference" and lines[0]["d_I_total"]
    for stem in ("profiles", "collisions"):
        assert (out / "figures" / f"loop-study-{stem}.png").exists()
    assert not (out / "figures" / "loop-study-I.png").exists()
    assert "run-case: dem-openfoam (" in capsys.readouterr().out
    assert cli.main(["report", str(out)]) == 0
    assert "# DEM-loop study" in (out / "report.md").read_text()


def test_pressure_gradient_study_cli_and_report(tmp_path, fake, capsys):
    """run-case pressure-gradient-study: the case with the paper's F_p and
    with OpenFOAM's carrier-acceleration form (the reference, last), both on
    the DEM loop asked for (flat: one process), compared like the meshes, and
    the report's momentum table with each run's frictional gradient, tau_w,
    residual and slip (the fake's numbers above)."""
    fake()
    out = tmp_path / "pg"
    assert cli.main(["pressure-gradient-study", "--preset", "smoke", "--case", "1", "--dem-loop", "flat",
                     "--out", str(out)]) == 0
    with open(out / "convergence.csv") as f:
        lines = list(csv.DictReader(f))
    assert [line["run"] for line in lines] == ["pg-full", "pg-carrier-acceleration"]
    configs = [casegen.read_config(out / line["run"]) for line in lines]
    assert [(c.pressure_gradient, c.dem_loop, c.n_procs, c.cv) for c in configs] == \
        [("full", "flat", 1, 0.01), ("carrier-acceleration", "flat", 1, 0.01)]  # Table 2 row 1
    assert lines[-1]["verdict"] == "reference" and lines[0]["verdict"] != "reference"
    assert [float(line["frictional_gradient_Pa_m"]) for line in lines] == [5100.0, 5000.0]
    assert [float(line["mean_slip_velocity_m_s"]) for line in lines] == [0.15, 0.2]
    assert "run-case: pg-carrier-acceleration (" in capsys.readouterr().out
    assert cli.main(["report", str(out)]) == 0
    text = (out / "report.md").read_text()
    assert json.loads((out / "study.json").read_text())["study"] == "pressure-gradient"  # the report's kind
    assert "# Pressure-gradient study" in text and "against the last (OpenFOAM's pressure-gradient force" in text
    assert "| pg-full | 5100 ± 12 | 40.00 ± 0.25 | 0.0001 | 0.01 | 0.15 |" in text
    assert "| pg-carrier-acceleration | 5000 ± 12 | 40.00 ± 0.25 | 0.0001 | 0.01 | 0.2 |" in text
    # the figures drawn again from the result files alone, as `run-case publish` keeps them
    drawn = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert drawn == ["pressure-gradient-study-collisions.png", "pressure-gradient-study-profiles.png"]
    published = out.parent / "published"
    assert cli.main(["publish", str(out), str(published)]) == 0
    for png in (published / "figures").glob("*.png"):
        png.unlink()
    assert cli.main(["figures", str(published)]) == 0
    assert sorted(p.name for p in (published / "figures").glob("*.png")) == drawn
    # with the particles at the profile plane (post.results.write_plane_particles), their cross-sections too
    for name in ("pg-full", "pg-carrier-acceleration"):
        (published / name / "results" / "profile_plane_particles.csv").write_text(
            "t_s,x_m,y_m,z_m,Ux_m_s,Uy_m_s,Uz_m_s,d_m\n0.2,0.001,0.002,0.5,0,0,4.4,0.002\n"
            "0.2,-0.01,0.003,0.501,0,0,4.1,0.002\n")
    assert cli.main(["figures", str(published)]) == 0
    section = published / "figures" / "pressure-gradient-study-cross-sections.png"
    assert section.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and section.stat().st_size > 10_000
    # a study written before the momentum columns existed has no momentum table
    old = out.parent / "old"
    old.mkdir()
    with open(out / "convergence.csv") as f:
        rows = list(csv.DictReader(f))
    keep = [k for k in rows[0] if k not in studies.MOMENTUM_COLUMNS]
    studies.write_csv(old / "convergence.csv", keep, [{k: row[k] for k in keep} for row in rows])
    assert cli.main(["report", str(old)]) == 0
    assert "## Momentum" not in (old / "report.md").read_text()


@pytest.mark.parametrize("argv,folder", [
    (["table2"], "runs/table2-quick"),
    (["table2", "--preset", "paper", "--end-time", "2", "--window", "0.5"], "runs/table2-paper-2s-w0.5s"),
    (["lift-study", "--cv", "5", "--uf", "3"], "runs/lift-study-quick-cv5_uf3"),
    (["mesh-study", "--preset", "paper", "--case", "1", "--end-time", "2"], "runs/mesh-study-paper-row1-2s"),
    (["modulation-study", "--dp", "1.5"], "runs/modulation-study-quick-dp1.5"),
    (["modulation-study", "--rows", "1,2,3", "--end-time", "3"], "runs/modulation-study-quick-rows1_2_3-3s"),
    (["table2", "--rows", "1,2,3"], "runs/table2-quick"),  # a matrix folder takes any of its rows
    (["time-study", "--out", "elsewhere"], "elsewhere"),
    (["single-phase", "--preset", "paper"], "runs/single-phase-paper-standard"),
    (["single-phase", "--wall-function", "spalding"], "runs/single-phase-quick-spalding"),
])
def test_a_study_folder_names_its_case_and_timing(argv, folder):
    assert cli._study_folder(cli._parser().parse_args(argv)) == Path(folder)


def test_single_phase_wall_function_default_and_its_report(tmp_path, capsys):
    """The single-phase study's own registrations: its wall function when not
    given (recorded as such), and its report from single_phase.csv."""
    args = cli._parser().parse_args(["single-phase", "--out", str(tmp_path)])
    assert cli._study_folder(args) == tmp_path and args.wall_function == "standard"
    line = {"run": "uf4.5", "status": "done", "uf_m_s": 4.5, "Re": 136000, "frictional_gradient_Pa_m": 5442.0,
            "frictional_gradient_Pa_m_stderr": 3.0, "colebrook_gradient_Pa_m": 5170.0, "error_vs_colebrook": 0.0526,
            "y_plus_first_cell": 181.2, "log_law_rms_u_plus": 0.41, "bulk_over_centre": 0.853,
            "bulk_over_centre_nikuradse": 0.845}
    studies.write_csv(tmp_path / "single_phase.csv", list(line), [line, {"run": "uf1.5", "status": "failed"},
                                                                  {"run": "uf3", "status": "skipped"}])
    assert cli.main(["report", str(tmp_path)]) == 0
    text = (tmp_path / "report.md").read_text()
    assert text.startswith(f"# Single-phase check: {tmp_path.name}")
    assert "| uf4.5 | done | 4.5 | 136000 | 5442.0 ± 3.0 | 5170 | +5.3 % | 181.2 | 0.41 | 0.853 | 0.845 |" in text
    assert "| uf1.5 | failed |" in text
    assert "| uf3 | done (earlier) |" in text  # found finished by an earlier call, not "skipped"
    (tmp_path / "single_phase.csv").unlink()
    capsys.readouterr()
    assert cli.main(["report", str(tmp_path)]) != 0
    assert "summary.csv, convergence.csv, single_phase.csv" in capsys.readouterr().err


def test_coupling_study_cli_and_report(tmp_path, fake, capsys):
    """run-case coupling-study: the case at CFD steps of 1e-3, 5e-4 and
    2e-4 s with the DEM step kept at 2e-5 s (50, 25 and 10 DEM steps a CFD
    step), each run's own case.json saying so, compared with the paper's
    2e-4 s step (the last, the reference), figures and a report."""
    fake()
    out = tmp_path / "coupling"
    lines = run_convergence_study("coupling-study", out)
    assert [line["run"] for line in lines] == ["dt-0.001", "dt-0.0005", "dt-0.0002"]
    assert [float(line["dt_cfd_s"]) for line in lines] == [1e-3, 5e-4, 2e-4]
    for line in lines:
        cfg = casegen.read_config(out / line["run"])
        assert cfg.timing.dt_cfd == float(line["dt_cfd_s"]) and cfg.timing.dt_dem == 2e-5
        assert cfg.timing.end_time == 0.2 and cfg.table2_row is None and cfg.cv == 0.005  # the preset's case
    assert lines[-1]["verdict"] == "reference" and lines[0]["d_I_total"]
    for stem in ("profiles", "collisions", "I"):
        assert (out / "figures" / f"coupling-study-{stem}.png").exists()
    assert "run-case: dt-0.0002 (" in capsys.readouterr().out
    assert cli.main(["report", str(out)]) == 0
    text = (out / "report.md").read_text()
    assert "# Coupling-interval study" in text and "| CFD step (s) |" in text
    assert [row for row in text.splitlines() if row.startswith("| dt-0.0002 | done | 15360 | 0.0002 |")]
    # A case the study cannot run (an end time off the 0.05 s write grid) is refused before anything runs
    assert cli.main(["coupling-study", "--preset", "smoke", "--out", str(tmp_path / "bad"), "--end-time", "0.23"]) == 2
    assert not (tmp_path / "bad").exists()


def test_fluid_solver_study_cli_and_report(tmp_path, fake, capsys):
    """run-case fluid-solver-study: the case without the momentum predictor,
    with the final pressure solve to relTol 0.01, with both, with the
    correctors before the last to relTol 0.1, with two correctors, and with
    the case's settings (the reference, last); each run's settings reach its
    fvSolution (through caseParameters), and the report adds each run's
    solver time against the reference's (the fake's CPU seconds above)."""
    fake()
    out = tmp_path / "fluid"
    lines = run_convergence_study("fluid-solver-study", out)
    assert [line["run"] for line in lines] == ["fluid-no-predictor", "fluid-p-final-0.01", "fluid-both", "fluid-p-0.1",
                                               "fluid-2-correctors", "fluid-case"]
    settings = [casegen.read_config(out / line["run"]).fluid_solver for line in lines]
    assert [(s.momentum_predictor, s.p_final_rel_tol, s.p_rel_tol, s.n_correctors) for s in settings] == \
        [(False, 0.0, 0.01, 3), (True, 0.01, 0.01, 3), (False, 0.01, 0.01, 3), (True, 0.0, 0.1, 3),
         (True, 0.0, 0.01, 2), (True, 0.0, 0.01, 3)]
    parameters = FoamFile(out / "fluid-both" / "system" / "caseParameters")
    assert (parameters["momentumPredictor"], parameters["pFinalRelTol"], parameters["pRelTol"],
            parameters["nCorrectors"]) == (False, 0.01, 0.01, 3)
    assert FoamFile(out / "fluid-p-0.1" / "system" / "caseParameters")["pRelTol"] == 0.1
    assert FoamFile(out / "fluid-2-correctors" / "system" / "caseParameters")["nCorrectors"] == 2
    solution = (out / "fluid-both" / "system" / "fvSolution").read_text()
    assert "momentumPredictor $momentumPredictor;" in solution and "relTol          $pFinalRelTol;" in solution
    assert "relTol          $pRelTol;" in solution and "nCorrectors     $nCorrectors;" in solution
    assert lines[-1]["verdict"] == "reference" and \
        [float(line["solver_cpu_s"]) for line in lines] == [80, 90, 70, 95, 100, 100]
    assert "run-case: fluid-case (" in capsys.readouterr().out
    assert cli.main(["report", str(out)]) == 0
    text = (out / "report.md").read_text()
    assert "# Fluid-solver study" in text and "against the last (the case's fluid-solver settings)" in text
    # smoke runs to 0.2 s: 80 CPU s is 400 s a simulated second
    assert "| fluid-no-predictor | 80 | 400 | 0.800 | 17.0 |" in text and "| fluid-case | 100 | 500 | 1.000 | 17.0 |" \
        in text and "| fluid-both | 70 | 350 | 0.700 | 14.0 |" in text
    # a study written before the solver-time column has no cost table
    old = tmp_path / "old"
    old.mkdir()
    keep = [k for k in lines[0] if k != "solver_cpu_s"]
    studies.write_csv(old / "convergence.csv", keep, [{k: line[k] for k in keep} for line in lines])
    assert cli.main(["report", str(old)]) == 0
    assert "## Cost" not in (old / "report.md").read_text()


def test_resume_dir_continues_a_study_with_the_options_it_was_made_with(tmp_path, fake, capsys):
    """--resume DIR means the same on every command: continue DIR.  A study
    records its command and options in study.json; --resume DIR alone takes
    them (here the end time, window and case of a modulation study), an
    option given that differs is refused, naming it, and so is another
    study's command; nothing is run then."""
    folder = tmp_path / "modulation"
    first = fake(fail={"modulation-off"})
    argv = ["--preset", "smoke", "--case", "1", "--end-time", "0.3", "--window", "0.1"]
    assert cli.main(["modulation-study", *argv, "--out", str(folder)]) == 1
    record = json.loads((folder / "study.json").read_text())
    assert record["command"] == "modulation-study" and record["study"] == "modulation"
    assert {k: record["options"][k] for k in ("preset", "case", "end_time", "window", "dem_loop")} == \
        {"preset": "smoke", "case": 1, "end_time": 0.3, "window": 0.1, "dem_loop": None}
    assert sorted(first.calls) == ["modulation-off", "modulation-on", "modulation-on-mean-slip", "water"]
    capsys.readouterr()
    for bad, field in ((["modulation-study", "--end-time", "0.2"], "end_time"),
                       (["modulation-study", "--np", "2"], "n_procs"),
                       (["lift-study"], "resume")):
        refused = fake()
        assert cli.main([*bad, "--resume", str(folder)]) == 2
        assert f"{field} = " in capsys.readouterr().err and refused.calls == []
    second = fake()
    assert cli.main(["modulation-study", "--resume", str(folder)]) == 0
    assert second.calls == ["modulation-off"]  # the others finished; read back with the recorded 0.3 s
    assert casegen.read_config(folder / "modulation-off").timing.end_time == pytest.approx(0.3)


def test_a_study_is_one_registration(tmp_path, monkeypatch, capsys):
    """The CLI's study commands are the registry's (studies.STUDIES): a study
    added there is a subcommand with the shared options, its own, its
    examples and exit codes in --help, and its run called with the folder."""
    from pycase.studies.base import Study, case_options, timing_options
    assert [a for a in cli._parser()._subparsers._group_actions[0].choices if a in studies.STUDIES] == \
        list(studies.STUDIES)
    called = []

    def add_options(parser):
        case_options(parser)
        timing_options(parser)

    def run(args, folder):
        called.append((folder, args.case, args.preset, args.jobs, args.dem_loop))
        return 0

    toy = Study("toy-study", "toy", "a study of nothing", "  run-case toy-study --case 1\n", add_options, run)
    monkeypatch.setitem(studies.STUDIES, "toy-study", toy)
    assert cli.main(["toy-study", "--help"]) == 0
    text = capsys.readouterr().out
    assert "a study of nothing" in text and "examples:\n  run-case toy-study --case 1" in text
    assert "--resume DIR" in text and "--dem-loop" in text and "exit codes: 0 every run finished" in text
    assert cli.main(["toy-study", "--case", "2", "--out", str(tmp_path / "toy")]) == 0
    assert called == [(tmp_path / "toy", 2, "quick", 1, None)]


def test_slurry_estimate_and_collision_onset_of_the_published_row_1():
    """The engineering estimate and the collision times of the paper-mesh
    row 1 (docs/results/paper-row1-4s) against hand numbers."""
    run = Path(__file__).resolve().parents[2] / "docs" / "results" / "paper-row1-4s"
    # Colebrook by fixed-point iteration (not the code's root finder): Re = 4.5 x 0.0304 x 998.2 / 1e-3
    re, f = 4.5 * 0.0304 * 998.2 / 1e-3, 0.02
    for _ in range(50):
        f = (-2 * math.log10(2.51 / (re * math.sqrt(f)))) ** -2
    friction = f * 998.2 * 4.5**2 / (2 * 0.0304) / (998.2 * 9.81)  # the case's g is 9.81 m/s^2
    # the slab's solids (momentum_balance): 3.6469862e-6 m^3 in 7.25833567e-4 m^2 x 0.5 m
    alpha_s = 3.6469862e-6 / (7.25833567e-4 * 0.5)
    estimate = verdicts.slurry_estimate(run)
    assert estimate["in_situ_solids_fraction"] == pytest.approx(alpha_s, rel=1e-6)
    assert estimate["water_friction"] == pytest.approx(friction, rel=1e-5)  # g from the run's own dp / (I dz)
    assert estimate["solids_weight"] == pytest.approx(alpha_s * (2450 - 998.2) / 998.2, rel=1e-6)
    assert estimate["I_total"] == pytest.approx(1 + friction + alpha_s * (2450 - 998.2) / 998.2, rel=1e-5)
    assert estimate["I_total"] == pytest.approx(1.5875, abs=1e-4)  # the measured 1.5723 is 1.0 % below it
    # collisions.csv: 0 pp in every interval before 0.35 s, 6 in 0.35-0.4; 129 in 0.45-0.5 and 177
    # in 0.5-0.55 against 80 % of the window's mean (3,989 /s x 0.05 s x 0.8 = 160)
    assert verdicts.collision_onset(run) == (0.35, 0.5)


def test_collision_onset_of_a_rising_series(tmp_path):
    """First interval with a collision, and the first whose rate reaches 80 %
    of the averaging window's mean; a later dip does not move it."""
    (tmp_path / "results").mkdir()
    counts = [0, 0, 10, 50, 85, 100, 60, 100, 100]  # per 0.05 s; window 0.25-0.45 s: mean 90 a step
    with open(tmp_path / "results" / "collisions.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t_start_s", "t_end_s", "pp_window", "pw_window"])
        for i, n in enumerate(counts):
            w.writerow([0.05 * i, 0.05 * (i + 1), n, 0])
    (tmp_path / "results" / "summary.json").write_text(json.dumps({"averaging_window_s": [0.25, 0.45]}))
    first, steady = verdicts.collision_onset(tmp_path)
    assert first == pytest.approx(0.10) and steady == pytest.approx(0.20)  # 85 >= 0.8 x 90 = 72 > 50
    assert verdicts.collision_onset(tmp_path, reach=0.95)[1] == pytest.approx(0.25)  # 100 >= 85.5


def test_matrix_report_sets_the_collision_times_beside_the_papers(tmp_path, fake):
    """The matrix report's "Beside the paper": the 4.5 m/s run's collisions
    begin at 0.35 s and reach 80 % of their rate at 0.45 s (the paper's 0.37
    and 0.5 s: agrees, within 0.1 s); the 1.5 m/s run's at 0.6 and 0.7 s (the paper's 1.1
    and 1.5 s: disagrees); each run once in the table (rows 2, 6, 9 are one)."""
    fake()
    folder = tmp_path / "t2"
    studies.table2("smoke", folder, log=lambda *_: None)
    for run, counts in (("row2", [0] * 7 + [5, 60, 90] + [100] * 10), ("row4", [0] * 12 + [20, 20, 90] + [100] * 5)):
        with open(folder / run / "results" / "collisions.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t_start_s", "t_end_s", "pp_window", "pw_window", "pp_all", "pw_all"])
            for i, n in enumerate(counts):
                w.writerow([round(0.05 * i, 2), round(0.05 * (i + 1), 2), n, 0, n, 0])
        path = folder / run / "results" / "summary.json"
        summary = json.loads(path.read_text())
        summary["averaging_window_s"] = [0.75, 1.0]
        path.write_text(json.dumps(summary))
    assert cli.main(["report", str(folder)]) == 0
    text = (folder / "report.md").read_text()
    assert "## Beside the paper" in text
    assert "| U_f 4.5 m/s: pp collisions start at about 0.37 s, steady after 0.5 s | row2: first at 0.35 s, " \
           "80 % of the steady rate at 0.45 s | agrees |" in text
    assert "| U_f 1.5 m/s: pp collisions start at about 1.1 s, steady after 1.5 s | row4: first at 0.6 s, " \
           "80 % of the steady rate at 0.7 s | disagrees |" in text
    beside = text[text.index("## Beside the paper"):text.index("## Cost")]
    assert beside.count("| row2 |") == 1
    # exactly two intervals off is within (the paper row 4's 1.15 and 1.6 s against 1.1 and 1.5:
    # 1.6 - 1.5 is 0.10000000000000009 in floating point)
    with open(folder / "row4" / "results" / "collisions.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t_start_s", "t_end_s", "pp_window", "pw_window", "pp_all", "pw_all"])
        for i, n in enumerate([0] * 23 + [20] * 9 + [100] * 8):  # first 1.15 s, 80 % of 100 at 1.6 s
            w.writerow([round(0.05 * i, 2), round(0.05 * (i + 1), 2), n, 0, n, 0])
    path = folder / "row4" / "results" / "summary.json"
    path.write_text(json.dumps(dict(json.loads(path.read_text()), averaging_window_s=[1.6, 2.0])))
    assert cli.main(["report", str(folder)]) == 0
    assert "| U_f 1.5 m/s: pp collisions start at about 1.1 s, steady after 1.5 s | row4: first at 1.15 s, " \
           "80 % of the steady rate at 1.6 s | agrees |" in (folder / "report.md").read_text()
