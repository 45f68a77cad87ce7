"""O-grid geometry of the pipe for system/blockMeshDict.

A core square of half-width a = core_fraction*R (its edges bulged outwards to
radius `bulge`) and four outer blocks reaching the wall.  The outer blocks'
radial cells grow geometrically away from the wall so that the wall cell has
the requested thickness; blockMesh's expansion ratio is last/first cell along
the edge (core -> wall), so it is below 1.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # annotations only: the config validates with this module's geometry
    from .config import CaseConfig, Mesh

# Core edge arc mid-point radius relative to the square's corner radius a*sqrt(2):
# a bulged core keeps the outer ring's thickness closer to uniform round the pipe.
BULGE_OF_CORNER = 0.82
# The outer ring is thinnest at the block corners (R - a sqrt 2) and thickest
# on the block mid-lines (R - bulge); blockMesh spreads the corner edges'
# grading over the block.  The grading is set for the ring thickness
# R - (w corner + (1 - w) bulge) with w calibrated on blockMesh's output so
# that the wall cell, averaged round the pipe, has the requested thickness
# (measured: mean within 1 %, spread about -11 % / +8 %; tests/models/test_mesh.py).
RING_CORNER_WEIGHT = 0.38


@dataclass(frozen=True)
class OGrid:
    radius: float
    core_half: float
    core_bulge: float
    length: float
    n_core: int
    n_radial: int
    n_axial: int
    radial_grading: float  # blockMesh expansion ratio, last/first (core -> wall)

    @property
    def n_wall_faces(self) -> int:
        """Flat wall faces round the pipe (the wall polygon's sides)."""
        return 4 * self.n_core

    @property
    def inscribed_radius(self) -> float:
        """Distance from the axis to the middle of a wall face (the polygon's
        vertices are on `radius`)."""
        return self.radius * math.cos(math.pi / self.n_wall_faces)

    @property
    def n_cells(self) -> int:
        return (self.n_core**2 + 4 * self.n_core * self.n_radial) * self.n_axial

    def parameters(self) -> dict:
        """The entries of system/blockGeometry."""
        corner = self.radius / math.sqrt(2.0)
        values = {
            "R": self.radius, "coreHalf": self.core_half, "coreBulge": self.core_bulge,
            "outerCorner": corner,
        }
        out = {}
        for name, value in values.items():
            out[name] = value
            out["m" + name[0].upper() + name[1:]] = -value
        out.update(zLength=self.length, nCore=self.n_core, nRadial=self.n_radial,
                   nAxial=self.n_axial, radialGrading=self.radial_grading)
        return out


def geometric_ratio(total: float, first: float, n: int) -> float:
    """Cell-to-cell growth q with first*(1 + q + ... + q^(n-1)) = total."""
    if abs(first * n - total) < 1e-12 * total:
        return 1.0

    def excess(q: float) -> float:
        return first * (q**n - 1.0) / (q - 1.0) - total

    lo, hi = (1.0 + 1e-12, 10.0) if first * n < total else (1e-6, 1.0 - 1e-12)
    # scipy.optimize takes over a second to import: only when a mesh is graded
    from scipy.optimize import brentq

    return brentq(excess, lo, hi, xtol=1e-14)


def faceted_area_factor(n_wall_faces: int) -> float:
    """Area of a regular polygon with n sides inscribed in a circle / circle's area."""
    return n_wall_faces / (2.0 * math.pi) * math.sin(2.0 * math.pi / n_wall_faces)


def cell_centre_z(z: float, mesh: Mesh) -> float:
    """The centre plane of the cell layer holding z (a z on a face layer belongs
    to the layer above).  Sampling planes are put there: a plane lying exactly
    on a layer of cell faces samples those faces twice."""
    dz = mesh.length / mesh.n_axial
    k = min(max(math.floor(z / dz + 1e-9), 0), mesh.n_axial - 1)
    return (k + 0.5) * dz


def ogrid(mesh: Mesh) -> OGrid:
    # The wall is faceted (4 n_core flat faces round the pipe); its points sit
    # slightly outside D/2 so that the meshed cross-section has the round
    # pipe's area, which sets the bulk velocity for a given flow rate.
    radius = mesh.diameter / 2.0 / math.sqrt(faceted_area_factor(4 * mesh.n_core))
    core_half = mesh.core_fraction * radius
    bulge = BULGE_OF_CORNER * core_half * math.sqrt(2.0)
    ring = radius - (RING_CORNER_WEIGHT * core_half * math.sqrt(2.0) + (1 - RING_CORNER_WEIGHT) * bulge)
    q = geometric_ratio(ring, mesh.wall_cell, mesh.n_radial)  # growth wall -> core
    grading = q ** -(mesh.n_radial - 1)
    return OGrid(radius, core_half, bulge, mesh.length, mesh.n_core, mesh.n_radial,
                 mesh.n_axial, grading)


# Injected centres keep this relative clearance from the wall and from each
# other (pipeInletInjection's default gap)
INSERTION_GAP = 1e-3


def insertion_radius(cfg: CaseConfig) -> float:
    """Radius of the disc of injected particle centres: the faceted wall's
    inscribed radius less d/2 (1 + gap), so that no particle touches the wall."""
    return ogrid(cfg.mesh).inscribed_radius - 0.5 * cfg.dp * (1 + INSERTION_GAP)
