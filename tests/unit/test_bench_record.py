"""bench/latest.json's real runs (pycase.bench.record_run): a finished run's
wall time summed over its sittings, recorded beside the bench's figures and
kept when the bench rewrites its record."""
import json

import pytest

from pycase import bench, casegen, cli
from pycase.config import make_config


def _finished_run(folder):
    """A run directory as a finished paper-preset row 2 at np 2 leaves it:
    case.json and results/summary.json, its wall time summed over two sittings."""
    cfg = make_config("paper", table2_row=2, n_procs=2)
    folder.mkdir(parents=True)
    (folder / "case.json").write_text(json.dumps(casegen.case_record(cfg)))
    (folder / "results").mkdir()
    (folder / "results" / "summary.json").write_text(json.dumps({
        "git_commit": "abc", "build_id": "b1", "simulated_time_s": 4.0, "particles": {"in_pipe": 10838},
        "fluid_cost": {"p_iterations_per_step": 9.6},
        # sittings of 3,000 s and 4,200 s of ClockTime (2,900 and 4,000 s of CPU): 7,200 s of wall, 2 h
        "wall_time_s": {"solver_clock_time_s": 7200.0, "solver_execution_time_s": 6900.0, "solver_starts": 2}}))
    return folder


def test_record_run_adds_the_run_and_keeps_the_record(tmp_path):
    run = _finished_run(tmp_path / "row2")
    out = tmp_path / "bench"
    out.mkdir()
    (out / "latest.json").write_text(json.dumps({"git_commit": "bench", "cases": {"2mm": {}}}))
    assert cli.main(["bench", "--record-run", str(run), "--out", str(out)]) == 0
    record = json.loads((out / "latest.json").read_text())
    assert record["git_commit"] == "bench" and record["cases"] == {"2mm": {}}  # the bench's figures kept
    e = record[bench.REAL_RUNS]["paper-row2-np2"]
    assert e["solver_starts"] == 2
    assert e["solver_wall_s"] == pytest.approx(7200.0) and e["solver_wall_h"] == pytest.approx(2.0)
    assert e["solver_cpu_s"] == pytest.approx(6900.0)
    assert e["wall_s_per_simulated_s"] == pytest.approx(1800.0)
    assert (e["n_procs"], e["table2_row"], e["cv"], e["dt_cfd_s"]) == (2, 2, 0.025, 2e-4)
    assert e["git_commit"] == "abc" and e["machine"]["cores"] >= 1
    assert e["window_fluid_cost"]["p_iterations_per_step"] == 9.6
    assert "--record-run" in e["command"]


def test_record_run_refuses_an_unfinished_run(tmp_path, capsys):
    run = _finished_run(tmp_path / "row2")
    (run / "results" / "summary.json").unlink()
    assert cli.main(["bench", "--record-run", str(run), "--out", str(tmp_path)]) == 2
    assert "results/summary.json" in capsys.readouterr().err
    assert not (tmp_path / "latest.json").exists()


def test_a_new_bench_record_keeps_the_real_runs(tmp_path):
    path = tmp_path / "latest.json"
    path.write_text(json.dumps({"git_commit": "old", bench.REAL_RUNS: {"paper-row2-np2": {"solver_wall_h": 2.0}}}))
    bench.write_record(path, {"git_commit": "new", "cases": {}})
    record = json.loads(path.read_text())
    assert record["git_commit"] == "new"
    assert record[bench.REAL_RUNS] == {"paper-row2-np2": {"solver_wall_h": 2.0}}
