"""Closed-form expressions the Python side shares (the models themselves are
the C++ library's: docs/models.md).  One place for each."""
from __future__ import annotations

import math

import numpy as np


def sphere_volume(d: float) -> float:
    """A bead's volume, pi d^3 / 6 (m^3, d in m)."""
    return math.pi * d**3 / 6.0


def u_rms(k):
    """The rms of one velocity component of isotropic turbulence of kinetic
    energy k, sqrt(2k/3) (the paper's u_RMS; the random walk's per-component
    spread, docs/models.md, Random walk); k < 0 from the solver's round-off
    counts as 0."""
    return np.sqrt(2.0 * np.maximum(np.asarray(k, dtype=float), 0.0) / 3.0)
