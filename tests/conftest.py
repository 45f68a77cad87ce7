import os
import subprocess
from pathlib import Path

import pytest

from pycase import casegen, foamenv
from pycase.config import make_config

# MPI ranks that wait yield the core instead of spinning on it: under make
# test a 2-process run shares the two cores with the other pytest worker's
# solver, and spinning ranks slowed it 3.7 x (CI: the 2-process pairCollision
# comparison 276 s against 74 s alone).  Open MPI sets this itself only when
# it knows it oversubscribes; results do not depend on it.
os.environ.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")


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


# The longest modules first (measured in CI: their smoke and MPI runs take
# 5-12 min each): make test gives each of its two pytest workers one module at
# a time in collection order (--dist loadfile), so the short modules then
# fill the end instead of one long module running alone last
LONGEST_FIRST = ("test_parallel_and_interrupted_runs.py", "test_smoke_run.py", "test_contacts.py",
                 "test_single_particle.py", "test_examples.py")


def pytest_collection_modifyitems(session, config, items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(LONGEST_FIRST)))  # stable within a module
