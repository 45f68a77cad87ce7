import subprocess
from pathlib import Path

import pytest

from pycase import casegen, foamenv
from pycase.config import make_config


@pytest.fixture(scope="session")
def built():
    """The compiled solver and OpenFOAM's tools (make test builds them first)."""
    foamenv.check_built()


def make_mesh(tmp: Path, preset: str) -> Path:
    cfg = make_config(preset)
    case = casegen.generate(cfg, tmp / preset)
    for tool in ("blockMesh", "checkMesh"):
        with open(case / f"log.{tool}", "w") as log:
            subprocess.run([tool], cwd=case, env=foamenv.environment(), stdout=log, stderr=subprocess.STDOUT,
                           check=True)
    return case
