"""Inputs: the injection rate formula, presets, Table 2, and bad inputs that
must fail before anything is written."""
import math

import pytest

from pycase import cli
from pycase.casegen import spring_dashpot_damping
from pycase.config import PRESETS, TABLE2, ConfigError, make_config


def test_injection_rate_hand_calculation():
    # C_v 2.5 %, U_f 4.5 m/s, D 30.4 mm, d 2 mm (Table 2 row 2):
    # A = pi 0.0304^2/4 = 7.2583e-4 m^2, V_p = pi 0.002^3/6 = 4.18879e-9 m^3,
    # N = 0.025 * 4.5 * 7.2583e-4 / 4.18879e-9 = 19,494 /s.
    cfg = make_config("paper", table2_row=2)
    assert cfg.injection_rate == pytest.approx(19494.0, rel=1e-4)
    # Halving d multiplies N by 8 (row 7, d = 1 mm).
    assert make_config("paper", table2_row=7).injection_rate == pytest.approx(8 * 19494.0, rel=1e-4)


def test_table2_rows_and_units():
    cfg = make_config("quick", table2_row=4)
    assert (cfg.cv, cfg.uf, cfg.dp) == (0.025, 1.5, 0.002)
    assert TABLE2[2] == TABLE2[6] == TABLE2[9]
    # CLI units: percent, m/s, mm -> SI
    args = cli._parser().parse_args(["run", "--cv", "5", "--uf", "3", "--dp", "1.5", "--preset", "smoke"])
    cfg = cli._config_from_args(args)
    assert (cfg.cv, cfg.uf, cfg.dp) == (0.05, 3.0, 0.0015)


@pytest.mark.parametrize("preset", list(PRESETS))
def test_presets_are_valid(preset):
    cfg = make_config(preset)
    assert cfg.preset == preset
    assert cfg.sampling.z_pressure_high <= cfg.sampling.z_profile < cfg.mesh.length


def test_paper_mesh_size():
    m = make_config("paper").mesh
    assert (m.n_core**2 + 4 * m.n_core * m.n_radial) * m.n_axial == 89600


def test_spring_dashpot_damping_for_restitution():
    # OPENFOAM-NOTES.md: e = 0.85 is alpha ~ 0.1155 for the spring-slider-dashpot; e = 1 is undamped.
    assert spring_dashpot_damping(0.85) == pytest.approx(0.1155, abs=5e-4)
    assert spring_dashpot_damping(1.0) == 0.0


def test_end_time_keeps_window_length():
    cfg = make_config("smoke", end_time=0.4)
    assert cfg.timing.end_time == 0.4
    assert cfg.timing.average_end - cfg.timing.average_start == pytest.approx(0.1)


BAD_INPUTS = [
    (["--dp", "0"], "dp"),
    (["--dp", "-2"], "dp"),
    (["--dp", "40"], "dp"),            # wider than the 30.4 mm pipe
    (["--cv", "-1"], "cv"),
    (["--cv", "60"], "cv"),
    (["--cv", "75"], "cv"),
    (["--cv", "nan"], "cv"),
    (["--uf", "0"], "uf"),
    (["--uf", "-4.5"], "uf"),
    (["--preset", "huge"], "preset"),
    (["--case", "0"], "case"),
    (["--case", "10"], "case"),
    (["--case", "2", "--cv", "1"], "case"),
    (["--end-time", "0"], "end_time"),
    (["--end-time", "-1"], "end_time"),
    (["--np", "0"], "n_procs"),
    (["--end-time", "0.02"], "timing.average_end"),  # shorter than the 0.05 s write interval
]


@pytest.mark.parametrize("argv,field", BAD_INPUTS)
def test_bad_cli_input_fails_before_writing(argv, field, tmp_path, capsys):
    out = tmp_path / "run"
    code = cli.main(["run", "--preset", "smoke", "--out", str(out), *argv] if "--preset" not in argv
                    else ["run", "--out", str(out), *argv])
    assert code == 2
    err = capsys.readouterr().err
    assert f"{field} = " in err and "allowed:" in err
    assert not out.exists() and not list(tmp_path.iterdir())


def test_pipe_shorter_than_sampling_planes():
    from pycase.config import CaseConfig
    cfg = make_config("paper")
    cfg.mesh.length = 2.0  # the 2.2 m profile plane is now outside the pipe
    with pytest.raises(ConfigError) as e:
        cfg.validate()
    assert e.value.field_name == "sampling.z_profile"
    with pytest.raises(ConfigError) as e:
        CaseConfig.from_dict({"cv": 0.01, "colour": "red"})
    assert e.value.field_name == "colour"


def test_case_json_round_trip():
    from pycase.config import CaseConfig
    cfg = make_config("quick", table2_row=8)
    assert CaseConfig.from_dict(cfg.to_dict()) == cfg
    assert math.isclose(cfg.dp, 1.5e-3)
