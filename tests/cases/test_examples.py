"""The examples run as a user runs them (examples/), on short runs."""
import runpy
from pathlib import Path

import pytest

from pycase.config import WATER_DENSITY, WATER_VISCOSITY
from pycase.validation import colebrook_friction_factor

pytestmark = pytest.mark.solver
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_sweep_example(tmp_path, built, capsys):
    """examples/sweep_cv.py on the smoke pipe for 0.05 s (water alone and
    C_v 1 %): one run directory per C_v, a printed line each, and water's
    I_total near 1 + Colebrook's frictional gradient over rho g (within 20 %
    of the frictional part: the smoke pipe's planes are in the developing
    flow, as in test_smoke_run's friction test).  Run again, it resumes the
    finished runs instead of repeating them."""
    main = runpy.run_path(str(EXAMPLES / "sweep_cv.py"))["main"]
    argv = ["--cv", "0,1", "--end-time", "0.05", "--window", "0.05", "--out", str(tmp_path)]
    rows = main(argv)
    assert [r["cv_percent"] for r in rows] == [0.0, 1.0]
    assert (tmp_path / "cv0" / "results" / "summary.json").exists() and (tmp_path / "cv1" / "case.json").exists()
    assert rows[0]["in_pipe"] == 0 and rows[1]["in_pipe"] > 0
    d, u, g = 0.0304, 4.5, 9.81
    f = colebrook_friction_factor(WATER_DENSITY * u * d / WATER_VISCOSITY)
    colebrook_excess = f / d * u**2 / 2 / g  # frictional gradient over rho g
    assert rows[0]["I_total"] - 1 == pytest.approx(colebrook_excess, rel=0.20)
    printed = capsys.readouterr().out
    assert "C_v 0 %: I_total" in printed and "C_v 1 %: I_total" in printed
    again = main(argv)
    assert again == rows
