"""Inputs: the injection rate formula, presets, Table 2, and bad inputs that
must fail before anything is written."""
import math

import pytest

from pycase import cli
from pycase.casegen import case_parameters
from pycase.mesh import insertion_radius
from pycase.config import PRESETS, TABLE2, ConfigError, make_config


def test_injection_rate_hand_calculation():
    # C_v 2.5 %, U_f 4.5 m/s, D 30.4 mm, d 2 mm (Table 2 row 2):
    # A = pi 0.0304^2/4 = 7.2583e-4 m^2, V_p = pi 0.002^3/6 = 4.18879e-9 m^3,
    # N = 0.025 * 4.5 * 7.2583e-4 / 4.18879e-9 = 19,494 /s.
    cfg = make_config("paper", table2_row=2)
    assert cfg.injection_rate == pytest.approx(19494.0, rel=1e-4)
    # Halving d multiplies N by 8 (row 7, d = 1 mm).
    assert make_config("paper", table2_row=7).injection_rate == pytest.approx(8 * 19494.0, rel=1e-4)


def test_presets_steps():
    """The paper preset keeps the paper's steps (CFD 2e-4 s, DEM 2e-5 s: 10 DEM
    steps a CFD step); quick takes the 5e-4 s CFD step its coupling study
    found within the noise (25 DEM steps); smoke the paper's."""
    steps = {name: (make_config(name).timing.dt_cfd, make_config(name).timing.dt_dem)
             for name in ("smoke", "quick", "paper")}
    assert steps == {"smoke": (2e-4, 2e-5), "quick": (5e-4, 2e-5), "paper": (2e-4, 2e-5)}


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


def test_dem_time_step_checks_hand_numbers():
    from pycase import dem
    # Rayleigh step, paper Eq. 25, d = 1 mm: G = 1e7/(2*1.3) = 3.846e6 Pa,
    # pi * 0.5e-3 * sqrt(2450/3.846e6) / (0.1631*0.3 + 0.8766) = 3.965e-5/0.92553 = 4.284e-5 s,
    # so the paper's 2e-5 s DEM step is 46.7 % of it (docs/models.md, Contacts: "47 %: warn").
    assert dem.rayleigh_time_step(0.5e-3, 2450, 1e7, 0.3) == pytest.approx(4.284e-5, rel=1e-3)
    # Hertz contact, 2 mm beads head on at 1 m/s: E* = 1e7/(2*0.91) = 5.495e6 Pa,
    # R* = 0.5 mm, m* = 2450*pi*0.002^3/12 = 5.131e-6 kg:
    # 2.87*(m*^2/(R* E*^2 v))^(1/5) = 2.87*(2.633e-11/1.5097e10)^0.2 = 2.87*7.049e-5 = 2.023e-4 s.
    e_star = dem.effective_modulus(1e7, 0.3, 1e7, 0.3)
    assert e_star == pytest.approx(5.4945e6, rel=1e-4)
    assert dem.hertz_contact_time(5.131e-6, 0.5e-3, e_star, 1.0) == pytest.approx(2.023e-4, rel=2e-3)

    paper_1mm = make_config("paper", table2_row=7)   # d = 1 mm, U_f 4.5 m/s
    check = paper_1mm.time_step_check()
    assert check.rayleigh_fraction == pytest.approx(0.467, abs=0.002)
    warnings = paper_1mm.warnings()
    assert any("Rayleigh" in w for w in warnings) and any("DEM steps" in w for w in warnings)
    assert make_config("paper", table2_row=2).warnings() == []   # d = 2 mm: 23 %, 7.5 steps


def test_dem_step_past_the_hard_limit_is_refused():
    cfg = make_config("paper", table2_row=7)
    cfg.timing.dt_dem = 5e-5   # 117 % of the 1 mm Rayleigh step; 2e-4 = 4 x 5e-5
    with pytest.raises(ConfigError) as e:
        cfg.validate()
    assert e.value.field_name == "timing.dt_dem" and "Rayleigh" in e.value.reason


def test_injection_clears_the_faceted_wall():
    # The wall is a 32-sided polygon with its vertices at 15.2 mm / sqrt(f),
    # f = (32 / 2 pi) sin(2 pi / 32) = 0.993587 (the area correction): 15.24898
    # mm; its inscribed circle 15.24898 cos(pi/32) = 15.17555 mm, inside D/2
    # although the vertices are outside; the injected centres stay d/2 (1 +
    # 1e-3) = 1.001 mm inside it: 14.17455 mm.
    cfg = make_config("smoke")
    from pycase.mesh import ogrid
    grid = ogrid(cfg.mesh)
    assert grid.radius == pytest.approx(15.24898e-3, rel=1e-6)
    assert grid.inscribed_radius == pytest.approx(15.17555e-3, rel=1e-6)
    assert insertion_radius(cfg) == pytest.approx(14.17455e-3, rel=1e-6)
    params = case_parameters(cfg)
    assert params["demTimeStep"] == 2e-5 and params["collisionZMin"] == cfg.sampling.z_pressure_low


def test_end_time_keeps_window_length():
    cfg = make_config("smoke", end_time=0.4)
    assert cfg.timing.end_time == 0.4
    assert cfg.timing.average_end - cfg.timing.average_start == pytest.approx(0.1)


def test_window_sets_the_averaging_length_ending_at_the_end_time():
    cfg = make_config("quick", end_time=2.0, window=0.5)
    assert (cfg.timing.average_start, cfg.timing.average_end) == pytest.approx((1.5, 2.0))
    cfg = make_config("quick", window=0.3)  # the preset's end time, 0.6 s
    assert (cfg.timing.average_start, cfg.timing.average_end, cfg.timing.end_time) == pytest.approx((0.3, 0.6, 0.6))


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
    (["--case", "0"], "case"),
    (["--case", "10"], "case"),
    (["--case", "2", "--cv", "1"], "case"),
    (["--end-time", "0"], "end_time"),
    (["--end-time", "-1"], "end_time"),
    (["--window", "0"], "window"),
    (["--window", "0.3"], "window"),                   # longer than the smoke run's 0.2 s
    (["--end-time", "1", "--window", "1.5"], "window"),
    (["--np", "0"], "n_procs"),
    (["--end-time", "0.02"], "timing.end_time"),  # shorter than the 0.05 s write interval
    (["--end-time", "0.52"], "timing.end_time"),  # not a write time (10.4 write intervals): never written
    (["--dt-dem", "3e-5"], "timing.dt_dem"),          # 2e-4 s is not a whole multiple of it
    (["--dt-dem", "1e-3"], "timing.dt_dem"),          # longer than the CFD step
    (["--dt-dem", "1e-4", "--dp", "1"], "timing.dt_dem"),  # 233 % of the 1 mm Rayleigh step
    (["--seed", "-1"], "seed"),
]


@pytest.mark.parametrize("command", ["run", "table2", "single-phase", "mesh-study"])
def test_an_unknown_preset_is_refused_with_the_presets_allowed(command, tmp_path, capsys):
    """The presets are the parser's choices: its error names the option, the
    word and every preset, and nothing is written."""
    assert cli.main([command, "--preset", "huge", "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert "--preset: invalid choice: 'huge'" in err and "'smoke', 'quick', 'paper'" in err
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("argv,field", BAD_INPUTS)
def test_bad_cli_input_fails_before_writing(argv, field, tmp_path, capsys):
    out = tmp_path / "run"
    code = cli.main(["run", "--preset", "smoke", "--out", str(out), *argv] if "--preset" not in argv
                    else ["run", "--out", str(out), *argv])
    assert code == 2
    err = capsys.readouterr().err
    assert f"{field} = " in err and "allowed:" in err
    assert not out.exists() and not list(tmp_path.iterdir())


def _bad(change):
    cfg = make_config("smoke")
    change(cfg)
    return cfg


BAD_CONFIGS = [
    (lambda c: setattr(c.timing, "dt_dem", 3e-5), "timing.dt_dem"),         # 2e-4 / 3e-5 not whole
    (lambda c: setattr(c.timing, "dt_dem", 4e-4), "timing.dt_dem"),         # longer than the CFD step
    (lambda c: setattr(c.timing, "dt_dem", 0.0), "timing.dt_dem"),
    (lambda c: setattr(c.material, "restitution_pw", 0.0), "material.restitution_pw"),
    (lambda c: setattr(c.material, "restitution_pp", 1.2), "material.restitution_pp"),
    (lambda c: setattr(c.material, "rolling_friction_pp", -0.1), "material.rolling_friction_pp"),
    (lambda c: setattr(c.material, "wall_youngs_modulus", -1.0), "material.wall_youngs_modulus"),
    (lambda c: setattr(c.material, "wall_poissons_ratio", 0.5), "material.wall_poissons_ratio"),
    (lambda c: setattr(c.sampling, "collision_z_max", 0.7), "sampling.collision_z_max"),  # pipe is 0.6 m
    (lambda c: setattr(c.sampling, "collision_z_min", 0.55), "sampling.collision_z_min"),  # above z_max
    # 0.11-0.14 s of a 0.2 s run holds none of the 0.05 s write times
    (lambda c: (setattr(c.timing, "average_start", 0.11), setattr(c.timing, "average_end", 0.14)),
     "timing.average_end"),
    (lambda c: setattr(c, "seed", -3), "seed"),
    (lambda c: setattr(c, "seed", 1.5), "seed"),
    (lambda c: setattr(c, "pressure_gradient", "openfoam"), "pressure_gradient"),
    (lambda c: setattr(c, "volume_spread", "gaussian"), "volume_spread"),
    (lambda c: setattr(c, "smoothing_width", -1.0), "smoothing_width"),
    (lambda c: setattr(c, "smoothing_width", 11.0), "smoothing_width"),
    (lambda c: setattr(c, "lift_slip", "average"), "lift_slip"),
    (lambda c: setattr(c, "loth_spin", "free"), "loth_spin"),
    (lambda c: setattr(c, "modulation_slip", "mean-square"), "modulation_slip"),
    (lambda c: setattr(c, "flat_wall", "round"), "flat_wall"),
    (lambda c: setattr(c.fluid_solver, "p_final_rel_tol", 1.0), "fluid_solver.p_final_rel_tol"),
    (lambda c: setattr(c.fluid_solver, "p_rel_tol", 1.0), "fluid_solver.p_rel_tol"),
    (lambda c: setattr(c.fluid_solver, "p_rel_tol", -0.1), "fluid_solver.p_rel_tol"),
    (lambda c: setattr(c.fluid_solver, "n_correctors", 0), "fluid_solver.n_correctors"),
    (lambda c: setattr(c.fluid_solver, "n_correctors", 2.5), "fluid_solver.n_correctors"),
    (lambda c: setattr(c.fluid_solver, "p_final_rel_tol", -0.01), "fluid_solver.p_final_rel_tol"),
    (lambda c: setattr(c.fluid_solver, "momentum_predictor", "no"), "fluid_solver.momentum_predictor"),
]


@pytest.mark.parametrize("change,field", BAD_CONFIGS)
def test_bad_config_fields(change, field):
    with pytest.raises(ConfigError) as e:
        _bad(change).validate()
    assert e.value.field_name == field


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


def test_pressure_gradient_force_default_and_older_runs(tmp_path):
    """The paper's F_p is the default and reaches the case's dictionaries; a
    run directory written before the option existed ran with OpenFOAM's
    rho_f V DU_f/Dt and keeps it when read back (resume, post)."""
    import json

    from foamlib import FoamFile

    from pycase import casegen
    cfg = make_config("smoke")
    assert cfg.pressure_gradient == "full"
    case = casegen.generate(cfg, tmp_path / "new")
    assert FoamFile(case / "system" / "caseParameters")["pressureGradientForce"] == "full"
    assert (case / "constant" / "pressureGradientForces" / "full").read_text().count("fullPressureGradient") == 1
    assert casegen.read_config(case).pressure_gradient == "full"
    record = json.loads((case / "case.json").read_text())
    del record["config"]["pressure_gradient"]
    (case / "case.json").write_text(json.dumps(record))
    assert casegen.read_config(case).pressure_gradient == "carrier-acceleration"
    old = make_config("smoke", pressure_gradient="carrier-acceleration")
    assert FoamFile(casegen.generate(old, tmp_path / "old") / "system" / "caseParameters")[
        "pressureGradientForce"] == "carrier-acceleration"


def test_volume_spread_default_and_older_runs(tmp_path):
    """The axial spline is the default and reaches the cloud's volumeSpread
    entry (through caseParameters); a run directory written before the option
    existed ran with the plain divided method and keeps it when read back."""
    import json

    from foamlib import FoamFile

    from pycase import casegen
    cfg = make_config("smoke")
    assert cfg.volume_spread == "axial-spline"
    case = casegen.generate(cfg, tmp_path / "new")
    assert FoamFile(case / "system" / "caseParameters")["volumeSpread"] == "axialSpline"
    assert "$volumeSpread" in (case / "constant" / "kinematicCloudProperties").read_text()
    record = json.loads((case / "case.json").read_text())
    del record["config"]["volume_spread"]
    (case / "case.json").write_text(json.dumps(record))
    assert casegen.read_config(case).volume_spread == "divided"
    del record["config"]["dem_loop"]  # before the flat loop: OpenFOAM's was the only one
    (case / "case.json").write_text(json.dumps(record))
    assert casegen.read_config(case).dem_loop == "openfoam"
    old = make_config("smoke", volume_spread="divided")
    assert FoamFile(casegen.generate(old, tmp_path / "old") / "system" / "caseParameters")["volumeSpread"] == "divided"


def test_smoothing_width_reaches_the_cloud_in_metres(tmp_path):
    """No volume smoothing by default (every run before the option had none,
    and a case.json without the field reads as none); a width in particle
    diameters reaches the cloud's volumeSmoothing as sigma in m: 2 d_p of a
    2 mm bead is 4 mm.  The run's default folder says so."""
    import json

    from foamlib import FoamFile

    from pycase import casegen
    from pycase.cli import _default_out
    cfg = make_config("smoke")
    assert cfg.smoothing_width == 0
    case = casegen.generate(cfg, tmp_path / "none")
    assert FoamFile(case / "system" / "caseParameters")["volumeSmoothingWidth"] == 0
    assert "$volumeSmoothingWidth" in (case / "constant" / "kinematicCloudProperties").read_text()
    record = json.loads((case / "case.json").read_text())
    del record["config"]["smoothing_width"]
    (case / "case.json").write_text(json.dumps(record))
    assert casegen.read_config(case).smoothing_width == 0
    wide = make_config("smoke", dp=2e-3, smoothing_width=2.0)
    assert FoamFile(casegen.generate(wide, tmp_path / "wide") / "system" / "caseParameters")[
        "volumeSmoothingWidth"] == pytest.approx(4e-3, rel=1e-12)
    assert _default_out(wide).name.endswith("_smooth-2dp")
    assert "_smooth" not in _default_out(cfg).name


def test_readings_default_and_reach_the_dictionaries(tmp_path):
    """The readings the paper leaves open default to the paper's text (the
    instantaneous slip, the bead's own spin), which every run before the
    options used, so an older case.json reads back with them; a chosen
    reading reaches the lift models' and the cloud's dictionaries."""
    import json

    from foamlib import FoamFile

    from pycase import casegen
    cfg = make_config("smoke")
    assert (cfg.lift_slip, cfg.loth_spin, cfg.modulation_slip) == ("instantaneous", "absolute", "instantaneous")
    case = casegen.generate(cfg, tmp_path / "new")
    record = json.loads((case / "case.json").read_text())
    for name in ("lift_slip", "loth_spin", "modulation_slip"):
        del record["config"][name]
    (case / "case.json").write_text(json.dumps(record))
    assert casegen.read_config(case) == cfg
    chosen = make_config("smoke", lift_slip="mean", loth_spin="relative", modulation_slip="mean")
    case = casegen.generate(chosen, tmp_path / "chosen")
    parameters = FoamFile(case / "system" / "caseParameters")
    assert (parameters["liftSlip"], parameters["lothSpin"], parameters["modulationSlip"]) == ("mean", "relative", "mean")
    loth = (case / "constant" / "liftModels" / "loth").read_text()
    assert "slip            $liftSlip;" in loth and "spin            $lothSpin;" in loth
    assert (case / "constant" / "liftModels" / "saffman-magnus").read_text().count("$liftSlip") == 2
    assert "modulationSlip  $modulationSlip;" in (case / "constant" / "kinematicCloudProperties").read_text()


BAD_CONFIG_FILES = [
    ('colour = "red"\n', "colour"),                                  # unknown key
    ('[material]\nhardness = 3\n', "material.hardness"),             # unknown key in a table
    ('material = 5\n', "material"),                                  # a table expected
    ('cv = "high"\n', "cv"),
    ('cv = 0.45\n', "cv"),                                           # beyond what the inlet can place
    ('[mesh]\nn_core = 8.5\n', "mesh.n_core"),
    ('[timing]\ndt_cfd = 2.5e-4\n', "timing.dt_dem"),                # not a whole multiple of 2e-5
    ('[timing]\ndt_dem = 1e-4\n', "timing.dt_dem"),                  # beyond the Rayleigh limit (2 mm)
    ('[sampling]\nz_profile = 3.0\n', "sampling.z_profile"),         # the quick pipe is 2.5 m
    ('[timing]\naverage_start = 0.7\n', "timing.average_start"),     # after the 0.6 s end
    ('preset = "huge"\n', "preset"),
    ('[fluid_solver]\nmomentum_predictor = "no"\n', "fluid_solver.momentum_predictor"),  # a boolean expected
    ('cv = 0.01\nuf = 4.5 m/s\n', "config"),                         # not TOML
]


@pytest.mark.parametrize("text,field", BAD_CONFIG_FILES)
def test_bad_config_file_fails_before_writing(text, field, tmp_path, capsys):
    path = tmp_path / "case.toml"
    path.write_text(text)
    out = tmp_path / "run"
    assert cli.main(["run", "--config", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"{field} = " in err and "allowed:" in err
    assert [p.name for p in tmp_path.iterdir()] == ["case.toml"]


@pytest.mark.parametrize("argv,field", [
    (["--config", "case.toml", "--cv", "1"], "cv"),          # the file sets the case
    (["--resume", "nowhere"], "resume"),                      # not a run directory
    (["--resume", "nowhere", "--dp", "2"], "dp"),
    (["--config", "missing.toml"], "config"),
])
def test_config_and_resume_options(argv, field, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "case.toml").write_text("cv = 0.01\n")
    assert cli.main(["run", "--out", "run", *argv]) == 2
    err = capsys.readouterr().err
    assert f"{field} = " in err and "allowed:" in err
    assert [p.name for p in tmp_path.iterdir()] == ["case.toml"]


def test_config_file_round_trip(tmp_path):
    """A file with a few fields: the rest from its preset, the same case as
    the CLI makes."""
    from pycase.config import load_config_file
    path = tmp_path / "case.toml"
    path.write_text('preset = "smoke"\ncv = 0.01\ndp = 0.0015\n[material]\nrestitution_pp = 0.9\n')
    cfg = load_config_file(path)
    ref = make_config("smoke", cv=0.01, dp=1.5e-3)
    ref.material.restitution_pp = 0.9
    assert cfg == ref


def test_version(capsys):
    """run-case --version: the package's version (pyproject.toml's) and the checkout's commit."""
    import subprocess
    import tomllib
    from pathlib import Path

    assert cli.main(["--version"]) == 0
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    number = tomllib.loads((Path(__file__).resolve().parents[2] / "pyproject.toml").read_text())["project"]["version"]
    assert capsys.readouterr().out.strip() == f"run-case {number} (commit {commit[:12]})"


@pytest.mark.parametrize("command", ["table2", "lift-study", "modulation-study"])
def test_study_help_gives_examples_and_exit_codes(command, capsys):
    assert cli.main([command, "--help"]) == 0
    text = capsys.readouterr().out
    assert f"examples:\n  run-case {command} --preset quick" in text
    assert "exit codes: 0 every run finished; 1 a run failed" in text


def test_the_schema_declares_types_ranges_and_meanings():
    """The config's schema is pydantic's (issue 23): each field's range is in
    the JSON schema the docs print, every key of case.json's config is listed
    there with a meaning, and a boolean is not a number."""
    from pycase.config import CaseConfig, schema_fields
    schema = CaseConfig.model_json_schema()
    cv = schema["properties"]["cv"]
    assert (cv["minimum"], cv["exclusiveMaximum"]) == (0, 0.6)   # 0 <= C_v < 60 %
    assert schema["$defs"]["Material"]["properties"]["restitution_pp"]["maximum"] == 1
    assert schema["properties"]["lift"]["enum"] == ["loth", "saffman-magnus", "none"]
    assert schema["additionalProperties"] is False   # unknown keys are refused

    def keys(d, prefix=""):
        return {k for name, v in d.items()
                for k in (keys(v, f"{prefix}{name}.") if isinstance(v, dict) else {prefix + name})}
    listed = {f["key"]: f for f in schema_fields()}
    assert set(listed) == keys(make_config("smoke").to_dict())
    assert all(f["meaning"] for f in listed.values())
    assert listed["material.wall_youngs_modulus"]["type"] == "number or unset"
    with pytest.raises(ConfigError) as e:
        CaseConfig.from_dict({"uf": True})
    assert (e.value.field_name, e.value.reason) == ("uf", "must be a number")


def test_fields_set_one_by_one_are_checked_by_validate():
    """Setting a field does not check it (studies change a copy, then
    validate); validate() checks the whole config again and returns it."""
    cfg = make_config("smoke")
    cfg.mesh.n_axial = 1
    with pytest.raises(ConfigError) as e:
        cfg.validate()
    assert e.value.field_name == "mesh.n_axial" and e.value.allowed == "integer >= 2"
    cfg.mesh.n_axial = 60
    assert cfg.validate() is cfg
