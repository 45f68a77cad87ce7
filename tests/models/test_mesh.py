"""The O-grid pipe mesh: cell count, wall-cell thickness, cross-section area,
patches, checkMesh.  Measured on meshes blockMesh really makes."""
import math

import numpy as np
import pytest
import pyvista as pv
from scipy.spatial import cKDTree

from conftest import make_mesh
from pycase.config import make_config
from pycase.mesh import cell_centre_z, geometric_ratio, ogrid

pytestmark = pytest.mark.solver


def test_geometric_ratio_hand_calculation():
    # 0.26 mm + 0.26 q + 0.26 q^2 = 1 mm -> q^2 + q - 2.84615 = 0 -> q = (-1 + sqrt(12.3846))/2 = 1.25959
    assert geometric_ratio(1.0e-3, 0.26e-3, 3) == pytest.approx(1.25959, rel=1e-5)
    assert geometric_ratio(1.0, 0.25, 4) == 1.0


def test_sampling_planes_at_cell_centres():
    m = make_config("paper").mesh  # 2.5 m / 200 = 12.5 mm layers; 2.2 m is a face layer
    assert cell_centre_z(2.2, m) == pytest.approx(2.20625)
    assert cell_centre_z(1.7, m) == pytest.approx(1.70625)


@pytest.mark.parametrize("preset", ["smoke", "paper"])
def test_mesh(preset, tmp_path, built):
    cfg = make_config(preset)
    case = make_mesh(tmp_path, preset)
    assert "Mesh OK." in (case / "log.checkMesh").read_text()
    (case / "case.foam").touch()
    reader = pv.OpenFOAMReader(str(case / "case.foam"))
    reader.set_active_time_value(reader.time_values[0])
    blocks = reader.read()
    internal = blocks["internalMesh"]
    m = cfg.mesh
    assert internal.n_cells == (m.n_core**2 + 4 * m.n_core * m.n_radial) * m.n_axial == ogrid(m).n_cells
    assert set(blocks["boundary"].keys()) == {"inlet", "outlet", "wall"}

    # Cross-section: the wall is 32 flat faces (4 n_core) through points at
    # R / sqrt(f), f = (32 / 2 pi) sin(2 pi / 32) = 0.993587, the polygon's area
    # over its circle's: so exactly pi D^2/4 (4e-8 measured); 1e-6 allows the
    # points' written precision and would catch a correction a thousandth off.
    assert 4 * m.n_core == 32 and m.diameter == pytest.approx(30.4e-3)
    volume = internal.compute_cell_sizes(length=False, area=False)["Volume"].sum()
    assert volume / m.length == pytest.approx(math.pi * m.diameter**2 / 4, rel=1e-6)

    # First wall cell: twice the distance from each wall face centre to the
    # nearest cell centre.  Its mean round the pipe is within 2 % of the
    # requested thickness; the spread (corner vs block mid-line) is bounded.
    wall = blocks["boundary"]["wall"]
    face_centres = wall.cell_centers().points
    dist, _ = cKDTree(internal.cell_centers().points).query(face_centres)
    thickness = 2 * dist
    assert thickness.mean() == pytest.approx(m.wall_cell, rel=0.02)
    assert thickness.min() > 0.75 * m.wall_cell and thickness.max() < 1.3 * m.wall_cell
    # Wall points just outside D/2, all at the corrected radius, by hand
    # 15.2 mm / sqrt(0.993587) = 15.24898 mm
    r_wall = np.hypot(wall.points[:, 0], wall.points[:, 1])
    np.testing.assert_allclose(r_wall, 15.24898e-3, rtol=1e-6)
