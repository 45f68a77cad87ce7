"""One run directory and its lifecycle: generate, run, resume after an
interruption, continue to a later end time, post-process, status.  The CLI
and the studies go through `Run`; nothing else starts or resumes a run.

    from pycase import Run, make_config
    run = Run("runs/smoke-cv1", make_config("smoke", cv=0.01))
    summary = run.run(quiet=True)            # generates, or resumes the same case
    run.continue_to(0.3)                     # the finished run on to 0.3 s
"""
from __future__ import annotations

from pathlib import Path

from . import casegen, foamenv, runner
from .config import CaseConfig, ConfigError, retimed
from .locks import run_lock
from .post.results import post_process
from .post.readers import read_results, summary_of
from .progress import run_status
from .timedirs import is_finished, latest_time

# Settings that do not change the case's results: a run directory may be
# resumed with others (e.g. one written before the setting existed)
NOT_THE_CASE = (("timing", "keep_times"),)
# The settings a run continued past its end time changes
RETIMING = (("timing", "end_time"), ("timing", "average_start"), ("timing", "average_end"))


def same_case(a: CaseConfig, b: CaseConfig, but_timing: bool = False) -> bool:
    """The same case, whatever its NOT_THE_CASE settings; but_timing: and
    whatever its end time and averaging window (RETIMING)."""
    ignored = NOT_THE_CASE + (RETIMING if but_timing else ())

    def identity(cfg):
        data = cfg.to_dict()
        for group, key in ignored:
            data[group].pop(key, None)
        return data
    return identity(a) == identity(b)


class Run:
    """A run directory, with the case it holds or is to hold.

    `config` is the case to run; without it the directory's own case.json
    is used (a run made before).  A directory holding another case is
    refused (ConfigError) before anything is written or run."""

    def __init__(self, path, config: CaseConfig | None = None):
        self.path = Path(path)
        self._config = config

    def __repr__(self) -> str:
        return f"Run({str(self.path)!r})"

    @property
    def exists(self) -> bool:
        return (self.path / "case.json").exists()

    @property
    def config(self) -> CaseConfig:
        if self._config is None:
            if not self.exists:
                raise ConfigError("run_dir", str(self.path), "not a run directory (no case.json) and no case given",
                                  "a directory made by run-case run, or Run(path, config)")
            self._config = casegen.read_config(self.path)
        return self._config

    @property
    def stored_config(self) -> CaseConfig | None:
        """The case the directory holds (None before it is generated)."""
        return casegen.read_config(self.path) if self.exists else None

    @property
    def latest_time(self) -> float:
        return latest_time(self.path)

    @property
    def finished(self) -> bool:
        """Its results are written and its latest time is the case's end time,
        or the directory holds the case continued to a later end time and
        finished there (`run-case run --resume DIR --end-time S`, e.g. a study's
        run still filling at the profile plane over its planned window): a
        study takes that run as its own, averaged over the run's window."""
        stored = self.stored_config
        if stored is None:
            return False
        if same_case(stored, self.config):
            return is_finished(self.path, self.config)
        return self._continues(stored) and is_finished(self.path, stored)

    @property
    def continued(self) -> CaseConfig | None:
        """The directory's case when it is this case continued to a later end
        time (`run-case run --resume DIR --end-time S`), else None: a study
        resumes such a run to that end time, not back to its own."""
        stored = self.stored_config
        return stored if stored is not None and self._continues(stored) else None

    def _continues(self, stored: CaseConfig) -> bool:
        """Whether the directory's case `stored` is this case with a later end time."""
        return (same_case(stored, self.config, but_timing=True)
                and stored.timing.end_time > self.config.timing.end_time + 1e-12)

    def retimes(self) -> bool:
        """Whether the case continues the directory's run to another end time
        or window (False: it is the run's own case, or the directory is new).
        Refused unless only the end time and window differ, and when the run
        has written times beyond the new end time."""
        if not self.path.exists():
            return False
        existing = self.stored_config
        if existing is None:
            raise ConfigError("out", str(self.path), "directory exists and holds another case",
                              "a new directory, or the same inputs to resume this one")
        if same_case(existing, self.config):
            return False
        if not same_case(existing, self.config, but_timing=True):
            raise ConfigError("out", str(self.path), "directory exists and holds another case",
                              "a new directory, or the same inputs to resume this one")
        written = self.latest_time
        if self.config.timing.end_time < written - 1e-9:
            raise ConfigError("end_time", self.config.timing.end_time,
                              f"{self.path} has written times up to {written:g} s",
                              f">= {written:g} s (a new run directory for a shorter run)")
        return True

    def check(self, retime: bool = False) -> bool:
        """Check, before anything is written, that the case may run here:
        returns whether it continues the run to another end time (allowed
        only with retime=True, as `run-case run --resume DIR --end-time T`)."""
        retiming = self.retimes()
        if retiming and not retime:
            raise ConfigError("out", str(self.path), "directory exists and holds another case",
                              "a new directory, or the same inputs to resume this one")
        return retiming

    def run(self, quiet: bool = True, log=print, status_log=None, retime: bool = False) -> dict:
        """Generate and run the case, or resume the directory's run of it
        from its latest written time; then post-process.  Returns the
        summary (results/summary.json).  retime: the case may continue the
        run to a later end time (its old results are kept in
        results-to-<t>s/).  quiet, status_log: the solver's progress
        (runner.run_solver)."""
        retiming = self.check(retime)
        if retiming:
            with run_lock(self.path):
                kept = casegen.retime(self.path, self.config)
            log(f"run-case: {self.path}: end time now {self.config.timing.end_time:g} s, averaged over "
                f"{self.config.timing.average_start:g}-{self.config.timing.average_end:g} s"
                + (f"; the results of the old end time are in {kept}" if kept else ""))
        if self.exists:
            for warning in casegen.resume_warnings(self.path):
                log(f"run-case: warning: {warning}")
        else:
            self._generate()
        timings = runner.run_case(self.path, quiet=quiet, log=status_log)
        return post_process(self.path, timings)

    def prepare(self) -> None:
        """Write the run directory as run() would, without running it (a
        batch job runs it: slurm.submit_plan); a directory that holds the
        case already is left as it is."""
        self.check()
        if not self.exists:
            self._generate()

    def _generate(self) -> None:
        foamenv.check_built()
        casegen.generate(self.config, self.path)

    def continue_to(self, end_time: float, window: float | None = None, **run_options) -> dict:
        """The run continued to a later end time (and window), from its own
        latest fields: run(retime=True) with the case retimed."""
        self._config = retimed(self.config, end_time=end_time, window=window)
        return self.run(retime=True, **run_options)

    def post(self) -> dict:
        """Post-process the run again; returns the summary."""
        if not self.exists:
            raise ConfigError("run_dir", str(self.path), "not a run directory (no case.json)",
                              "a directory made by run-case run")
        return post_process(self.path)

    def status(self) -> str:
        """Where the run stands, from its files alone (run-case status)."""
        return run_status(self.path)

    def results(self) -> tuple[dict, dict]:
        """The post-processed results: summary.json and profiles.csv (column -> array)."""
        return read_results(self.path)

    @property
    def summary(self) -> dict:
        return summary_of(self.path)
