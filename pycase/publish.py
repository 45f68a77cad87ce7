"""`run-case publish SOURCE DEST`: a run or a study folder as small files a
reader can see and recompute (docs/results/): the tables, the records and
the figures, never fields, clouds or logs.  The report is then written anew
from the published files alone (report.report), so what is committed is what
the published numbers give; tests/unit/test_published.py recomputes every report
under docs/results/ and fails when one no longer agrees with its files.

A study is published into its folder again as its runs finish, one sitting
at a time and on machines that may not keep runs/: a run published before
that the source has no results of is kept, with its summary line, and the
figures are drawn again from every published run (docs/cli.md, run-case publish).
"""
from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

from . import report, studies
from .atomic import atomic_write
from .casegen import read_config
from .post.readers import PLANE_PARTICLES_FILE
from .run import same_case

# What a run publishes: its record (case.json tells report it is a run) and
# the results pycase wrote (docs/run-directory.md)
RUN_FILES = ("case.json", "results/summary.json", "results/profiles.csv", "results/collisions.csv",
             "results/impact_speeds.csv", f"results/{PLANE_PARTICLES_FILE}")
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


def _has_results(run: Path) -> bool:
    return (run / "case.json").exists() and (run / "results" / "summary.json").exists()


def _summary_lines(folder: Path) -> tuple[list[str], list[dict]]:
    with open(folder / "summary.csv", newline="") as f:
        reader = csv.DictReader(f)
        return list(reader.fieldnames or []), list(reader)


def _kept_runs(source: Path, dest: Path) -> tuple[list[str], list[dict]]:
    """The runs published in dest before that source has no results of,
    which the new publication keeps, and dest's summary.csv lines as
    published (none when nothing is kept); refused (ValueError, before anything
    is written) when dest holds another study or preset, or a kept run is
    another case than the source's run of that name."""
    if not (dest / "study.json").exists():
        return [], []
    if not (source / "study.json").exists():
        raise ValueError(f"{dest} holds a published study and {source} has no study.json to merge it with")
    new, old = (json.loads((folder / "study.json").read_text()) for folder in (source, dest))
    for key in ("study", "preset"):
        if new.get(key) != old.get(key):
            raise ValueError(f"{dest} holds the {old.get('study')} study of preset {old.get('preset')}, "
                             f"{source} the {new.get('study')} study of preset {new.get('preset')}: "
                             "publish it into another folder")
    planned = {run["name"] for run in new.get("runs", [])}
    kept = [name for name in sorted(planned) if _has_results(dest / name) and not _has_results(source / name)]
    for name in kept:
        if (source / name / "case.json").exists():
            # the same case, whatever the processes it ran on (their statistics are one)
            ours, theirs = (read_config(folder / name).model_copy(update={"n_procs": 1})
                            for folder in (source, dest))
            if not same_case(ours, theirs):
                raise ValueError(f"{dest / name} is another case than {source / name}: publish into another "
                                 "folder, or finish that run")
    if not kept:
        return [], []
    study = next((s for s in studies.STUDIES.values() if s.kind == new.get("study")), None)
    if not (source / "summary.csv").exists() or study is None or study.figures is None:
        raise ValueError(f"{dest} holds runs {', '.join(kept)} that {source} has no results of, and the "
                         f"{new.get('study')} study's table or figures cannot be made again from published files: "
                         "publish into another folder")
    columns = _summary_lines(source)[0]
    published_columns, published = _summary_lines(dest) if (dest / "summary.csv").exists() else ([], [])
    if published_columns != columns:
        raise ValueError(f"{dest}/summary.csv is missing or has other columns than {source}'s (another version "
                         f"wrote it): the runs {', '.join(kept)} published there cannot be kept; publish into "
                         "another folder")
    return kept, published


def _merge_summary(dest: Path, kept: list[str], published: list[dict]) -> None:
    """dest/summary.csv (the source's, just copied) with the kept runs' lines
    (one per run, or per Table 2 row) as published before."""
    columns, lines = _summary_lines(dest)
    before = {(line["run"], line.get("row")): line for line in published if line["run"] in kept}
    studies.write_csv(dest / "summary.csv", columns,
                      [before.get((line["run"], line.get("row")), line) for line in lines])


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
    kept, published = _kept_runs(source, dest)
    published_options = studies.recorded_options(dest)[1] if kept else {}
    for name in STUDY_FILES:
        if (source / name).exists():
            _copy(source / name, dest / name)
    if "rows" in published_options:  # study.json names the rows of the runs kept too
        record = json.loads((dest / "study.json").read_text())
        options = record.get("options", {})
        rows = studies.rows_union(published_options["rows"], options["rows"]) if "rows" in options \
            else published_options["rows"]
        atomic_write(dest / "study.json", json.dumps(dict(record, options=dict(options, rows=rows)), indent=2) + "\n")
    for png in sorted((source / "figures").glob("*.png")):
        _copy(png, dest / "figures" / png.name)
    for run in sorted(p for p in source.iterdir() if (p / "case.json").exists()):
        if (run / "results" / "summary.json").exists():  # a run that failed or did not start has none
            _publish_run(run, dest / run.name, figures=False)
    if kept:
        _merge_summary(dest, kept, published)
        studies.study_figures(dest)  # of every published run, the kept ones too
    return report.report(dest)
