"""`run-case publish SOURCE DEST`: a run or a study folder as small files a
reader can see and recompute (docs/results/): the tables, the records and
the figures, never fields, clouds or logs.  The report is then written anew
from the published files alone (report.report), so what is committed is what
the published numbers give; tests/unit/test_published.py recomputes every report
under docs/results/ and fails when one no longer agrees with its files.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from . import plots, report

# What a run publishes: its record (case.json tells report it is a run) and
# the results pycase wrote (docs/run-directory.md)
RUN_FILES = ("case.json", "results/summary.json", "results/profiles.csv", "results/collisions.csv",
             "results/impact_speeds.csv", f"results/{plots.PLANE_PARTICLES_FILE}")
# What a study folder publishes beside its runs
STUDY_FILES = ("summary.csv", "convergence.csv", "study.json", "README.md")
# Anything above this is not a small file (the largest figure is about 0.3 MB)
MAX_FILE_BYTES = 2_000_000


def _copy(source: Path, dest: Path) -> None:
    if source.stat().st_size > MAX_FILE_BYTES:
        raise ValueError(f"{source} is {source.stat().st_size / 1e6:.1f} MB: not a small file to publish")
    dest.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, dest)


def _publish_run(source: Path, dest: Path, figures: bool) -> None:
    for name in RUN_FILES:
        if (source / name).exists():
            _copy(source / name, dest / name)
    if figures:
        for png in sorted((source / "results" / "figures").glob("*.png")):
            _copy(png, dest / "results" / "figures" / png.name)


def publish(source: Path, dest: Path) -> Path:
    """Copy the small files of a run directory or a study folder (and of each
    of its runs: their tables and records, without their per-run figures)
    into dest, then write its report there from those files; return the
    report's path."""
    source, dest = Path(source), Path(dest)
    if (source / "case.json").exists():
        if not (source / "results" / "summary.json").exists():
            raise ValueError(f"{source} has no results (results/summary.json): run or post it first")
        _publish_run(source, dest, figures=True)
        return report.report(dest)
    if not any((source / name).exists() for name in ("summary.csv", "convergence.csv")):
        raise ValueError(f"{source} is neither a run directory (case.json) nor a study folder "
                         "(summary.csv or convergence.csv)")
    for name in STUDY_FILES:
        if (source / name).exists():
            _copy(source / name, dest / name)
    for png in sorted((source / "figures").glob("*.png")):
        _copy(png, dest / "figures" / png.name)
    for run in sorted(p for p in source.iterdir() if (p / "case.json").exists()):
        if (run / "results" / "summary.json").exists():  # a run that failed or did not start has none
            _publish_run(run, dest / run.name, figures=False)
    return report.report(dest)
