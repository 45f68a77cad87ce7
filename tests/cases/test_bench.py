"""The benchmark's machinery (pycase.bench) on the smoke pipe: both solvers
run the same pre-filled parcels and the record has every figure.  Timings
are only recorded, never asserted (`make bench` measures them)."""
import json

import numpy as np
import pytest
from scipy.spatial import cKDTree

from pycase import bench, cli
from pycase.config import make_config
from pycase.mesh import INSERTION_GAP, insertion_radius

pytestmark = pytest.mark.solver


def test_prefill_places_parcels_without_overlap():
    cfg = make_config("smoke", dp=2e-3)
    pts = bench.prefill(cfg, 2000)
    assert len(pts) == 2000
    dist, _ = cKDTree(pts).query(pts, k=2)
    assert dist[:, 1].min() >= cfg.dp * (1 + INSERTION_GAP)
    assert np.hypot(pts[:, 0], pts[:, 1]).max() <= insertion_radius(cfg)
    assert pts[:, 2].min() >= 0.01 and pts[:, 2].max() <= cfg.mesh.length - 0.01


def test_small_benchmark_record(tmp_path, built, capsys):
    """run-case bench --small (make bench's benchmark on the smoke pipe)."""
    assert cli.main(["bench", "--small", "--out", str(tmp_path)]) == 0
    assert "ours/stock" in capsys.readouterr().out
    record = json.loads((tmp_path / "smoke.json").read_text())
    assert record["machine"]["cores"] >= 1 and record["git_commit"]
    entry = record["cases"]["2mm"]
    for solver in ("DPMFoam", "denseParticleFoamLoth", "denseParticleFoamLoth_flat", "denseParticleFoamLoth_np2",
                   "denseParticleFoamLoth_flat_np2", "denseParticleFoamLoth_flat_mesh"):
        e = entry[solver]
        assert e["measured_steps"] == 5 and e["s_per_step_median"] > 0 and e["max_rss_mb"] > 10
        assert e["parcels_start"] <= 300 and e["parcels_start"] > 250  # a few may leave through the ends
        assert (tmp_path / e["log"]).is_file(), f"{solver}: its log {e['log']} is not under the record's folder"
    # Ours sub-steps at the DEM step (2e-4 / 2e-5 = 10); stock follows the fastest parcel
    assert entry["denseParticleFoamLoth"]["dem_substeps_per_step_median"] == 10
    assert entry["denseParticleFoamLoth_flat"]["dem_substeps_per_step_median"] == 10
    # (>= 0: the split is printed to 0.01 s, and 300 parcels' flat cloud step can take less)
    assert entry["denseParticleFoamLoth_flat"]["split_median_s"]["cloud_us_per_parcel_substep"] >= 0
    assert entry["flat_speedup_per_step"] > 0 and entry["flat_ratio_vs_dpmfoam"] > 0
    flat = entry["denseParticleFoamLoth_flat"]["flat_dem_split_median_s"]
    assert set(flat) == {"forces_s", "motion_s", "contacts_s", "hand_back_s", "track_s",
                         "substep_us_per_parcel_substep", "contacts_us_per_parcel_substep", "all_us_per_parcel_substep"}
    assert 0 < flat["contacts_us_per_parcel_substep"] < flat["substep_us_per_parcel_substep"]
    assert entry["denseParticleFoamLoth"]["flat_dem_split_median_s"] is None
    assert entry["DPMFoam"]["dem_substeps_per_step_median"] >= 1
    assert entry["denseParticleFoamLoth"]["fluid_fraction_s_per_step_median"] is not None
    split = entry["denseParticleFoamLoth"]["split_median_s"]
    assert set(split) == {"cloud_s", "sources_s", "fluid_fraction_s", "fluid_s", "cloud_us_per_parcel_substep"}
    # The parts are the step: their sum is the step's time within the print's rounding
    assert sum(split[k] for k in ("cloud_s", "sources_s", "fluid_fraction_s", "fluid_s")) == \
        pytest.approx(entry["denseParticleFoamLoth"]["s_per_step_median"], abs=0.03)
    assert entry["DPMFoam"]["split_median_s"] is None
    assert entry["ratio_vs_dpmfoam"] > 0 and entry["np2_speedup"] > 0 and entry["flat_np2_speedup"] > 0
    assert entry["denseParticleFoamLoth_flat_np2"]["n_procs"] == 2
    # The fluid's own parts are the fluid within the print's rounding
    for solver in ("denseParticleFoamLoth", "denseParticleFoamLoth_flat", "denseParticleFoamLoth_water"):
        e = entry[solver]
        fluid = e["fluid_split_median_s"]
        assert set(fluid) == {"momentum_s", "pressure_s", "turbulence_s"}
        assert sum(fluid.values()) == pytest.approx(e["split_median_s"]["fluid_s"], abs=0.03)
        # three pressure correctors a step, each at least one GAMG cycle once the flow moves
        assert e["p_iterations_per_step_median"] >= 1
        assert e["s_per_simulated_s"] == pytest.approx(e["s_per_step_median"] / entry["dt_cfd_s"])
    # Water alone: no parcels, no cloud time; the two-phase fluid steps are measured against its
    water = entry["denseParticleFoamLoth_water"]
    # The pre-filled beads are the initial state, not water displaced in the first step: the
    # water's Courant number stays water alone's (its velocity rises by about C_v = 2.5 % in
    # the beads' interstices, hence 10 %).  When the first step took their whole volume as
    # a ddt of the fluid fraction, the paper mesh's first step went from 0.085 to 6.1 and the
    # second blew up.
    for solver in ("denseParticleFoamLoth", "denseParticleFoamLoth_flat", "denseParticleFoamLoth_np2",
                   "denseParticleFoamLoth_flat_np2", "denseParticleFoamLoth_flat_mesh"):
        assert 0 < entry[solver]["courant_max"] <= 1.1 * water["courant_max"], (solver, entry[solver]["courant_max"])
    assert water["parcels_start"] in (None, 0) and water["split_median_s"]["cloud_s"] == 0
    assert "fluid_vs_water" not in water and "fluid_vs_water" not in entry["DPMFoam"]
    assert "fluid_vs_water" not in entry["denseParticleFoamLoth_np2"]  # water alone ran on one core
    assert entry["denseParticleFoamLoth"]["fluid_vs_water"] == pytest.approx(
        entry["denseParticleFoamLoth"]["split_median_s"]["fluid_s"] / water["split_median_s"]["fluid_s"])
