"""Paths of the project and the environment OpenFOAM tools need at run time.

Mirrors openfoam/env.sh for running (not building): Debian's binaries in
/usr/bin, our solver and library under openfoam/platforms, and
WM_PROJECT_DIR=/usr/share/openfoam for etc/controlDict.
"""
from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TEMPLATE = ROOT / "cases" / "verticalPipe"
PLATFORMS = ROOT / "openfoam" / "platforms"
SOLVER = "denseParticleFoamLoth"


class FoamNotBuilt(RuntimeError):
    pass


def environment() -> dict:
    env = dict(os.environ)
    env["WM_PROJECT_DIR"] = "/usr/share/openfoam"
    env["PATH"] = f"{PLATFORMS / 'bin'}:{env.get('PATH', '/usr/bin:/bin')}"
    lib = str(PLATFORMS / "lib")
    env["LD_LIBRARY_PATH"] = f"{lib}:{env['LD_LIBRARY_PATH']}" if env.get("LD_LIBRARY_PATH") else lib
    env["FOAM_USER_LIBBIN"] = lib
    env["FOAM_USER_APPBIN"] = str(PLATFORMS / "bin")
    if os.geteuid() == 0:  # Open MPI refuses root unless told
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return env


def check_built() -> None:
    """Fail clearly when OpenFOAM or the solver is missing."""
    if shutil.which("blockMesh") is None:
        raise FoamNotBuilt("OpenFOAM's blockMesh is not on PATH: run `make deps` (installs Debian's openfoam)")
    solver = PLATFORMS / "bin" / SOLVER
    if not solver.exists():
        raise FoamNotBuilt(f"{solver} does not exist: run `make build`")


def build_id() -> str:
    """Content hash of the solver and library binaries: which build made a run."""
    h = hashlib.sha256()
    for path in (PLATFORMS / "bin" / SOLVER, PLATFORMS / "lib" / "libpipeCfdDem.so"):
        if path.exists():
            h.update(path.read_bytes())
    return h.hexdigest()[:16]
