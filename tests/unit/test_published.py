"""The published results (docs/results/) stay honest: every report there is
written anew from the committed files beside it (run-case publish writes
them so), and must come out as committed.  A change to the report's
computations or to a published table that no longer agree fails here.
Nothing here reruns a case."""
import shutil
from pathlib import Path

import pytest

from pycase import report

RESULTS = Path(__file__).resolve().parents[2] / "docs" / "results"
# Study folders (their report.md beside summary.csv or convergence.csv) and
# runs (case.json, their report in results/), at any depth
PUBLISHED = sorted({p.parent for p in RESULTS.rglob("report.md")
                    if any((p.parent / name).exists() for name in ("summary.csv", "convergence.csv"))}
                   | {p.parent for p in RESULTS.rglob("case.json") if (p.parent / "results" / "report.md").exists()})


def test_there_are_published_reports():
    assert PUBLISHED, "no report under docs/results/ to check"


@pytest.mark.parametrize("folder", PUBLISHED, ids=lambda p: p.relative_to(RESULTS).as_posix())
def test_published_report_is_what_its_files_give(folder, tmp_path):
    copy = tmp_path / folder.name
    shutil.copytree(folder, copy)
    written = report.report(copy)
    committed = folder / written.relative_to(copy)
    assert written.read_text() == committed.read_text(), \
        f"{committed} differs from the report of its files: run-case report {folder}"
