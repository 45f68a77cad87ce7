"""Post-processing pieces on synthetic OpenFOAM output, with known answers."""
import math

import numpy as np
import pytest

from pycase.post.readers import surface_field_value
from pycase.atomic import atomic_write
from pycase.post.results import _bin_means, batch_mean, equal_area_edges


def test_equal_area_rings():
    edges = equal_area_edges(4)
    assert edges[0] == 0 and edges[-1] == 1
    areas = np.diff(edges**2)  # ring area / (pi R^2)
    assert np.allclose(areas, 0.25)


def test_batch_mean_of_independent_samples():
    # iid N(3, 2^2): the standard error of the mean of 10,000 is 2/100 = 0.02.
    rng = np.random.default_rng(1)
    mean, err = batch_mean(rng.normal(3.0, 2.0, 10_000), n_batches=20)
    assert mean == pytest.approx(3.0, abs=4 * 0.02)
    assert err == pytest.approx(0.02, rel=0.4)  # 20 batches: the estimate itself scatters ~16 %


def test_batch_mean_sees_correlation():
    # A slowly varying signal: batch means give a larger error than sigma/sqrt(N).
    t = np.linspace(0, 4 * math.pi, 10_000)
    mean, err = batch_mean(np.sin(t) + 0.01 * np.random.default_rng(2).normal(size=t.size))
    assert err > 5 * np.std(np.sin(t)) / math.sqrt(t.size)


def test_bin_means():
    r = np.array([0.1, 0.2, 0.8, 0.9, 0.95])
    v = np.array([1.0, 3.0, 10.0, 20.0, 30.0])
    out = _bin_means(r, v, equal_area_edges(2))  # edges 0, 0.7071, 1
    assert out == pytest.approx([2.0, 20.0])
    out = _bin_means(r, v, equal_area_edges(20))
    assert np.isnan(out).sum() == 20 - 4  # r = 0.1 and 0.2 share the first ring (r < 0.224)


def test_surface_field_value_merges_restarts(tmp_path):
    fo = tmp_path / "postProcessing" / "pressurePlaneLow"
    head = "# Time          \tareaAverage(p)\tareaAverage(U.water)\tareaAverage(alpha.water)\n"
    (fo / "0").mkdir(parents=True)
    (fo / "0" / "surfaceFieldValue.dat").write_text(
        "# Region type : sampledSurface zPressureLow\n" + head
        + "0.1\t1.0\t(0 0 4.5)\t1\n0.2\t2.0\t(0 0 4.4)\t0.99\n")
    (fo / "0.2").mkdir()
    (fo / "0.2" / "surfaceFieldValue.dat").write_text(
        head + "0.2\t2.5\t(0 0 4.6)\t0.98\n0.3\t3.0\t(0.1 0 4.7)\t0.97\n")
    data = surface_field_value(tmp_path, "pressurePlaneLow")
    assert data["t"] == pytest.approx([0.1, 0.2, 0.3])
    assert data["areaAverage(p)"] == pytest.approx([1.0, 2.5, 3.0])  # the restart's value wins
    assert data["areaAverage(U.water)"][:, 2] == pytest.approx([4.5, 4.6, 4.7])
    assert data["areaAverage(alpha.water)"] == pytest.approx([1, 0.98, 0.97])


def test_atomic_write_leaves_no_temporary(tmp_path):
    target = tmp_path / "results" / "summary.json"
    atomic_write(target, "{}\n")
    atomic_write(target, '{"a": 1}\n')
    assert target.read_text() == '{"a": 1}\n'
    assert [p.name for p in target.parent.iterdir()] == ["summary.json"]
    assert target.stat().st_mode & 0o777 == 0o644
