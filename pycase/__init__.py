"""pycase: build, run and post-process denseParticleFoamLoth pipe cases.

The public API, for scripts (the run-case command is built on it):

    from pycase import Run, make_config
    cfg = make_config("smoke", cv=0.01)          # SI units: C_v 1 %
    summary = Run("runs/smoke-cv1", cfg).run()   # generate, run (or resume), post-process
    print(summary["pressure"]["I_total"])

- `make_config(preset, ...)`: a case from a preset (smoke, quick, paper) and a
  Table 2 row or C_v/U_f/d; `load_config_file(path)`: one from a TOML file;
  both validated (`CaseConfig.validate`), with `ConfigError` naming the
  field, the value, the reason and what is allowed.
- `Run(path, config=None)`: one run directory (run, continue_to, post,
  status, results); `RunError` when the solver fails or is stopped.
- `PRESETS`, `TABLE2`: the presets' names and the paper's Table 2 rows.
"""
from .config import PRESETS, TABLE2, CaseConfig, ConfigError, load_config_file, make_config
from .run import Run
from .runner import RunError

__all__ = ["CaseConfig", "ConfigError", "PRESETS", "Run", "RunError", "TABLE2", "load_config_file", "make_config"]
